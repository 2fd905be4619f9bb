#pragma once
// What bendingStiffness measures (the paper's Eq. 6, ../shared/docs/model.md):
//
//     S_a = N' z' / (phi_max - phi')
//
// after actuation a tip load N' acts on the end board (contact with an object) and the tip turns
// back from phi_max to phi'. Our reading, exactly (docs/postProcessing.md, "bendingStiffness"):
//
// - N' is the magnitude of the tip load, N.
// - z' is the tip height after loading: the vertical distance from the fixed end (the mean
//   reference z of face group "fixed") down to the current tip face centre, z' = z_fixed - z_tip,
//   m. For the default, horizontal load N' z' is the load's moment about the fixed end; for a
//   straight finger z' = L - delta_z.
// - phi is the *signed* angle of the last axis segment (tipDisplacement's phi_tip, the slope at
//   the free end) in the bending plane x-z, positive in the sense the load turns back: the load's
//   x component points against it. With that sign phi_max - phi' > 0 for a load that opposes
//   the bending, and a straight finger (phi_max = 0) gets phi' < 0. Radians in S_a.
#include <Eigen/Core>

#include "mesh/HexMesh.hpp"
#include "postProcessing/TipKinematics.hpp"

namespace softgrain::postProcessing {

// The signed angle (deg) from segment `reference` to segment `current`, both projected on the
// x-z plane; positive when a segment along -z turns towards +x.
double signedAngleXZ(const Eigen::Vector3d& reference, const Eigen::Vector3d& current);

struct BendingState {
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();   // tip face centre, m (as tipDisplacement)
    double phiMax = 0;     // deg, unsigned, as tipDisplacement
    double phiTip = 0;     // deg, signed tip-segment angle, positive in the bending sense (see above)
    double tipHeight = 0;  // z' = z_fixed - z_tip, m
};

class BendingMeasurement {
public:
    // sense = +1 when bending towards +x counts positive, -1 for towards -x. Throws
    // std::invalid_argument when the mesh lacks the "tip" face group.
    BendingMeasurement(const mesh::HexMesh& reference, double sense);

    BendingState measure(const mesh::NodeCoordinates& positions) const;
    double fixedEndZ() const { return fixedZ_; }

private:
    TipMeasurement tip_;
    double sense_;
    double fixedZ_;
};

// Eq. 6 with the angles in radians: N m/rad. Throws std::invalid_argument when the angle did not
// change in the load's sense (phiBefore <= phiAfter).
double bendingStiffness(double load, double tipHeight, double phiBeforeRad, double phiAfterRad);

// The load factor of a linear ramp from startTime over rampTime, then held: clamp((t - t0)/tr, 0, 1).
double rampFactor(double time, double startTime, double rampTime);

} // namespace softgrain::postProcessing
