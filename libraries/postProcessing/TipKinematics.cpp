#include "postProcessing/TipKinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace softgrain::postProcessing {

double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

Eigen::Matrix3d bestFitRotation(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& current)
{
    if (reference.size() != current.size() || reference.size() < 3)
        throw std::invalid_argument("bestFitRotation: needs two lists of the same length, at least 3 points");
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), q0 = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < reference.size(); ++i) p0 += reference[i], q0 += current[i];
    p0 /= static_cast<double>(reference.size());
    q0 /= static_cast<double>(current.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < reference.size(); ++i) covariance += (reference[i] - p0) * (current[i] - q0).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
    // Rank 2 (a planar face) still fixes the rotation; rank 1 (points on a line) does not.
    if (svd.singularValues()(1) <= 1e-12 * svd.singularValues()(0))
        throw std::invalid_argument("bestFitRotation: the points lie on one line");
    const Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
    // A reflection is not a motion: flip the axis of the smallest singular value if needed.
    const double handedness = (v * u.transpose()).determinant() < 0 ? -1.0 : 1.0;
    return v * Eigen::Vector3d(1.0, 1.0, handedness).asDiagonal() * u.transpose();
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
    for (const std::int32_t node : tipNodes_) referenceTipPoints_.push_back(reference.nodes[static_cast<std::size_t>(node)]);
}

Eigen::Vector3d TipMeasurement::tipCentre(const mesh::NodeCoordinates& positions) const
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const std::int32_t node : tipNodes_) sum += positions[static_cast<std::size_t>(node)];
    return sum / static_cast<double>(tipNodes_.size());
}

Eigen::Matrix3d TipMeasurement::tipRotation(const mesh::NodeCoordinates& positions) const
{
    std::vector<Eigen::Vector3d> tipPoints;
    tipPoints.reserve(tipNodes_.size());
    for (const std::int32_t node : tipNodes_) tipPoints.push_back(positions[static_cast<std::size_t>(node)]);
    return bestFitRotation(referenceTipPoints_, tipPoints);
}

TipKinematics TipMeasurement::measure(const mesh::NodeCoordinates& positions) const
{
    const auto angles = segmentAngles(referenceAxis_, axis_.points(positions));
    const Eigen::Vector3d tipDirection = referenceAxis_.back() - referenceAxis_[referenceAxis_.size() - 2];
    const double board = angleDegrees(tipDirection, tipRotation(positions) * tipDirection);
    return {tipCentre(positions) - referenceTip_, *std::max_element(angles.begin(), angles.end()), angles.back(), board};
}

} // namespace softgrain::postProcessing
