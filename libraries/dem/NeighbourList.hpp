#pragma once
// Verlet neighbour list on a cell grid. Holds every pair (i < j) whose surfaces are closer than
// the skin, as compressed rows (row i lists its partners j > i in increasing order), and
// rebuilds only when some particle has moved (plus grown) more than half the skin since the
// last build: no pair can then have come into contact unseen. The cell edge is the largest
// diameter plus the skin, so the 27-cell stencil is complete for any size ratio.
//
// The tangential spring of each pair lives beside the pair (contactHistory) and is carried to
// the new list on a rebuild by merging the sorted rows. Particles may be appended between steps;
// reordering or removing particles is not supported (it would mislabel the history).
#include "dem/CellGrid.hpp"
#include "dem/ParticleData.hpp"
#include "dem/Vec3.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace softgrain::dem {

class NeighbourList {
public:
    explicit NeighbourList(double skin);

    // Rebuilds when needed; returns true if it did.
    bool update(const ParticleData& particles);
    void rebuild(const ParticleData& particles);
    [[nodiscard]] bool needsRebuild(const ParticleData& particles) const;

    // What needsRebuild compares against, for a pass over the particles that folds the test into
    // its own loop: positions and radii at the last build (empty before the first).
    struct BuildReference {
        std::span<const double> x, y, z, radius;
        double halfSkin = 0.0;
    };
    [[nodiscard]] BuildReference buildReference() const { return {builtX_, builtY_, builtZ_, builtRadius_, 0.5 * skin_}; }
    // True once built for exactly this many particles (otherwise only a rebuild will do).
    [[nodiscard]] bool builtFor(std::size_t particles) const { return builds_ > 0 && particleCount() == particles; }
    // The test itself for one particle: a pair's gap shrinks by at most (move_i + grow_i) +
    // (move_j + grow_j) and the list holds every gap below the skin, so it stays complete while
    // each particle's share stays below skin/2.
    [[nodiscard]] static bool beyondHalfSkin(double dx, double dy, double dz, double growth, double halfSkin)
    {
        const double budget = halfSkin - (growth > 0.0 ? growth : 0.0);
        return budget <= 0.0 || dx * dx + dy * dy + dz * dz > budget * budget;
    }

    [[nodiscard]] double skin() const { return skin_; }
    [[nodiscard]] std::size_t pairCount() const { return partner_.size(); }
    [[nodiscard]] std::size_t buildCount() const { return builds_; }
    [[nodiscard]] std::size_t particleCount() const { return rowStart_.empty() ? 0 : rowStart_.size() - 1; }
    [[nodiscard]] const CellGrid& grid() const { return grid_; }

    // Pairs k in [rowStart[i], rowStart[i+1]) have first = i and second = partner[k].
    [[nodiscard]] std::span<const std::size_t> rowStart() const { return rowStart_; }
    [[nodiscard]] std::span<const int> partner() const { return partner_; }
    // The pairs in which particle j is the second member: transposedPair[transposedStart[j] ...].
    [[nodiscard]] std::span<const std::size_t> transposedStart() const { return transposedStart_; }
    [[nodiscard]] std::span<const std::size_t> transposedPair() const { return transposedPair_; }
    // The first particle of each of those pairs (increasing within each j).
    [[nodiscard]] std::span<const int> transposedFirst() const { return transposedFirst_; }
    // Tangential displacement of each pair (zero when not touching).
    [[nodiscard]] std::span<Vec3> contactHistory() { return history_; }
    [[nodiscard]] std::span<const Vec3> contactHistory() const { return history_; }

private:
    double skin_;
    std::size_t builds_ = 0;
    CellGrid grid_;
    std::vector<std::size_t> rowStart_;
    std::vector<int> partner_;
    std::vector<Vec3> history_;
    std::vector<std::size_t> transposedStart_;
    std::vector<std::size_t> transposedPair_;
    std::vector<int> transposedFirst_;
    std::vector<double> builtX_, builtY_, builtZ_, builtRadius_;
};

} // namespace softgrain::dem
