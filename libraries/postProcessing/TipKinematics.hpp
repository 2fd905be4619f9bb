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
// - Tip angle of the end board: the end board is rigid and tied to the tip face, so the tip face's
//   nodes move as one rigid body. Their best-fit rotation R (Kabsch: the SVD of their
//   cross-covariance, exact for a rigid motion) turns the finger's reference direction at the
//   tip d (the last reference axis segment) into R d; phi_board is the angle between the two.
//   Unlike phi_tip, it is the tip's own angle, not a chord's (the paper's L / rho, Fig. 11),
//   and no wrinkle of the axis enters it.
#include <vector>

#include <Eigen/Core>

#include "mesh/HexMesh.hpp"
#include "postProcessing/FingerAxis.hpp"

namespace softgrain::postProcessing {

// The angle between two vectors in degrees, accurate at small and large angles (atan2 of the
// cross and dot products rather than acos of a cosine).
double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// The rotation that best maps the reference points onto the current ones in the least-squares
// sense, after removing the centroids (Kabsch); a proper rotation (det +1). Needs three points
// not on one line; throws std::invalid_argument otherwise or for lists of different lengths.
Eigen::Matrix3d bestFitRotation(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& current);

// Per-segment bending angles, degrees: segment i joins axis points i and i+1.
std::vector<double> segmentAngles(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& current);

struct TipKinematics {
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();   // of the tip face centre, m
    double phiMax = 0;              // deg
    double phiTip = 0;              // deg
    double phiBoard = 0;            // deg: the tip face's (end board's) rotation of the tip direction
};

class TipMeasurement {
public:
    // Throws std::invalid_argument when the mesh has no "tip" face group.
    explicit TipMeasurement(const mesh::HexMesh& reference);

    TipKinematics measure(const mesh::NodeCoordinates& positions) const;
    Eigen::Vector3d tipCentre(const mesh::NodeCoordinates& positions) const;
    Eigen::Vector3d referenceTipCentre() const { return referenceTip_; }
    // The tip face's best-fit rotation from the reference (the end board's, Kabsch).
    Eigen::Matrix3d tipRotation(const mesh::NodeCoordinates& positions) const;
    const FingerAxis& axis() const { return axis_; }
    const std::vector<Eigen::Vector3d>& referenceAxis() const { return referenceAxis_; }

private:
    std::vector<std::int32_t> tipNodes_;
    Eigen::Vector3d referenceTip_;
    FingerAxis axis_;
    std::vector<Eigen::Vector3d> referenceAxis_;
    std::vector<Eigen::Vector3d> referenceTipPoints_;
};

} // namespace softgrain::postProcessing
