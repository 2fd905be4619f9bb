#include "postProcessing/TipKinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

namespace softgrain::postProcessing {

double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

std::vector<double> segmentAngles(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& current)
{
    if (reference.size() != current.size()) throw std::invalid_argument("segmentAngles: axes of different lengths");
    std::vector<double> angles;
    for (std::size_t i = 0; i + 1 < reference.size(); ++i)
        angles.push_back(angleDegrees(reference[i + 1] - reference[i], current[i + 1] - current[i]));
    return angles;
}

TipMeasurement::TipMeasurement(const mesh::HexMesh& reference) : axis_(reference.nodes)
{
    if (!reference.faceGroups.count("tip")) throw std::invalid_argument("the mesh has no face group 'tip'");
    tipNodes_ = reference.nodesOf("tip");
    referenceTip_ = tipCentre(reference.nodes);
    referenceAxis_ = axis_.points(reference.nodes);
}

Eigen::Vector3d TipMeasurement::tipCentre(const mesh::NodeCoordinates& positions) const
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const std::int32_t node : tipNodes_) sum += positions[static_cast<std::size_t>(node)];
    return sum / static_cast<double>(tipNodes_.size());
}

TipKinematics TipMeasurement::measure(const mesh::NodeCoordinates& positions) const
{
    const auto angles = segmentAngles(referenceAxis_, axis_.points(positions));
    return {tipCentre(positions) - referenceTip_, *std::max_element(angles.begin(), angles.end()), angles.back()};
}

} // namespace softgrain::postProcessing
