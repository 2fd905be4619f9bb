#include "fem/RigidObject.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

namespace softgrain::fem {

ObjectGeometry ObjectGeometry::sphere(double radius)
{
    if (!(radius > 0)) throw std::invalid_argument("sphere: the radius must be positive");
    ObjectGeometry g;
    g.shape = ObjectShape::sphere;
    g.radius = radius;
    return g;
}

ObjectGeometry ObjectGeometry::cylinder(double radius, double length)
{
    if (!(radius > 0) || !(length > 0)) throw std::invalid_argument("cylinder: the radius and the length must be positive");
    ObjectGeometry g;
    g.shape = ObjectShape::cylinder;
    g.radius = radius;
    g.length = length;
    return g;
}

ObjectGeometry ObjectGeometry::box(const Eigen::Vector3d& size)
{
    if (!(size.minCoeff() > 0)) throw std::invalid_argument("box: every edge length must be positive");
    ObjectGeometry g;
    g.shape = ObjectShape::box;
    g.size = size;
    return g;
}

SurfaceDistance ObjectGeometry::distance(const Eigen::Vector3d& p) const
{
    switch (shape) {
    case ObjectShape::sphere: {
        const double r = p.norm();
        return {r - radius, r > 0 ? Eigen::Vector3d(p / r) : Eigen::Vector3d::UnitZ()};
    }
    case ObjectShape::cylinder: {
        // The side (radial) and the caps (axial): outside a corner, the distance to the rim.
        const double r = std::hypot(p.x(), p.y());
        const Eigen::Vector3d radial = r > 0 ? Eigen::Vector3d(p.x() / r, p.y() / r, 0) : Eigen::Vector3d::UnitX();
        const Eigen::Vector3d axial(0, 0, p.z() >= 0 ? 1.0 : -1.0);
        const double side = r - radius, cap = std::abs(p.z()) - 0.5 * length;
        if (side > 0 || cap > 0) {
            const double a = std::max(side, 0.0), b = std::max(cap, 0.0), d = std::hypot(a, b);
            return {d, (a * radial + b * axial) / d};
        }
        return side > cap ? SurfaceDistance{side, radial} : SurfaceDistance{cap, axial};
    }
    case ObjectShape::box: {
        const Eigen::Vector3d half = 0.5 * size;
        const Eigen::Vector3d q = p.cwiseAbs() - half;
        const Eigen::Vector3d sign(p.x() >= 0 ? 1.0 : -1.0, p.y() >= 0 ? 1.0 : -1.0, p.z() >= 0 ? 1.0 : -1.0);
        if (q.maxCoeff() > 0) {
            const Eigen::Vector3d outside = q.cwiseMax(0.0);
            const double d = outside.norm();
            return {d, sign.cwiseProduct(outside) / d};
        }
        Eigen::Index axis = 0;
        const double d = q.maxCoeff(&axis);   // the nearest face
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n(axis) = sign(axis);
        return {d, n};
    }
    }
    return {};
}

double ObjectGeometry::volume() const
{
    switch (shape) {
    case ObjectShape::sphere: return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    case ObjectShape::cylinder: return std::numbers::pi * radius * radius * length;
    case ObjectShape::box: return size.prod();
    }
    return 0;
}

Eigen::Matrix3d ObjectGeometry::unitInertia() const
{
    switch (shape) {
    case ObjectShape::sphere: return (0.4 * radius * radius) * Eigen::Matrix3d::Identity();
    case ObjectShape::cylinder: {
        const double across = (3 * radius * radius + length * length) / 12.0;
        return Eigen::Vector3d(across, across, 0.5 * radius * radius).asDiagonal();
    }
    case ObjectShape::box: {
        const Eigen::Vector3d s2 = size.cwiseAbs2();
        return (Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()) / 12.0).asDiagonal();
    }
    }
    return Eigen::Matrix3d::Identity();
}

double ObjectGeometry::boundingRadius() const
{
    switch (shape) {
    case ObjectShape::sphere: return radius;
    case ObjectShape::cylinder: return std::hypot(radius, 0.5 * length);
    case ObjectShape::box: return 0.5 * size.norm();
    }
    return 0;
}

RigidObject RigidObject::solid(const ObjectGeometry& geometry, double density, const Eigen::Vector3d& centre)
{
    if (!(density > 0)) throw std::invalid_argument("object: the density must be positive");
    RigidObject o;
    o.geometry = geometry;
    o.mass = density * geometry.volume();
    o.inertia = o.mass * geometry.unitInertia();
    o.state.centre = centre;
    return o;
}

SurfaceDistance RigidObject::distanceTo(const Eigen::Vector3d& worldPoint) const
{
    const SurfaceDistance local = geometry.distance(state.rotation.transpose() * (worldPoint - state.centre));
    return {local.distance, state.rotation * local.normal};
}

Eigen::Vector3d RigidObject::velocityAt(const Eigen::Vector3d& worldPoint) const
{
    return state.velocity + state.angularVelocity.cross(worldPoint - state.centre);
}

Eigen::Vector3d VectorRamp::at(double t) const
{
    if (t < startTime) return Eigen::Vector3d::Zero();
    if (rampTime <= 0 || t >= startTime + rampTime) return value;
    return value * ((t - startTime) / rampTime);
}

void RigidObject::advance(const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double dtAverage, double dt, double time)
{
    if (motion == ObjectMotion::prescribed) {
        state.velocity = prescribed.at(time + 0.5 * dt);
        state.angularVelocity.setZero();
    } else if (!movesFreely(time)) {
        state.velocity.setZero();
        state.angularVelocity.setZero();
    } else {
        const Eigen::Matrix3d inertiaWorld = state.rotation * inertia * state.rotation.transpose();
        const Eigen::Vector3d gyroscopic = state.angularVelocity.cross(inertiaWorld * state.angularVelocity);
        state.velocity += dtAverage * force / mass;
        state.angularVelocity += dtAverage * inertiaWorld.inverse() * (torque - gyroscopic);
    }
    state.centre += dt * state.velocity;
    state.rotation = rotationFromVector(dt * state.angularVelocity) * state.rotation;
}

Eigen::Vector3d RigidObject::angularMomentum() const
{
    const Eigen::Matrix3d inertiaWorld = state.rotation * inertia * state.rotation.transpose();
    return state.centre.cross(mass * state.velocity) + inertiaWorld * state.angularVelocity;
}

} // namespace softgrain::fem
