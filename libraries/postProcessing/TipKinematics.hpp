#pragma once
// What tipDisplacement measures (paper's Sec. 2.1): the free end's displacement and the bending
// angle.
//
// - Tip reference point: the centre of the tip face, i.e. the mean of the current positions of
//   the nodes of face group "tip" (each node once). delta = current centre - reference centre
//   (the reference is the undeformed mesh, constant/membrane.msh).
// - Bending angle of an axis segment: the angle between the segment now and the same segment in
//   the reference state (FingerAxis.hpp). For the straight reference axis of a symmetric finger
//   this is the angle between the segment and -z. phi_max is the largest over all segments;
//   phi_tip is the last segment's (at the free end). Degrees, in [0, 180].
#include <vector>

#include <Eigen/Core>

#include "mesh/HexMesh.hpp"
#include "postProcessing/FingerAxis.hpp"

namespace softgrain::postProcessing {

// The angle between two vectors in degrees, accurate at small and large angles (atan2 of the
// cross and dot products rather than acos of a cosine).
double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Per-segment bending angles, degrees: segment i joins axis points i and i+1.
std::vector<double> segmentAngles(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& current);

struct TipKinematics {
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();   // of the tip face centre, m
    double phiMax = 0;              // deg
    double phiTip = 0;              // deg
};

class TipMeasurement {
public:
    // Throws std::invalid_argument when the mesh has no "tip" face group.
    explicit TipMeasurement(const mesh::HexMesh& reference);

    TipKinematics measure(const mesh::NodeCoordinates& positions) const;
    Eigen::Vector3d tipCentre(const mesh::NodeCoordinates& positions) const;
    const FingerAxis& axis() const { return axis_; }
    const std::vector<Eigen::Vector3d>& referenceAxis() const { return referenceAxis_; }

private:
    std::vector<std::int32_t> tipNodes_;
    Eigen::Vector3d referenceTip_;
    FingerAxis axis_;
    std::vector<Eigen::Vector3d> referenceAxis_;
};

} // namespace softgrain::postProcessing
