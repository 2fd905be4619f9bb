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

// A vector that is zero until startTime, then rises linearly to `value` over rampTime (0: at
// once) and stays there: a prescribed object's velocity, or the pull on a free one.
struct VectorRamp {
    Eigen::Vector3d value = Eigen::Vector3d::Zero();
    double startTime = 0, rampTime = 0;
    [[nodiscard]] Eigen::Vector3d at(double t) const;
};

struct RigidObject {
    ObjectGeometry geometry;
    double mass = 0;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();   // about the centre, object axes
    ObjectMotion motion = ObjectMotion::free;
    VectorRamp prescribed;   // motion prescribed: the velocity of its translation
    // Motion free: held at rest until this time (while the fingers close on it), then free under
    // its contacts, its weight (mass times `gravity`) and the pull.
    double releaseTime = 0;
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
    VectorRamp pull;   // N, a load on a free object (a grasp's pull test)
    // The load on the object besides its contacts at time t (weight and pull, once released).
    [[nodiscard]] Eigen::Vector3d appliedLoad(double t) const
    {
        return movesFreely(t) ? Eigen::Vector3d(mass * gravity + pull.at(t)) : Eigen::Vector3d::Zero();
    }
    RigidBodyState state;   // pose and half-step velocities, as the tied rigid bodies'

    // A solid object of the given density at `centre`, axes along the world's, at rest.
    static RigidObject solid(const ObjectGeometry& geometry, double density, const Eigen::Vector3d& centre);

    // The surface seen from a world point: distance and the outward normal in world axes.
    [[nodiscard]] SurfaceDistance distanceTo(const Eigen::Vector3d& worldPoint) const;
    // Velocity of the object's material point at `worldPoint` (half step).
    [[nodiscard]] Eigen::Vector3d velocityAt(const Eigen::Vector3d& worldPoint) const;
    // One central-difference step from t_n = `time` under `force` and `torque` (about the centre,
    // world axes): v_(n+1/2) = v_(n-1/2) + dtAverage F / m, then the pose to t_(n+1). Gravity, if
    // any, is in `force`. A prescribed object takes its path's velocity at t_n + dt/2 and no
    // force; a free one before its releaseTime stays at rest.
    void advance(const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double dtAverage, double dt, double time = 0);
    // Whether contact forces move the object at time t (free and released).
    [[nodiscard]] bool movesFreely(double t) const { return motion == ObjectMotion::free && t >= releaseTime; }
    // Whether nothing can have moved it before t: free and held until t or later, or prescribed
    // to start at t or later.
    [[nodiscard]] bool restsUntil(double t) const { return motion == ObjectMotion::free ? releaseTime >= t : prescribed.startTime >= t; }
    [[nodiscard]] Eigen::Vector3d momentum() const { return mass * state.velocity; }
    // Angular momentum about the world origin.
    [[nodiscard]] Eigen::Vector3d angularMomentum() const;
};

} // namespace softgrain::fem
