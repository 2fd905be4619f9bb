#include "postProcessing/FingerAxis.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace softgrain::postProcessing {

FingerAxis::FingerAxis(const mesh::NodeCoordinates& reference, double layerTolerance)
{
    if (reference.size() == 0) throw std::invalid_argument("FingerAxis: the mesh has no nodes");
    std::vector<std::int32_t> order(reference.size());
    std::iota(order.begin(), order.end(), 0);
    // Fixed end first: descending reference z.
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return reference.z[a] > reference.z[b]; });
    const auto [zMin, zMax] = std::minmax_element(reference.z.begin(), reference.z.end());
    const double tolerance = layerTolerance * std::max(*zMax - *zMin, 1e-300);

    for (const std::int32_t node : order) {
        // A new layer starts where z drops by more than the tolerance from the layer's first node.
        if (layers_.empty() || referenceZ_.back() - reference.z[node] > tolerance) {
            layers_.emplace_back();
            referenceZ_.push_back(reference.z[node]);
        }
        layers_.back().push_back(node);
    }
    if (layers_.size() < 2) throw std::invalid_argument("FingerAxis: the mesh has fewer than two z-layers of nodes");
}

std::vector<Eigen::Vector3d> FingerAxis::points(const mesh::NodeCoordinates& positions) const
{
    std::vector<Eigen::Vector3d> axis;
    axis.reserve(layers_.size());
    for (const auto& layer : layers_) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (const std::int32_t node : layer) sum += positions[static_cast<std::size_t>(node)];
        axis.push_back(sum / static_cast<double>(layer.size()));
    }
    return axis;
}

} // namespace softgrain::postProcessing
