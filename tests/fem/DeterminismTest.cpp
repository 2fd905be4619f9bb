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

// A block shrinking freely under an eigenstrain ramp (eps = -0.3 in 0.05 s), stepped at
// stableTimeStep(), stopped at 0.035 s: shrunk by more than a fifth, so its element estimate has
// risen by more than a tenth (1/sqrt(1 + eps)) and the step has been calibrated again since the start.
class RestartUnderEigenstrain : public ::testing::Test {
protected:
    ExplicitSolver makeSolver(double density = 1000) const
    {
        SolverOptions options;
        options.density = density;
        options.adaptiveDamping = true;
        ExplicitSolver solver(block, NeoHookean::fromShearAndPoisson(4.81e4, 0.45), options);
        testing::holdBySymmetryPlanesAndSwell(solver, block, EigenstrainHistory{rampLawByName("smoothStep"), -0.3, 0.0, 0.05});
        return solver;
    }
    void SetUp() override
    {
        const double estimateAtStart = straight.elementTimeStepEstimate();
        while (straight.time() < 0.035) straight.step(straight.stableTimeStep());
        ASSERT_GT(straight.elementTimeStepEstimate() / estimateAtStart, 1.1);
        ASSERT_GE(straight.calibrationCount(), 2);
        stopped = straight.saveState();
    }
    const mesh::HexMesh block = mesh::boxMesh({0, 0, 0}, {0.02, 0.01, 0.005}, {4, 2, 2});
    ExplicitSolver straight = makeSolver();
    SolverState stopped;
};

// A restored solver linearises the mesh at the restored eigenstrain, as the uninterrupted one
// does. It used to keep its own (none, in a new solver): the shrunk block was linearised as if
// compressed by its eigenstrain and its critical step came out 1.25x the exact limit, so a
// restart from this state stopped 0.003 s later on the energy balance (an unstable step).
TEST_F(RestartUnderEigenstrain, RestoredSolverLinearisesAtTheRestoredEigenstrain)
{
    ExplicitSolver restarted = makeSolver();
    restarted.restoreState(stopped);
    EXPECT_EQ(restarted.criticalTimeStepByPowerIteration(), straight.criticalTimeStepByPowerIteration());
}

// Stopped and restarted, the run takes the same steps as one never stopped: the critical-step
// calibration is part of the saved state (a restart calibrated again at the restart state, and
// its steps differed from the uninterrupted run's).
TEST_F(RestartUnderEigenstrain, RestartAfterARecalibrationTakesTheSameSteps)
{
    while (straight.time() < 0.1) straight.step(straight.stableTimeStep());

    ExplicitSolver restarted = makeSolver();
    restarted.restoreState(stopped);
    while (restarted.time() < 0.1) restarted.step(restarted.stableTimeStep());
    EXPECT_EQ(restarted.saveState().stepCount, straight.saveState().stepCount);
    EXPECT_EQ(restarted.time(), straight.time());
    EXPECT_TRUE(restarted.positions().x == straight.positions().x && restarted.positions().y == straight.positions().y &&
                restarted.positions().z == straight.positions().z);
}

// The saved calibration belongs to its model: restored into a solver whose masses differ (here
// twice the density, as a restart with another mass scaling would have), it is not used, and the
// step is calibrated again for the new model instead of scaled from the old one's.
TEST_F(RestartUnderEigenstrain, RestartIntoAnotherModelCalibratesAgain)
{
    ExplicitSolver heavier = makeSolver(2000);
    heavier.restoreState(stopped);
    EXPECT_EQ(heavier.criticalTimeStep(), heavier.criticalTimeStepByPowerIteration());
    EXPECT_EQ(heavier.calibrationCount(), 1);
    ExplicitSolver same = makeSolver();
    same.restoreState(stopped);
    EXPECT_EQ(same.criticalTimeStep(), straight.criticalTimeStep());
    EXPECT_EQ(same.calibrationCount(), 0);
}

} // namespace
} // namespace softgrain::fem
