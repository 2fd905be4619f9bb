#pragma once
// A rigid body with 6 degrees of freedom (the steel end board). Tied nodes follow it; the forces
// on them go to it. Its stiffness is 10^6 times the membrane's, so rigid is the model it needs.
#include <Eigen/Core>

namespace softgrain::fem {

struct RigidBodyProperties {
    double mass = 0;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // about the centre, axes of the world at tie time
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();

    // A solid box of the given density and edge lengths, axes along the world axes.
    static RigidBodyProperties box(double density, const Eigen::Vector3d& size, const Eigen::Vector3d& centre);
};

struct RigidBodyState {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // at the half step
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();   // world frame, at the half step
    // Internal force and torque of the tied nodes at the last step (adaptive damping's quotient).
    Eigen::Vector3d previousInternalForce = Eigen::Vector3d::Zero();
    Eigen::Vector3d previousInternalTorque = Eigen::Vector3d::Zero();
};

// Rotation matrix exp([w]x) by Rodrigues' formula.
Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& w);

} // namespace softgrain::fem
