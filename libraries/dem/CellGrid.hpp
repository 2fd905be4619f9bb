#pragma once
// A uniform grid of cubic cells over the particles' bounding box, with the particles sorted by
// cell (counting sort). Shared by the particle-particle neighbour list and the particle-wall
// candidate search.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace softgrain::dem {

class CellGrid {
public:
    // Bins the points; the cell edge is at least minimumCellSize, enlarged when needed so the
    // grid never has more than a few cells per point (a sparse cloud in a big box stays cheap).
    void build(std::span<const double> x, std::span<const double> y, std::span<const double> z, double minimumCellSize);

    [[nodiscard]] double cellSize() const { return cellSize_; }
    [[nodiscard]] std::array<int, 3> dimensions() const { return dims_; }
    // Cell coordinates of a point, clamped to the grid (points outside fall in the border cells).
    [[nodiscard]] std::array<int, 3> cellOf(double px, double py, double pz) const;
    [[nodiscard]] std::size_t linearIndex(int i, int j, int k) const
    {
        return (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(j)) *
                   static_cast<std::size_t>(dims_[0]) +
               static_cast<std::size_t>(i);
    }
    [[nodiscard]] std::span<const int> pointsInCell(std::size_t cell) const
    {
        return {sortedPoints_.data() + cellStart_[cell], cellStart_[cell + 1] - cellStart_[cell]};
    }

private:
    double cellSize_ = 0.0;
    std::array<double, 3> origin_{};
    std::array<int, 3> dims_{1, 1, 1};
    std::vector<std::size_t> cellStart_; // CSR offsets into sortedPoints_, size cells + 1
    std::vector<int> sortedPoints_;
};

} // namespace softgrain::dem
