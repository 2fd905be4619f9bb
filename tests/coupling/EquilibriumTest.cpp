// Equilibrium by force residual (CoupledSolver Diagnostics membraneResidual, particleResidual):
// a heavy sphere on a soft cantilever plate under gravity, the scene of CoupledSolverTest's
// SoftPlateSinksAsItsBendingStiffnessSays. Reference: the plate at rest under a load is in
// equilibrium (both residuals near zero); the plate still moving is not, and an overdamped plate
// creeping towards its rest shape has a small kinetic energy but a large residual: the case the
// kinetic-energy ratio misses.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "SoftMembraneSettings.hpp"
#include "coupling/CoupledSolver.hpp"
#include "mesh/BoxMesh.hpp"

using namespace softgrain;

namespace {

constexpr double kTolerance = 5e-5;   // the default of controlDict equilibrium/tolerance

// The plate (L = 50 mm, h = 2.5 mm, E = 10 MPa) clamped at x = 0, a 4 mm tungsten sphere near its
// free end, gravity on; membraneDamping in 1/s (about 140 is critical for the loaded first mode,
// omega ~ 70 rad/s).
coupling::CoupledSolver sphereOnCantilever(double membraneDamping, bool adaptiveDamping = false)
{
    const double L = 0.05, h = 0.0025, b = 0.01;
    const auto plate = mesh::boxMesh({0.0, -0.5 * b, 0.0}, {L, b, h}, {40, 1, 2});
    auto s = coupledTests::tungstenOnPlateSettings(1e7);
    s.boundary = {"xmin", "", {"zmax"}};
    s.control.gravity = {0, 0, -9.81};
    s.control.quasiStatic.membraneDamping = membraneDamping;
    s.control.quasiStatic.adaptiveDamping = adaptiveDamping;
    s.control.quasiStatic.particleDamping = 140;
    dem::ParticleData particles;
    particles.addSphere({0.045, 0.0, h + 0.002 + 1e-7}, 0.002, 0, dem::MaterialTable{{"tungsten", 19300, 2.91e9, 0.38}}, 1);
    return coupling::CoupledSolver(s, plate, particles);
}

void runUntil(coupling::CoupledSolver& solver, double time)
{
    while (solver.time() < time) solver.advanceCycle();
}

// The diagnostics over [start, end]: the window runs from the older of the last two marks, so
// both are set at the start.
coupling::Diagnostics lookBetween(coupling::CoupledSolver& solver, double start, double end)
{
    runUntil(solver, start);
    solver.markEquilibriumWindow();
    solver.markEquilibriumWindow();
    runUntil(solver, end);
    return solver.diagnostics();
}

} // namespace

// Critically damped: moving 10 ms after the load appears (not in equilibrium), at rest by 0.5 s
// (in equilibrium, and the sink no longer changes).
TEST(Equilibrium, AMovingPlateIsNotInEquilibriumARelaxedOneIs)
{
    auto solver = sphereOnCantilever(140);
    const auto moving = lookBetween(solver, 0.005, 0.01);
    const auto relaxed = lookBetween(solver, 0.49, 0.5);
    const double z = solver.dem().particles().z[0];
    runUntil(solver, 0.55);
    const double creep = std::abs(solver.dem().particles().z[0] - z);
    std::printf("moving (t = 0.01 s): residual membrane %.3g, particle %.3g, E_kin/E_int %.3g\n"
                "relaxed (t = 0.5 s): residual membrane %.3g, particle %.3g, E_kin/E_int %.3g; sink changes by %.2e m over the next 0.05 s\n",
                moving.membraneResidual, moving.particleResidual, moving.kineticToInternal(), relaxed.membraneResidual, relaxed.particleResidual,
                relaxed.kineticToInternal(), creep);
    EXPECT_FALSE(moving.inEquilibrium(kTolerance));
    EXPECT_GT(moving.membraneResidual, 10 * kTolerance);   // measured 0.011
    EXPECT_TRUE(relaxed.inEquilibrium(kTolerance));
    EXPECT_LT(creep, 1e-7);
}

// Overdamped 30 times (4000 1/s): the plate creeps towards its rest shape with a kinetic energy a
// small fraction of the stored one, which a kinetic-energy check takes for quasi-static; the
// residual, alpha M v against the plate's forces, says it is not there yet. Its creep over the
// next 10 ms is the evidence.
TEST(Equilibrium, AnOverdampedCreepIsNotEquilibriumThoughItsKineticEnergyIsSmall)
{
    auto solver = sphereOnCantilever(4000);
    const auto creeping = lookBetween(solver, 0.19, 0.2);
    const double z = solver.dem().particles().z[0];
    runUntil(solver, 0.21);
    const double creep = std::abs(solver.dem().particles().z[0] - z);
    std::printf("overdamped (t = 0.2 s): residual membrane %.3g, particle %.3g, E_kin/E_int %.3g; the sphere sinks %.3g m more in 10 ms\n",
                creeping.membraneResidual, creeping.particleResidual, creeping.kineticToInternal(), creep);
    EXPECT_LT(creeping.kineticToInternal(), 0.01);
    EXPECT_FALSE(creeping.inEquilibrium(kTolerance));
    EXPECT_GT(creeping.membraneResidual, 10 * kTolerance);   // measured 0.0078
    EXPECT_GT(creep, 1e-5);
}

// quasiStatic/adaptiveDamping on an undamped plate: the membrane's damping becomes 2 omega of the
// mode it moves in (Underwood's Rayleigh quotient of its own forces), which relaxes the plate to
// equilibrium as the hand-chosen critical 140 1/s does; without it the plate still rings at 0.5 s.
// (In the filled finger it overdamps: docs/accuracyVsSpeed.md, "Long fingers".)
TEST(Equilibrium, AdaptiveDampingRelaxesAnUndampedPlate)
{
    auto undamped = sphereOnCantilever(0);
    const auto ringing = lookBetween(undamped, 0.49, 0.5);
    auto adaptive = sphereOnCantilever(0, true);
    const auto relaxed = lookBetween(adaptive, 0.49, 0.5);
    std::printf("t = 0.5 s, membraneDamping 0: residual membrane %.3g, particle %.3g; with adaptiveDamping: %.3g, %.3g\n",
                ringing.membraneResidual, ringing.particleResidual, relaxed.membraneResidual, relaxed.particleResidual);
    EXPECT_FALSE(ringing.inEquilibrium(kTolerance));   // measured: 9.8e-5 and 1.3e-3
    EXPECT_TRUE(relaxed.inEquilibrium(kTolerance));    // measured: 8.8e-7 and 1.6e-5
}
