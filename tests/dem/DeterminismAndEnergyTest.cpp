// Thread-count independence of the deterministic force mode, energy conservation of the
// undamped, frictionless system, and the particles' state read or changed between steps (the
// state lives in the force sweep's packed records; ParticleData is written from them on access).
#include "DemTestScenes.hpp"

#include "dem/EffectiveProperties.hpp"
#include "dem/TimeStep.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <random>

namespace softgrain::dem {
namespace {

// Particles on a jittered lattice in a box of six planes plus a tilted triangulated floor,
// random velocities; polydisperse (radii 1 to 1.5 mm).
DemSimulation boxOfParticles(int perSide, const ContactModel& model, double dt, bool withGravity, unsigned seed,
                             bool threadSmallScene)
{
    const MaterialTable materials{test::particleMaterial()};
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double spacing = 3.4e-3, box = spacing * perSide;
    ParticleData p;
    for (int i = 0; i < perSide; ++i)
        for (int j = 0; j < perSide; ++j)
            for (int k = 0; k < perSide; ++k)
                p.addSphere({spacing * (i + 0.5) + 1e-4 * unit(random), spacing * (j + 0.5) + 1e-4 * unit(random),
                             spacing * (k + 0.5) + 1e-4 * unit(random)},
                            1.25e-3 + 0.25e-3 * unit(random), 0, materials, 0,
                            {unit(random), unit(random), unit(random)});
    DemSettings settings{dt, 2e-4, withGravity ? Vec3{0.0, 0.0, -9.81} : Vec3{}};
    if (threadSmallScene)
        settings.minimumParticlesForThreads = 0;
    DemSimulation sim(std::move(p), materials, model, settings);
    sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0));
    sim.addPlaneWall(PlaneWall({box, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 0));
    sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0));
    sim.addPlaneWall(PlaneWall({0.0, box, 0.0}, {0.0, -1.0, 0.0}, 0));
    sim.addPlaneWall(PlaneWall({0.0, 0.0, box}, {0.0, 0.0, -1.0}, 0));
    // The floor: two triangles, slightly tilted.
    sim.addTriangulatedWall(TriangulatedWall({-box, 2 * box, 2 * box, -box}, {-box, -box, 2 * box, 2 * box},
                                             {0.0, 0.3e-3, 0.6e-3, 0.3e-3}, {{0, 1, 2}, {0, 2, 3}}, 0));
    return sim;
}

// Reference: the definition of the mode. Tolerance: bitwise equality of every force, torque and
// position after 200 steps of a frictional, damped, colliding scene.
TEST(Determinism, OneAndTwoThreadsGiveIdenticalResults)
{
    const auto run = [](int threads) {
        const int saved = omp_get_max_threads();
        omp_set_num_threads(threads);
        DemSimulation sim = boxOfParticles(8, test::hertzMindlin(0.5, 0.5), 2e-7, true, 42, true);
        sim.run(200);
        omp_set_num_threads(saved);
        return sim.particles();
    };
    const ParticleData one = run(1), two = run(2);
    ASSERT_EQ(one.size(), two.size());
    std::size_t differences = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
        differences += one.fx[i] != two.fx[i] || one.fy[i] != two.fy[i] || one.fz[i] != two.fz[i];
        differences += one.tx[i] != two.tx[i] || one.ty[i] != two.ty[i] || one.tz[i] != two.tz[i];
        differences += one.x[i] != two.x[i] || one.y[i] != two.y[i] || one.z[i] != two.z[i];
    }
    EXPECT_EQ(differences, 0u);
    double largestForce = 0.0;
    for (std::size_t i = 0; i < one.size(); ++i)
        largestForce = std::max(largestForce, std::abs(one.fz[i]));
    EXPECT_GT(largestForce, 0.0); // the scene does collide
}

// Every field a step changes, compared bit for bit.
std::size_t differingValues(const ParticleData& a, const ParticleData& b)
{
    std::size_t differences = a.size() == b.size() ? 0 : 1;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        differences += a.x[i] != b.x[i] || a.y[i] != b.y[i] || a.z[i] != b.z[i];
        differences += a.vx[i] != b.vx[i] || a.vy[i] != b.vy[i] || a.vz[i] != b.vz[i];
        differences += a.wx[i] != b.wx[i] || a.wy[i] != b.wy[i] || a.wz[i] != b.wz[i];
        differences += a.fx[i] != b.fx[i] || a.fy[i] != b.fy[i] || a.fz[i] != b.fz[i];
        differences += a.tx[i] != b.tx[i] || a.ty[i] != b.ty[i] || a.tz[i] != b.tz[i];
    }
    return differences;
}

// Reference: a read is not an event of the simulation. Tolerance: bitwise equality of positions,
// velocities, forces and torques after 200 steps, with the particles, the contact energy and a
// restart state read after every step of one run and never in the other.
TEST(ParticleAccess, ReadingBetweenStepsChangesNothing)
{
    DemSimulation quiet = boxOfParticles(6, test::hertzMindlin(0.5, 0.5), 2e-7, true, 7, true);
    DemSimulation watched = boxOfParticles(6, test::hertzMindlin(0.5, 0.5), 2e-7, true, 7, true);
    quiet.run(200);
    double sum = 0.0;
    for (int s = 0; s < 200; ++s) {
        watched.step();
        const DemSimulation& view = watched;
        sum += view.particles().x[0] + view.contactElasticEnergy();
        if (s % 7 == 0)
            sum += static_cast<double>(watched.saveState().pairSprings.size());
    }
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_EQ(differingValues(quiet.particles(), watched.particles()), 0u);
}

// Reference: setVelocityDrag's definition, v and w times exp(-rate dt) at the end of each step,
// done here by hand through the non-const particles() after each step (which the next step must
// then pack again). Tolerance: bitwise equality after 200 steps; and the drag must have slowed
// the particles (kinetic energy below the undragged run's).
TEST(ParticleAccess, DragEqualsScalingTheVelocitiesAfterEveryStep)
{
    const double rate = 500.0, dt = 2e-7;
    DemSimulation dragged = boxOfParticles(6, test::hertzMindlin(0.5, 0.5), dt, true, 7, true);
    DemSimulation byHand = boxOfParticles(6, test::hertzMindlin(0.5, 0.5), dt, true, 7, true);
    DemSimulation free = boxOfParticles(6, test::hertzMindlin(0.5, 0.5), dt, true, 7, true);
    dragged.setVelocityDrag(rate);
    dragged.run(200);
    free.run(200);
    const double factor = std::exp(-rate * dt);
    for (int s = 0; s < 200; ++s) {
        byHand.step();
        ParticleData& p = byHand.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            p.vx[i] *= factor; p.vy[i] *= factor; p.vz[i] *= factor;
            p.wx[i] *= factor; p.wy[i] *= factor; p.wz[i] *= factor;
        }
    }
    EXPECT_EQ(differingValues(dragged.particles(), byHand.particles()), 0u);
    EXPECT_LT(dragged.particles().kineticEnergy(), 0.99 * free.particles().kineticEnergy());
    EXPECT_THROW(dragged.setVelocityDrag(-1.0), std::invalid_argument);
}

// Reference: Hamiltonian mechanics: without damping and friction, kinetic plus Hertz elastic
// energy is constant; velocity Verlet keeps its error bounded (no drift) and O(dt^2). Tolerance:
// 1e-4 relative over the run (the requirement), with dt = t_c / 200 at the largest
// relative speed (measured: 5.1e-5; with t_c / 100 it is 2.2e-4, four times more, as O(dt^2) says).
TEST(Energy, ElasticFrictionlessCollisionsConserveEnergy)
{
    const Material m = test::particleMaterial();
    const double radius = 1.0e-3, mass = m.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double tc = hertzContactTime(0.5 * mass, 0.5 * radius, pairElasticity(m, m).effectiveModulus, 3.5);
    const double stepsPerContact = 200.0;
    DemSimulation sim = boxOfParticles(4, test::frictionlessHertz(1.0), tc / stepsPerContact, false, 9, false);
    sim.computeForces();
    const double initial = sim.particles().kineticEnergy() + sim.contactElasticEnergy();
    double largestError = 0.0, contactSteps = 0.0;
    for (int step = 0; step < static_cast<int>(200 * stepsPerContact); ++step) {
        sim.step();
        const double energy = sim.particles().kineticEnergy() + sim.contactElasticEnergy();
        largestError = std::max(largestError, std::abs(energy / initial - 1.0));
        contactSteps += static_cast<double>(sim.particleContactCount());
    }
    const double collisions = contactSteps * sim.settings().timeStep / tc;
    std::printf("energy: largest relative error %.3g over about %.0f particle collisions\n", largestError, collisions);
    EXPECT_GT(collisions, 100.0);
    EXPECT_LT(largestError, 1e-4);
}

} // namespace
} // namespace softgrain::dem
