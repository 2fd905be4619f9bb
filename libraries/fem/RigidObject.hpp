#pragma once
// A rigid object a gripper grasps: a sphere, a capped cylinder or a box, free (6 degrees of
// freedom under its contacts and weight) or moved at a prescribed velocity. Its surface is given
// analytically, by the closest point and outward normal in the object's own frame, so that a
// contact needs no mesh of the object (docs/model.md, "Objects").
//
// Advanced by the central-difference rule of the membrane's own nodes and rigid bodies
// (ExplicitSolver::advanceRigidBodies), with the same averaged step: a contact force applied to
// both the object and the membrane for the same step changes their momenta by exactly opposite
// amounts.
#include <Eigen/Core>

#include "fem/RigidBody.hpp"

namespace softgrain::fem {

enum class ObjectShape { sphere, cylinder, box };

// The surface seen from a point in the object's frame.
struct SurfaceDistance {
    double distance = 0;        // signed: < 0 inside the object
    Eigen::Vector3d normal;     // unit, outward, at the surface point nearest the query
};

struct ObjectGeometry {
    ObjectShape shape = ObjectShape::sphere;
    double radius = 0;                                    // sphere, cylinder
    double length = 0;                                    // cylinder, along the object's z axis
    Eigen::Vector3d size = Eigen::Vector3d::Zero();       // box edge lengths

    static ObjectGeometry sphere(double radius);
    static ObjectGeometry cylinder(double radius, double length);
    static ObjectGeometry box(const Eigen::Vector3d& size);

    // Signed distance and outward normal at point p of the object's frame (centre at the origin).
    [[nodiscard]] SurfaceDistance distance(const Eigen::Vector3d& p) const;
    [[nodiscard]] double volume() const;
    // Inertia about the centre of the solid of unit mass, object axes.
    [[nodiscard]] Eigen::Matrix3d unitInertia() const;
    // Radius of the sphere about the centre that holds the object (for a bounding test).
    [[nodiscard]] double boundingRadius() const;
};

enum class ObjectMotion { free, prescribed };

struct RigidObject {
    ObjectGeometry geometry;
    double mass = 0;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();   // about the centre, object axes
    ObjectMotion motion = ObjectMotion::free;
    Eigen::Vector3d prescribedVelocity = Eigen::Vector3d::Zero();   // prescribed motion: a translation
    RigidBodyState state;   // pose and half-step velocities, as the tied rigid bodies'

    // A solid object of the given density at `centre`, axes along the world's, at rest.
    static RigidObject solid(const ObjectGeometry& geometry, double density, const Eigen::Vector3d& centre);

    // The surface seen from a world point: distance and the outward normal in world axes.
    [[nodiscard]] SurfaceDistance distanceTo(const Eigen::Vector3d& worldPoint) const;
    // Velocity of the object's material point at `worldPoint` (half step).
    [[nodiscard]] Eigen::Vector3d velocityAt(const Eigen::Vector3d& worldPoint) const;
    // One central-difference step under `force` and `torque` (about the centre, world axes) at
    // t_n: v_(n+1/2) = v_(n-1/2) + dtAverage F / m, then the pose to t_(n+1). Gravity, if any, is
    // in `force`. A prescribed object keeps its velocity and takes no force.
    void advance(const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double dtAverage, double dt);
    [[nodiscard]] Eigen::Vector3d momentum() const { return mass * state.velocity; }
    // Angular momentum about the world origin.
    [[nodiscard]] Eigen::Vector3d angularMomentum() const;
};

} // namespace softgrain::fem
