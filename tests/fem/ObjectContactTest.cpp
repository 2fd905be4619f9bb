// Contact between the membrane and a rigid object (fem::ObjectContact, fem::RigidObject).
// References: Newton's third law (a free sphere bouncing off a free membrane block: the total
// linear momentum is the initial one to round-off) and Coulomb's law (a block on a membrane
// surface tilted by theta sticks for tan(theta) < mu and slides for tan(theta) > mu, accelerating
// at g (sin(theta) - mu cos(theta))). The shapes' distances against their closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "TestSupport.hpp"
#include "fem/ObjectContact.hpp"
#include "fem/RigidObject.hpp"

namespace softgrain::fem {
namespace {

const Material kRubber = NeoHookean::fromYoungAndPoisson(1e6, 0.3);

// A membrane and an object stepped together: the contact forces of x_n go to the membrane's next
// step and, reversed, to the object for the same averaged step.
struct ObjectScene {
    ExplicitSolver membrane;
    RigidObject object;
    ObjectContact contact;
    double dt = 0;
    ObjectLoad last;

    void step(const Eigen::Vector3d& objectWeight)
    {
        const bool first = membrane.stepCount() == 0;
        last = contact.apply(object, membrane.positions(), membrane.velocities(), dt, membrane.nextStepLoads());
        membrane.step(dt);
        object.advance(last.force + objectWeight, last.torque, first ? 0.5 * dt : dt, dt);
    }
    Eigen::Vector3d totalMomentum() const
    {
        Eigen::Vector3d p = object.momentum();
        const auto m = membrane.nodalMasses();
        for (std::size_t i = 0; i < m.size(); ++i) p += m[i] * membrane.velocities()[i];
        return p;
    }
};

ObjectContactLaw rubberContact(double elementSize, double friction, double dampingRatio)
{
    // Ten times the membrane's stiffness over one element: the contact's give is a small part
    // of the indentation.
    return {.normalStiffness = 10 * 1e6 / elementSize, .friction = friction, .dampingRatio = dampingRatio, .maxPenetration = 0.5 * elementSize};
}

} // namespace

TEST(ObjectContact, ShapesGiveTheirSignedDistanceAndNormal)
{
    const auto sphere = ObjectGeometry::sphere(0.01);
    EXPECT_NEAR(sphere.distance({0.0, 0.02, 0.0}).distance, 0.01, 1e-15);
    EXPECT_NEAR(sphere.distance({0.0, 0.02, 0.0}).normal.y(), 1.0, 1e-15);
    const auto cylinder = ObjectGeometry::cylinder(0.01, 0.04);
    EXPECT_NEAR(cylinder.distance({0.003, 0.004, 0.0}).distance, -0.005, 1e-15);   // inside, nearest the side
    EXPECT_NEAR(cylinder.distance({0.0, 0.0, 0.019}).distance, -0.001, 1e-15);     // inside, nearest a cap
    EXPECT_NEAR(cylinder.distance({0.0, 0.0, 0.019}).normal.z(), 1.0, 1e-15);
    EXPECT_NEAR(cylinder.distance({0.013, 0.0, 0.024}).distance, 0.005, 1e-15);    // outside the rim: 3-4-5
    const auto box = ObjectGeometry::box({0.02, 0.04, 0.06});
    EXPECT_NEAR(box.distance({0.0, 0.019, 0.0}).distance, -0.001, 1e-15);
    EXPECT_NEAR(box.distance({0.0, 0.019, 0.0}).normal.y(), 1.0, 1e-15);
    EXPECT_NEAR(box.distance({0.013, 0.024, 0.0}).distance, 0.005, 1e-15);         // outside an edge
    EXPECT_NEAR(box.volume(), 4.8e-5, 1e-18);
    // Rotated and moved: the world normal turns with the object.
    RigidObject o = RigidObject::solid(box, 1000, {1.0, 0.0, 0.0});
    o.state.rotation = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const SurfaceDistance d = o.distanceTo({1.0 - 0.019, 0.0, 0.0});   // the object's +y face now faces -x
    EXPECT_NEAR(d.distance, -0.001, 1e-12);
    EXPECT_NEAR(d.normal.x(), -1.0, 1e-12);
}

// A 3 mm sphere hits a free 10 x 10 x 6 mm rubber block off-centre and obliquely, with friction
// and contact damping: whatever the contact does, the membrane's and the sphere's momenta add up
// to the sphere's initial momentum. Measured: 1.8e-15 of it (two nodes of the 2 mm mesh carry the
// contact).
TEST(ObjectContact, AFreeSphereBouncingOffAFreeBlockKeepsTheTotalMomentum)
{
    const mesh::HexMesh block = mesh::boxMesh({-0.005, -0.005, -0.006}, {0.01, 0.01, 0.006}, {5, 5, 3});
    SolverOptions options;
    ExplicitSolver membrane(block, kRubber, options);
    RigidObject sphere = RigidObject::solid(ObjectGeometry::sphere(0.003), 2000, {0.0007, 0.0003, 0.0031});
    sphere.state.velocity = {0.2, 0.0, -1.0};
    ObjectContact contact(block, membrane.nodalMasses(), rubberContact(0.002, 0.5, 0.2));
    ObjectScene scene{std::move(membrane), sphere, std::move(contact), 0, {}};
    scene.dt = 0.5 * std::min(scene.membrane.stableTimeStep(), scene.contact.stepLimit());
    const Eigen::Vector3d initial = scene.object.momentum();
    double worst = 0;
    std::size_t mostContacts = 0;
    for (int n = 0; n < 4000; ++n) {
        scene.step(Eigen::Vector3d::Zero());
        worst = std::max(worst, (scene.totalMomentum() - initial).norm());
        mostContacts = std::max(mostContacts, scene.last.contacts);
    }
    std::cout << "bounce: up to " << mostContacts << " nodes in contact; sphere's velocity " << scene.object.state.velocity.transpose()
              << " m/s after " << 4000 * scene.dt << " s; largest momentum error " << worst / initial.norm() << " of the initial\n";
    EXPECT_GT(mostContacts, 0u);
    EXPECT_GT(scene.object.state.velocity.z(), 0.0);   // it bounced
    EXPECT_LT(worst, 1e-14 * initial.norm());
}

// Far too fast for the step (300 m/s: the sphere moves about a millimetre a step, the contact's
// maxPenetration, half a 2 mm element): the sphere's surface
// passes the block's nodes before any force acts, and the contact stops with the node and its
// depth instead of pushing nodes out of the sphere's far side.
TEST(ObjectContact, ATunnellingNodeStopsTheRunWithItsDepth)
{
    const mesh::HexMesh block = mesh::boxMesh({-0.005, -0.005, -0.006}, {0.01, 0.01, 0.006}, {5, 5, 3});
    ExplicitSolver membrane(block, kRubber, SolverOptions{});
    RigidObject sphere = RigidObject::solid(ObjectGeometry::sphere(0.003), 2000, {0.0, 0.0, 0.0031});
    sphere.state.velocity = {0.0, 0.0, -300.0};
    ObjectContact contact(block, membrane.nodalMasses(), rubberContact(0.002, 0.5, 0.2));
    ObjectScene scene{std::move(membrane), sphere, std::move(contact), 0, {}};
    scene.dt = 0.5 * std::min(scene.membrane.stableTimeStep(), scene.contact.stepLimit());
    try {
        for (int n = 0; n < 100; ++n) scene.step(Eigen::Vector3d::Zero());
        FAIL() << "the sphere passed through the block unnoticed";
    } catch (const std::runtime_error& e) {
        std::cout << e.what() << "\n";
        EXPECT_NE(std::string(e.what()).find("tunnelling"), std::string::npos);
    }
}

// A 9 x 9 x 1 mm steel plate on a rubber slab clamped at its base, mu = 0.5. Its weight first
// presses it down for 20 ms; then the weight tilts, over 20 ms, to theta from the slab's normal
// (the slab tilted), slowly against the contact's period so that the springs do not overshoot.
// Coulomb: at tan(theta) = 0.45 the plate stays put (moves 1.0 um, the slab's elastic shear); at
// 0.8 it slides at g (sin(theta) - mu cos(theta)) = 2.30 m/s^2. Measured 2.13 m/s^2 (-7.5 %):
// the contact's normal force summed over the nodes is 2.6 % above the plate's weight component
// (nodes at the plate's edges are pushed along tilted normals, which also resist the sliding),
// and the nodes' vibration against the contact springs turns their slip directions; the two are
// not separated here. Nearer the friction angle the same force errors weigh more: at 0.55 the
// acceleration came out 0.66 against 0.43 m/s^2.
namespace {
struct TiltResult {
    double displacement, acceleration;
};
TiltResult blockOnTiltedSlab(double tangent)
{
    const mesh::HexMesh slab = mesh::boxMesh({0, 0, 0}, {0.04, 0.02, 0.004}, {20, 10, 2});
    SolverOptions options;
    options.massDamping = 200;
    ExplicitSolver membrane(slab, kRubber, options);
    membrane.fixNodes(slab.nodesOf("zmin"));
    const RigidObject block = RigidObject::solid(ObjectGeometry::box({0.009, 0.009, 0.001}), 7800, {0.013, 0.01, 0.0045});
    ObjectContact contact(slab, membrane.nodalMasses(), rubberContact(0.002, 0.5, 1.0));
    ObjectScene scene{std::move(membrane), block, std::move(contact), 0, {}};
    scene.dt = 0.8 * std::min(scene.membrane.stableTimeStep(), scene.contact.stepLimit());
    const double theta = std::atan(tangent), g = 9.81, settle = 0.02, tilt = 0.02, end = 0.09;
    double t = 0, startX = 0, velocityAtMid = 0;
    const double mid = 0.05;
    while (t < end) {
        const double share = std::clamp((t - settle) / tilt, 0.0, 1.0);   // of the tilt
        const double angle = share * theta;
        scene.step(scene.object.mass * g * Eigen::Vector3d(std::sin(angle), 0.0, -std::cos(angle)));
        t += scene.dt;
        if (t <= settle + tilt) startX = scene.object.state.centre.x();
        if (t <= mid) velocityAtMid = scene.object.state.velocity.x();
    }
    const double acceleration = (scene.object.state.velocity.x() - velocityAtMid) / (end - mid);
    std::cout << "tan(theta) " << tangent << ": " << scene.last.contacts << " nodes in contact (" << scene.last.sticking
              << " sticking), the block moved " << scene.object.state.centre.x() - startX << " m after the tilt, acceleration "
              << acceleration << " m/s^2\n";
    return {scene.object.state.centre.x() - startX, acceleration};
}
} // namespace

TEST(ObjectContact, ABlockOnATiltedSurfaceSticksBelowTheFrictionAngleAndSlidesAbove)
{
    const double mu = 0.5, g = 9.81;
    const TiltResult below = blockOnTiltedSlab(0.45);
    const TiltResult above = blockOnTiltedSlab(0.8);
    const double theta = std::atan(0.8), expected = g * (std::sin(theta) - mu * std::cos(theta));
    std::cout << "sliding acceleration " << above.acceleration << " against Coulomb's " << expected << " m/s^2 (error "
              << above.acceleration / expected - 1 << ")\n";
    EXPECT_LT(std::abs(below.displacement), 2e-6);   // stuck: no more than the slab's elastic shear
    EXPECT_LT(std::abs(below.acceleration), 0.01 * expected);
    EXPECT_GT(above.displacement, 1e-3);
    EXPECT_NEAR(above.acceleration, expected, 0.1 * expected);
}

} // namespace softgrain::fem
