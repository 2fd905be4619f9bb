// Results are bitwise independent of the thread count (element colouring, fixed-order sums).
#include <gtest/gtest.h>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

SolverState runWithThreads(int threads, Formulation formulation)
{
    const mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {0.1, 0.02, 0.02}, {20, 4, 4});
    SolverOptions options;
    options.formulation = formulation;
    options.density = 950;
    options.threads = threads;
    options.kineticDamping = true;
    ExplicitSolver solver(beam, NeoHookean::fromShearAndPoisson(4.81e4, 0.48), options);
    solver.fixNodes(beam.nodesOf("xmin"));
    solver.addFollowerPressure("ymin", [](double t) { return 2e3 * std::min(1.0, t / 0.05); });
    const double dt = 0.8 * solver.elementTimeStepEstimate();
    for (int n = 0; n < 500; ++n) solver.step(dt);
    return solver.saveState();
}

void expectIdentical(Formulation formulation)
{
    const SolverState one = runWithThreads(1, formulation);
    const SolverState two = runWithThreads(2, formulation);
    EXPECT_TRUE(one.position.x == two.position.x && one.position.y == two.position.y && one.position.z == two.position.z);
    EXPECT_TRUE(one.velocity.x == two.velocity.x && one.velocity.y == two.velocity.y && one.velocity.z == two.velocity.z);
    EXPECT_EQ(one.energy.internal, two.energy.internal);
    EXPECT_EQ(one.energy.kinetic, two.energy.kinetic);
    EXPECT_EQ(one.energy.externalWork, two.energy.externalWork);
    double moved = 0;
    for (std::size_t i = 0; i < one.position.size(); ++i) moved = std::max(moved, std::abs(one.velocity.y[i]));
    EXPECT_GT(moved, 0.0) << "the test would pass trivially if nothing moved";
}

TEST(Determinism, OneAndTwoThreadsBitwiseIdenticalOnePoint) { expectIdentical(Formulation::onePointHourglass); }
TEST(Determinism, OneAndTwoThreadsBitwiseIdenticalFBar) { expectIdentical(Formulation::fBar); }

TEST(Restart, SaveAndRestoreContinuesIdentically)
{
    const mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {0.1, 0.02, 0.02}, {10, 2, 2});
    SolverOptions options;
    ExplicitSolver solver(beam, NeoHookean::fromShearAndPoisson(4.81e4, 0.48), options);
    solver.fixNodes(beam.nodesOf("xmin"));
    solver.addSurfaceTraction("xmax", {0, -500, 0});
    const double dt = solver.stableTimeStep();
    for (int n = 0; n < 200; ++n) solver.step(dt);
    const SolverState saved = solver.saveState();
    for (int n = 0; n < 200; ++n) solver.step(dt);
    const SolverState straight = solver.saveState();
    solver.restoreState(saved);
    for (int n = 0; n < 200; ++n) solver.step(dt);
    EXPECT_TRUE(solver.positions().y == straight.position.y);
    EXPECT_EQ(solver.time(), straight.time);
    EXPECT_EQ(solver.energy().externalWork, straight.energy.externalWork);
}

} // namespace
} // namespace softgrain::fem
