#include "fem/RigidBody.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace softgrain::fem {

RigidBodyProperties RigidBodyProperties::box(double density, const Eigen::Vector3d& size, const Eigen::Vector3d& centre)
{
    RigidBodyProperties body;
    body.mass = density * size.prod();
    const Eigen::Vector3d s2 = size.cwiseAbs2();
    body.inertia = (body.mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
    body.centre = centre;
    return body;
}

Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& w)
{
    const double angle = w.norm();
    if (angle < 1e-300) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

} // namespace softgrain::fem
