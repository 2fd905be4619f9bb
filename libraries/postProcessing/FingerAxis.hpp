#pragma once
// The finger's axis, as a polyline of layer centroids.
//
// Definition: the reference mesh's nodes are grouped into layers of equal reference z (the mesh
// is structured along the axis, so every node lies on one of a few dozen planes z = const). The
// axis point of a layer is the plain mean of the *current* positions of that layer's nodes. The
// points are ordered from the fixed end (z = 0) to the free end (z = -L).
//
// Why node centroids: they move exactly with any rigid motion of the finger (a mean commutes with
// rotation and translation), need no element integration, and follow the cross-section's middle
// as it bends. They are not area-weighted: for an asymmetric cross-section (a1 != a2) the
// reference axis is not exactly straight, which is why angles are measured segment by segment
// against the same segment in the reference state (BendingAngle.hpp).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mesh/HexMesh.hpp"

namespace softgrain::postProcessing {

class FingerAxis {
public:
    // Groups the reference nodes into z-layers; nodes closer than layerTolerance (relative to
    // the finger's length) in z share a layer. Throws std::invalid_argument for fewer than two.
    explicit FingerAxis(const mesh::NodeCoordinates& reference, double layerTolerance = 1e-6);

    std::size_t layerCount() const { return layers_.size(); }
    // Reference z of each layer, from the fixed end (largest z) to the free end.
    const std::vector<double>& referenceZ() const { return referenceZ_; }

    // Axis points for the given node positions (same node order as the reference mesh).
    std::vector<Eigen::Vector3d> points(const mesh::NodeCoordinates& positions) const;

private:
    std::vector<std::vector<std::int32_t>> layers_;
    std::vector<double> referenceZ_;
};

} // namespace softgrain::postProcessing
