// Stability of central differences at the estimated critical step criticalTimeStep() (power
// iteration on the linearised system, then scaled by the per-element estimate).
// Reference: the amplification of central differences, which exceeds 1 for omega dt > 2.
// Checks: a step 20% above the estimate stops with an InstabilityError naming the cause;
// 10% below runs 40000 steps with the energy balance inside the 5% default tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

const std::array<int, 3> kCells{8, 3, 2};

ExplicitSolver makeSuddenlyLoadedBeam(Formulation formulation, double poisson)
{
    static const mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {0.08, 0.03, 0.02}, kCells);
    SolverOptions options;
    options.formulation = formulation;
    options.density = 1000;
    ExplicitSolver solver(beam, NeoHookean::fromYoungAndPoisson(1e6, poisson), options);
    solver.fixNodes(beam.nodesOf("xmin"));
    // A sudden tip load excites every mode, the highest ones included.
    solver.addSurfaceTraction("xmax", {0, -2e3, 1e3});
    return solver;
}

class StabilityLimit : public ::testing::TestWithParam<std::tuple<Formulation, double>> {};

TEST_P(StabilityLimit, TwentyPercentAboveStopsTenPercentBelowRuns)
{
    const auto [formulation, poisson] = GetParam();
    {
        ExplicitSolver solver = makeSuddenlyLoadedBeam(formulation, poisson);
        const double dt = 1.2 * solver.criticalTimeStep();
        bool stopped = false;
        try {
            for (int n = 0; n < 5000; ++n) solver.step(dt);
        } catch (const InstabilityError& error) {
            stopped = true;
            EXPECT_NE(std::string(error.what()).find("stability limit"), std::string::npos) << error.what();
        }
        EXPECT_TRUE(stopped) << "a step 20% above the critical estimate ran 5000 steps without being stopped";
    }
    {
        ExplicitSolver solver = makeSuddenlyLoadedBeam(formulation, poisson);
        const double dt = 0.9 * solver.criticalTimeStep();
        double worstBalance = 0;
        for (int n = 0; n < 40000; ++n) {
            ASSERT_NO_THROW(solver.step(dt)) << "at step " << n;
            worstBalance = std::max(worstBalance, solver.energy().relativeBalanceError());
        }
        EXPECT_LT(worstBalance, 0.05);
        RecordProperty("worstRelativeBalanceError", std::to_string(worstBalance));
        std::cout << "worst relative balance error " << worstBalance << "\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Formulations, StabilityLimit,
                         ::testing::Combine(::testing::Values(Formulation::onePointHourglass, Formulation::fBar),
                                            ::testing::Values(0.3, 0.49)),
                         [](const auto& info) {
                             return std::string(nameOf(std::get<0>(info.param))) + "_nu" +
                                    std::to_string(int(std::round(1000 * std::get<1>(info.param))));
                         });

// Mass scaling to a target step: elements below it get heavier, the added mass is reported, and
// the per-element estimate reaches the target.
TEST(MassScaling, ReachesTargetStepAndReportsAddedMass)
{
    const mesh::HexMesh plate = mesh::boxMesh({0, 0, 0}, {0.04, 0.04, 0.002}, {8, 8, 2});   // 1 mm thick cells
    SolverOptions plain;
    const ExplicitSolver reference(plate, NeoHookean::fromShearAndPoisson(4.81e4, 0.48), plain);
    SolverOptions scaled;
    scaled.massScalingTargetStep = 2.0 * reference.elementTimeStepEstimate();
    const ExplicitSolver solver(plate, NeoHookean::fromShearAndPoisson(4.81e4, 0.48), scaled);
    EXPECT_NEAR(solver.elementTimeStepEstimate(), scaled.massScalingTargetStep, 1e-9 * scaled.massScalingTargetStep);
    // Every element is below the target, so the mass grows by the factor 2^2.
    EXPECT_NEAR(solver.addedMass(), 3.0 * reference.totalMass(), 1e-9 * reference.totalMass());
    EXPECT_NEAR(solver.totalMass(), 4.0 * reference.totalMass(), 1e-9 * reference.totalMass());
}

// Viscous hourglass control dissipates (never adds) energy and the account still balances.
TEST(ViscousHourglass, DissipatesAndBalances)
{
    static const mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {0.08, 0.03, 0.02}, kCells);
    SolverOptions options;
    options.hourglass = {HourglassType::viscous, 0.1};
    ExplicitSolver solver(beam, NeoHookean::fromYoungAndPoisson(1e6, 0.45), options);
    solver.fixNodes(beam.nodesOf("xmin"));
    solver.addSurfaceTraction("xmax", {0, -2e3, 1e3});
    const double dt = solver.stableTimeStep();
    for (int n = 0; n < 5000; ++n) solver.step(dt);
    EXPECT_GT(solver.energy().hourglassDissipation, 0.0);
    EXPECT_LT(solver.energy().relativeBalanceError(), 0.05);
}

// The per-element estimate is reported against the exact limit (documented, not a pass/fail
// claim beyond its sign): it is not a bound, which is why criticalTimeStep() calibrates it.
TEST(Stability, ElementEstimateAgainstExactLimit)
{
    ExplicitSolver solver = makeSuddenlyLoadedBeam(Formulation::onePointHourglass, 0.3);
    const double ratio = solver.elementTimeStepEstimate() / solver.criticalTimeStepByPowerIteration(300);
    RecordProperty("elementEstimateOverExact", std::to_string(ratio));
    EXPECT_GT(ratio, 0.8);
    EXPECT_LT(ratio, 1.3);
}

// The critical step must follow an eigenstrain that shrinks or swells the whole mesh. A free
// block swollen by F_theta = (1 + eps) I keeps its mass and, stress-free, its material: its
// stiffness K scales by (1 + eps) (P = (1 + eps)^2 P(Fe), Fe = I), so the exact limit
// 2 / omega_max scales by 1 / sqrt(1 + eps) (1.195 at eps = -0.3, 0.877 at +0.3).
// References: that theory, and the power-iteration limit of the deformed block.
// Tolerances: the power iteration against the theory 1% (its convergence: within 1% in 30
// iterations); the per-element estimate against the theory 1e-4, because for a uniform
// stress-free swelling it is exact (L ~ (1 + eps), density ~ (1 + eps)^-3) and the block is at
// rest to 1e-6 (with the reference density it fell to 0.7 at -0.3 where the limit rose 1.195x:
// 1.7x too many steps, and rose 1.3x at +0.3 where the limit fell: unstable); criticalTimeStep()
// bounded by the theory of its power iteration, which converges from above: not below the
// 300-iteration limit (1e-3, round-off), and 0.9 of it (stableTimeStep) below that limit (its 50
// iterations came out 1.2% above it on the shrunk block, 0.4% on the swollen one).
class StepUnderEigenstrain : public ::testing::TestWithParam<double> {};

TEST_P(StepUnderEigenstrain, CriticalStepFollowsTheFreeSwelling)
{
    const double eps = GetParam();
    const mesh::HexMesh block = mesh::boxMesh({0, 0, 0}, {0.02, 0.01, 0.005}, {4, 2, 2});
    SolverOptions options;
    options.density = 1000;
    options.adaptiveDamping = true;
    ExplicitSolver solver(block, NeoHookean::fromShearAndPoisson(4.81e4, 0.45), options);
    testing::holdBySymmetryPlanesAndSwell(solver, block, EigenstrainHistory{rampLawByName("smoothStep"), eps, 0.0, 0.05});
    const double estimateAtStart = solver.elementTimeStepEstimate();
    const double exactAtStart = solver.criticalTimeStepByPowerIteration(300);
    while (solver.time() < 0.2) solver.step(solver.stableTimeStep());
    ASSERT_NEAR(solver.positions()[block.nodes.size() - 1].x(), (1 + eps) * 0.02, 1e-6 * 0.02); // swollen, at rest
    const double exact = solver.criticalTimeStepByPowerIteration(300);
    EXPECT_NEAR(exact / exactAtStart, 1 / std::sqrt(1 + eps), 0.01 / std::sqrt(1 + eps));
    const double estimateChange = solver.elementTimeStepEstimate() / estimateAtStart;
    EXPECT_NEAR(estimateChange, 1 / std::sqrt(1 + eps), 1e-4 / std::sqrt(1 + eps));
    EXPECT_GT(solver.criticalTimeStep() / exact, 1 - 1e-3);
    EXPECT_LT(solver.stableTimeStep(), exact);
    RecordProperty("elementEstimateChange", std::to_string(estimateChange));
    RecordProperty("exactChange", std::to_string(exact / exactAtStart));
    RecordProperty("criticalOverExact", std::to_string(solver.criticalTimeStep() / exact));
}

INSTANTIATE_TEST_SUITE_P(ShrunkAndSwollen, StepUnderEigenstrain, ::testing::Values(-0.3, 0.3),
                         [](const auto& info) { return info.param < 0 ? std::string("shrunk") : std::string("swollen"); });

TEST(Stability, InvertedElementIsReported)
{
    const mesh::HexMesh cube = mesh::boxMesh({0, 0, 0}, {0.01, 0.01, 0.01}, {1, 1, 1});
    SolverOptions options;
    ExplicitSolver solver(cube, NeoHookean::fromShearAndPoisson(1e5, 0.3), options);
    SolverState state = solver.saveState();
    state.position.z[4] = state.position.z[5] = state.position.z[6] = state.position.z[7] = -0.01;   // top below bottom
    solver.restoreState(state);
    EXPECT_THROW(solver.step(1e-7), InvertedElementError);
    // A folded cell has no stable step: the estimate says 0 (not a NaN that the min would skip,
    // leaving infinity for this one-cell mesh), and no power iteration is run on it.
    EXPECT_EQ(solver.elementTimeStepEstimate(), 0.0);
}

} // namespace
} // namespace softgrain::fem
