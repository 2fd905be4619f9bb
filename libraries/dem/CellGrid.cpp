#include "dem/CellGrid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace softgrain::dem {

void CellGrid::build(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                     double minimumCellSize)
{
    if (!(minimumCellSize > 0.0))
        throw std::invalid_argument("cell grid: cell size must be positive");
    const std::size_t n = x.size();
    std::array<double, 3> lower{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::max()};
    std::array<double, 3> upper{-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max()};
    for (std::size_t i = 0; i < n; ++i) {
        lower = {std::min(lower[0], x[i]), std::min(lower[1], y[i]), std::min(lower[2], z[i])};
        upper = {std::max(upper[0], x[i]), std::max(upper[1], y[i]), std::max(upper[2], z[i])};
    }
    if (n == 0)
        lower = upper = {0.0, 0.0, 0.0};
    origin_ = lower;

    // Enlarge the cells until there are at most ~4 cells per point.
    cellSize_ = minimumCellSize;
    const double cellBudget = 4.0 * static_cast<double>(std::max<std::size_t>(n, 1)) + 27.0;
    for (;;) {
        double cells = 1.0;
        for (int d = 0; d < 3; ++d)
            cells *= std::floor((upper[d] - lower[d]) / cellSize_) + 1.0;
        if (cells <= cellBudget)
            break;
        cellSize_ *= 1.25;
    }
    for (int d = 0; d < 3; ++d)
        dims_[d] = static_cast<int>(std::floor((upper[d] - lower[d]) / cellSize_)) + 1;

    const std::size_t cellCount = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) *
                                  static_cast<std::size_t>(dims_[2]);
    cellStart_.assign(cellCount + 1, 0);
    std::vector<std::size_t> cellOfPoint(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = cellOf(x[i], y[i], z[i]);
        cellOfPoint[i] = linearIndex(c[0], c[1], c[2]);
        ++cellStart_[cellOfPoint[i] + 1];
    }
    for (std::size_t c = 0; c < cellCount; ++c)
        cellStart_[c + 1] += cellStart_[c];
    sortedPoints_.resize(n);
    std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        sortedPoints_[fill[cellOfPoint[i]]++] = static_cast<int>(i);
}

std::array<int, 3> CellGrid::cellOf(double px, double py, double pz) const
{
    const double p[3] = {px, py, pz};
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d) {
        const double s = std::floor((p[d] - origin_[d]) / cellSize_);
        c[d] = static_cast<int>(std::clamp(s, 0.0, static_cast<double>(dims_[d] - 1)));
    }
    return c;
}

} // namespace softgrain::dem
