#include "postProcessing/BendingStiffness.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace softgrain::postProcessing {

double signedAngleXZ(const Eigen::Vector3d& reference, const Eigen::Vector3d& current)
{
    const double cross = reference.x() * current.z() - reference.z() * current.x();
    const double dot = reference.x() * current.x() + reference.z() * current.z();
    return std::atan2(cross, dot) * 180.0 / std::numbers::pi;
}

BendingMeasurement::BendingMeasurement(const mesh::HexMesh& reference, double sense) : tip_(reference), sense_(sense >= 0 ? 1.0 : -1.0)
{
    double sum = 0;
    std::size_t count = 0;
    if (reference.faceGroups.count("fixed")) {
        for (const auto node : reference.nodesOf("fixed")) {
            sum += reference.nodes[static_cast<std::size_t>(node)].z();
            ++count;
        }
    }
    if (count > 0) fixedZ_ = sum / static_cast<double>(count);
    else {
        fixedZ_ = -1e300;
        for (std::size_t i = 0; i < reference.nodes.size(); ++i) fixedZ_ = std::max(fixedZ_, reference.nodes[i].z());
    }
}

BendingState BendingMeasurement::measure(const mesh::NodeCoordinates& positions) const
{
    const TipKinematics k = tip_.measure(positions);
    const auto points = tip_.axis().points(positions);
    const auto& reference = tip_.referenceAxis();
    const std::size_t n = points.size();
    BendingState s;
    s.displacement = k.displacement;
    s.phiMax = k.phiMax;
    s.phiTip = sense_ * signedAngleXZ(reference[n - 1] - reference[n - 2], points[n - 1] - points[n - 2]);
    s.tipHeight = fixedZ_ - tip_.tipCentre(positions).z();
    return s;
}

double bendingStiffness(double load, double tipHeight, double phiBeforeRad, double phiAfterRad)
{
    const double turn = phiBeforeRad - phiAfterRad;
    if (!(turn > 0))
        throw std::invalid_argument("the tip did not turn back under the load (phi_max - phi' = " + std::to_string(turn)
                                    + " rad): no bending stiffness in Eq. 6's sense");
    return load * tipHeight / turn;
}

double rampFactor(double time, double startTime, double rampTime)
{
    return std::clamp((time - startTime) / rampTime, 0.0, 1.0);
}

} // namespace softgrain::postProcessing
