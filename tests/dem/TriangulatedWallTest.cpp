// Particle contact with triangulated walls: one contact per physical contact across shared
// edges, continuous forces while sliding over them, and node reactions that balance the particle.
#include "DemTestScenes.hpp"

#include "dem/EffectiveProperties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace softgrain::dem {
namespace {

constexpr double radius = 2e-3;

double hertzForce(double overlap)
{
    const Material m = test::particleMaterial();
    return 4.0 / 3.0 * pairElasticity(m, m).effectiveModulus * std::sqrt(radius) * std::pow(overlap, 1.5);
}

// Two unit squares side by side in z = 0, each split along a diagonal: four triangles, the
// squares share the edge x = 0.
TriangulatedWall twoSquares(double halfWidth)
{
    const double L = halfWidth;
    return TriangulatedWall({-L, 0.0, 0.0, -L, L, L}, {-L, -L, L, L, -L, L}, {0, 0, 0, 0, 0, 0},
                            {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}}, 0);
}

// Reference: a sphere pressed by a fixed overlap onto a flat surface feels the Hertz force of
// that overlap wherever it is; sliding at the Coulomb limit it feels f F_n. The surface being
// made of triangles must not show: tolerance 1e-12 relative on the normal force (round-off), no
// step-to-step jump in the tangential force larger than 1e-6 of it, one contact at all times.
TEST(TriangulatedWall, SphereSlidingOverSharedEdgesFeelsSmoothSingleForce)
{
    // A sphere of enormous density, its depth, velocity and spin set every step: the steps move
    // it as prescribed (contact forces change its velocity by 1e-21 of the sliding speed), and
    // each step's force pass advances the spring by the sliding speed times the step.
    Material heavy = test::particleMaterial();
    heavy.density = 1e15;
    const MaterialTable materials{heavy};
    const double overlap = 1e-6, friction = 0.4, L = 5.0 * radius, speed = 0.2, dt = 1e-6;
    ParticleData particles;
    particles.addSphere({-0.6 * L, 0.3 * L, radius - overlap}, radius, 0, materials, 0, {speed, 0.0, 0.0});
    // Undamped (e = 1), so that the sliding force is exactly f F_n.
    DemSimulation sim(particles, materials, test::hertzMindlin(1.0, friction), {dt, 0.1 * radius, {}});
    auto& wall = sim.triangulatedWall(sim.addTriangulatedWall(twoSquares(L)));
    const double expectedNormal = hertzForce(overlap);
    double previousTangential = 0.0;
    int edgesCrossed = 0, previousTriangle = -1;
    const int steps = static_cast<int>(1.2 * L / (speed * dt));
    for (int step = 0; step < steps; ++step) {
        {   // prescribed sliding at constant speed and depth
            ParticleData& p = sim.particles();
            p.z[0] = radius - overlap;
            p.vx[0] = speed, p.vy[0] = 0.0, p.vz[0] = 0.0;
            p.wx[0] = 0.0, p.wy[0] = 0.0, p.wz[0] = 0.0;
        }
        sim.step();
        const ParticleData& p = std::as_const(sim).particles();
        const auto contacts = wall.contactsOf(0);
        ASSERT_EQ(contacts.size(), 1u) << "at x = " << p.x[0];
        if (previousTriangle >= 0 && contacts[0].triangle != previousTriangle)
            ++edgesCrossed;
        previousTriangle = contacts[0].triangle;
        const Vec3 f = p.force(0);
        EXPECT_NEAR(f.z / expectedNormal, 1.0, 1e-12);
        // Once the spring reaches the Coulomb limit the force stays at -f F_n.
        if (std::abs(f.x) > 0.999 * friction * f.z) {
            if (previousTangential != 0.0) {
                EXPECT_NEAR(f.x, previousTangential, 1e-6 * std::abs(f.x)) << "at x = " << p.x[0];
            }
            previousTangential = f.x;
        }
        // Linear momentum: the nodes carry exactly minus the particle's wall force.
        const Vec3 reaction = wall.totalNodeForce();
        EXPECT_NEAR(reaction.x, -f.x, 1e-12 * expectedNormal);
        EXPECT_NEAR(reaction.z, -f.z, 1e-12 * expectedNormal);
    }
    // The path y = 0.3 L, x from -0.6 L to 0.6 L crosses the left square's diagonal (x = -0.35 L)
    // and the shared edge (x = 0); the right square's diagonal (x = 0.65 L) lies beyond its end.
    // A spring lost at a crossing would drop the force to k_t v dt, well below f F_n.
    EXPECT_EQ(edgesCrossed, 2);
    EXPECT_NEAR(std::abs(previousTangential) / (friction * expectedNormal), 1.0, 1e-9);
}

// Reference: Hertz contact of a sphere with a straight edge is not a standard result, but the
// count is: a sphere above a convex ridge touches the ridge once; in a concave valley it touches
// both faces. Geometry: two faces inclined by 30 degrees meeting along the y axis.
TEST(TriangulatedWall, RidgeGivesOneContactValleyGivesTwo)
{
    const MaterialTable materials{test::particleMaterial()};
    const double L = 5.0 * radius, drop = L * std::tan(30.0 * M_PI / 180.0), overlap = 1e-6;
    for (const bool ridge : {true, false}) {
        const double side = ridge ? -drop : drop;
        TriangulatedWall roof({-L, 0.0, 0.0, -L, L, L}, {-L, -L, L, L, -L, L}, {side, 0, 0, side, side, side},
                              {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}}, 0);
        ParticleData particles;
        const double height = ridge ? radius - overlap : (radius - overlap) / std::cos(30.0 * M_PI / 180.0);
        particles.addSphere({0.0, 0.1 * L, height}, radius, 0, materials);
        DemSimulation sim(particles, materials, test::hertzMindlin(0.5, 0.4), {1e-7, 0.1 * radius, {}});
        auto& wall = sim.triangulatedWall(sim.addTriangulatedWall(std::move(roof)));
        sim.computeForces();
        ASSERT_EQ(wall.contactsOf(0).size(), ridge ? 1u : 2u);
        const Vec3 f = sim.particles().force(0);
        // Ridge: the edge alone pushes straight up with the Hertz force of the overlap. Valley:
        // each face pushes along its normal; the horizontal parts cancel.
        const double expected = ridge ? hertzForce(overlap) : 2.0 * hertzForce(overlap) * std::cos(30.0 * M_PI / 180.0);
        EXPECT_NEAR(f.z / expected, 1.0, 1e-9);
        EXPECT_NEAR(f.x / expected, 0.0, 1e-9);
    }
}

// Reference: Newton's third law through the barycentric weights. A moving, tilted mesh under a
// cloud of particles: the sum of node reactions equals minus the sum of the particles' wall
// forces to round-off (1e-12 relative), and so does the moment about the origin.
TEST(TriangulatedWall, NodeReactionsConserveMomentumAndMoment)
{
    const MaterialTable materials{test::particleMaterial()};
    const double L = 20.0 * radius;
    TriangulatedWall floor({-L, L, L, -L}, {-L, -L, L, L}, {0.0, 0.1 * L, 0.0, -0.1 * L}, {{0, 1, 2}, {0, 2, 3}}, 0);
    ParticleData particles;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) {
            const double x = -0.8 * L + 0.4 * L * i, y = -0.8 * L + 0.4 * L * j;
            const double surface = 0.05 * (x - y); // the plane through the four nodes
            particles.addSphere({x, y, surface + 0.9 * radius}, radius, 0, materials, 0, {0.01, -0.02, 0.0});
        }
    DemSimulation sim(particles, materials, test::hertzMindlin(0.5, 0.4), {1e-7, 0.1 * radius, {}});
    auto& wall = sim.triangulatedWall(sim.addTriangulatedWall(std::move(floor), WallMotion::nodeVelocities));
    std::vector<double> v(4, 0.003);
    wall.setNodeVelocities(v, v, v);
    sim.run(50);
    Vec3 particleForce, particleMoment, nodeMoment;
    std::size_t contacts = 0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
        for (const auto& c : wall.contactsOf(i)) {
            particleForce += c.force;
            particleMoment += cross(c.point, c.force);
            ++contacts;
        }
    for (std::size_t n = 0; n < wall.nodeCount(); ++n)
        nodeMoment += cross(wall.node(n), {wall.nodeForceX()[n], wall.nodeForceY()[n], wall.nodeForceZ()[n]});
    ASSERT_GT(contacts, 10u);
    const Vec3 reaction = wall.totalNodeForce();
    const double scale = norm(particleForce);
    EXPECT_NEAR(reaction.x, -particleForce.x, 1e-12 * scale);
    EXPECT_NEAR(reaction.y, -particleForce.y, 1e-12 * scale);
    EXPECT_NEAR(reaction.z, -particleForce.z, 1e-12 * scale);
    const double momentScale = norm(particleMoment);
    EXPECT_NEAR(nodeMoment.x, -particleMoment.x, 1e-10 * momentScale);
    EXPECT_NEAR(nodeMoment.y, -particleMoment.y, 1e-10 * momentScale);
    EXPECT_NEAR(nodeMoment.z, -particleMoment.z, 1e-10 * momentScale);
}

// A membrane is not infinitely heavy: with node masses the contact's reduced mass takes the wall's
// mass at the contact point, 1 / sum(w_k^2 / m_k) (one over its mobility). Reference: the restitution damping
// coefficient, proportional to sqrt(k m*) (ContactModel.hpp). A sphere at the centroid of one
// triangle (weights 1/3) whose nodes each weigh the sphere's mass m: wall mass 3 m, m* = 3/4 m, so
// the damping force is sqrt(3/4) of the fixed wall's; the elastic force is the same. Tolerance
// 1e-9 relative (round-off).
TEST(TriangulatedWall, NodeMassesEnterTheContactsReducedMass)
{
    const MaterialTable materials{test::particleMaterial()};
    const double L = 5.0 * radius, overlap = 0.01 * radius, speed = 0.1;
    const auto normalForce = [&](bool withMasses) {
        ParticleData particles;
        particles.addSphere({0.0, 0.0, radius - overlap}, radius, 0, materials, 0, {0.0, 0.0, -speed});
        DemSimulation sim(particles, materials, test::frictionlessHertz(0.5), {1e-7, 0.1 * radius, {}});
        TriangulatedWall triangle({-L, 2 * L, -L}, {-L, -L, 2 * L}, {0.0, 0.0, 0.0}, {{0, 1, 2}}, 0);
        if (withMasses) {
            const std::vector<double> mass(3, sim.particles().mass[0]);
            triangle.setNodeMasses(mass);
            WallContact atCentroid;
            atCentroid.triangle = 0;
            atCentroid.weight = {1.0 / 3, 1.0 / 3, 1.0 / 3};
            EXPECT_NEAR(1.0 / triangle.mobilityAt(atCentroid), 3 * mass[0], 1e-12 * mass[0]);
        }
        sim.addTriangulatedWall(std::move(triangle));
        sim.computeForces();
        return sim.particles().fz[0];
    };
    const double fixedWall = normalForce(false), membrane = normalForce(true), elastic = hertzForce(overlap);
    ASSERT_GT(fixedWall - elastic, 0.0) << "no damping force to compare";
    EXPECT_NEAR((membrane - elastic) / (fixedWall - elastic), std::sqrt(0.75), 1e-9);
}

// The contact search rejects a candidate triangle by its plane, a copy made whenever the nodes
// move. A wall moved onto a resting sphere, by less than half the skin (so that the candidates are
// not rebuilt), must touch it at once, whether moved by its node velocities (advance) or by new
// node positions (setNodePositions, the membrane's way); moved away, it must let go. Reference:
// the Hertz force of the overlap the move makes, 1e-9 relative (round-off); none without overlap.
TEST(TriangulatedWall, WallMovedOntoASphereTouchesItWithoutACandidateRebuild)
{
    const MaterialTable materials{test::particleMaterial()};
    const double L = 5.0 * radius, skin = 0.1 * radius, gap = 0.1 * skin, lift = 0.3 * skin, dt = 1e-3;
    ParticleData particles;
    particles.addSphere({0.3 * L, 0.2 * L, radius + gap}, radius, 0, materials, 0, {});
    DemSimulation sim(particles, materials, test::frictionlessHertz(1.0), {1e-7, skin, {}});
    auto& wall = sim.triangulatedWall(sim.addTriangulatedWall(twoSquares(L)));
    const std::size_t n = wall.nodeCount();
    const auto expectTouching = [&](bool touching, const char* after) {
        sim.computeForces();
        ASSERT_EQ(wall.contactsOf(0).size(), touching ? 1u : 0u) << after;
        if (touching)
            EXPECT_NEAR(sim.particles().fz[0] / hertzForce(lift - gap), 1.0, 1e-9) << after;
        else
            EXPECT_EQ(sim.particles().fz[0], 0.0) << after;
    };
    expectTouching(false, "at the start");

    const std::vector<double> still(n, 0.0), up(n, lift / dt);
    wall.setNodeVelocities(still, still, up);
    wall.advance(dt);
    expectTouching(true, "after advance moved the wall up onto the sphere");

    std::vector<double> x(n), y(n), z(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        x[k] = wall.node(k).x;
        y[k] = wall.node(k).y;
    }
    wall.setNodeVelocities(still, still, still);
    wall.setNodePositions(x, y, z);
    expectTouching(false, "after setNodePositions moved the wall back down");
    std::fill(z.begin(), z.end(), lift);
    wall.setNodePositions(x, y, z);
    expectTouching(true, "after setNodePositions moved the wall up onto the sphere");
}

} // namespace
} // namespace softgrain::dem
