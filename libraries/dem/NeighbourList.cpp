#include "dem/Parallel.hpp"
#include "dem/NeighbourList.hpp"

#include <algorithm>
#include <stdexcept>

namespace softgrain::dem {

NeighbourList::NeighbourList(double skin) : skin_(skin)
{
    if (!(skin > 0.0))
        throw std::invalid_argument("neighbour list skin must be positive");
}

bool NeighbourList::needsRebuild(const ParticleData& p) const
{
    if (particleCount() != p.size() || builds_ == 0)
        return true;
    const double halfSkin = 0.5 * skin_;
    const std::size_t n = p.size();
    bool exceeded = false;
#pragma omp parallel for reduction(|| : exceeded) schedule(static) if (n >= minimumParallelSize)
    for (std::size_t i = 0; i < n; ++i)
        exceeded = exceeded || beyondHalfSkin(p.x[i] - builtX_[i], p.y[i] - builtY_[i], p.z[i] - builtZ_[i],
                                              p.radius[i] - builtRadius_[i], halfSkin);
    return exceeded;
}

bool NeighbourList::update(const ParticleData& particles)
{
    if (!needsRebuild(particles))
        return false;
    rebuild(particles);
    return true;
}

void NeighbourList::rebuild(const ParticleData& p)
{
    const std::size_t n = p.size();
    grid_.build(p.x, p.y, p.z, 2.0 * p.largestRadius() + skin_);
    const auto dims = grid_.dimensions();

    // Two passes over the same stencil (count, then fill) keep the build parallel and the rows
    // independent of the thread count.
    const auto visitPartners = [&](std::size_t i, auto&& onPartner) {
        const auto c = grid_.cellOf(p.x[i], p.y[i], p.z[i]);
        for (int k = std::max(c[2] - 1, 0); k <= std::min(c[2] + 1, dims[2] - 1); ++k)
            for (int j = std::max(c[1] - 1, 0); j <= std::min(c[1] + 1, dims[1] - 1); ++j)
                for (int l = std::max(c[0] - 1, 0); l <= std::min(c[0] + 1, dims[0] - 1); ++l)
                    for (const int other : grid_.pointsInCell(grid_.linearIndex(l, j, k))) {
                        const auto o = static_cast<std::size_t>(other);
                        if (o <= i)
                            continue;
                        const double dx = p.x[i] - p.x[o], dy = p.y[i] - p.y[o], dz = p.z[i] - p.z[o];
                        const double reach = p.radius[i] + p.radius[o] + skin_;
                        if (dx * dx + dy * dy + dz * dz < reach * reach)
                            onPartner(other);
                    }
    };

    std::vector<std::size_t> newRowStart(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256) if (n >= minimumParallelSize)
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t count = 0;
        visitPartners(i, [&](int) { ++count; });
        newRowStart[i + 1] = count;
    }
    for (std::size_t i = 0; i < n; ++i)
        newRowStart[i + 1] += newRowStart[i];
    std::vector<int> newPartner(newRowStart[n]);
    std::vector<Vec3> newHistory(newRowStart[n]);
    const std::size_t oldCount = particleCount();
#pragma omp parallel for schedule(dynamic, 256) if (n >= minimumParallelSize)
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t slot = newRowStart[i];
        visitPartners(i, [&](int other) { newPartner[slot++] = other; });
        std::sort(newPartner.begin() + static_cast<std::ptrdiff_t>(newRowStart[i]),
                  newPartner.begin() + static_cast<std::ptrdiff_t>(newRowStart[i + 1]));
        if (i >= oldCount)
            continue;
        // Carry the springs of pairs present in both lists (both rows are sorted by partner).
        std::size_t oldK = rowStart_[i];
        for (std::size_t k = newRowStart[i]; k < newRowStart[i + 1]; ++k) {
            while (oldK < rowStart_[i + 1] && partner_[oldK] < newPartner[k])
                ++oldK;
            if (oldK < rowStart_[i + 1] && partner_[oldK] == newPartner[k])
                newHistory[k] = history_[oldK];
        }
    }
    rowStart_ = std::move(newRowStart);
    partner_ = std::move(newPartner);
    history_ = std::move(newHistory);

    // Transposed index: for each j, the pairs (i, j) with i < j, in increasing i.
    transposedStart_.assign(n + 1, 0);
    for (const int j : partner_)
        ++transposedStart_[static_cast<std::size_t>(j) + 1];
    for (std::size_t j = 0; j < n; ++j)
        transposedStart_[j + 1] += transposedStart_[j];
    transposedPair_.resize(partner_.size());
    transposedFirst_.resize(partner_.size());
    std::vector<std::size_t> fill(transposedStart_.begin(), transposedStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = rowStart_[i]; k < rowStart_[i + 1]; ++k) {
            const std::size_t t = fill[static_cast<std::size_t>(partner_[k])]++;
            transposedPair_[t] = k;
            transposedFirst_[t] = static_cast<int>(i);
        }

    builtX_ = p.x;
    builtY_ = p.y;
    builtZ_ = p.z;
    builtRadius_ = p.radius;
    ++builds_;
}

} // namespace softgrain::dem
