// Selective mass scaling: the consistent mass (fem/SelectiveMass.hpp; Olovsson, Simonsson &
// Unosson 2005) and the reciprocal mass (fem/ReciprocalMass.hpp).
// References, each computed apart from the code under test:
// - the element's added mass matrix by definition: zero on a rigid translation (the momentum of
//   a translating mesh is its lumped one), (1 + beta) D_e on a motion relative to the centre of mass;
// - the reciprocal mass by its properties: symmetric, a mass-proportional force gives a uniform
//   acceleration (translation kept), its momenta invert it;
// - the exact inverse diagonal of M (a tight solve of M a = e_i, or H e_i) against the point-load bound;
// - the central-difference limit: the critical step scales with sqrt(1 + beta) when every element
//   is scaled alike, and a step 20 % above the estimate is stopped as unstable;
// - the cantilever's first bending period with and without scaling (and Euler-Bernoulli's,
//   1.875^2 sqrt(EI / (rho A L^4)), for scale): the low mode the method must not move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

const Material kRubber = NeoHookean::fromYoungAndPoisson(1e6, 0.45);

using Method = SolverOptions::SelectiveMassMethod;

double dot(const NodalVectors& a, const NodalVectors& b)
{
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a.x[i] * b.x[i] + a.y[i] * b.y[i] + a.z[i] * b.z[i];
    return s;
}

NodalVectors wavy(std::size_t n, double phase)
{
    NodalVectors v(n);
    for (std::size_t i = 0; i < n; ++i) v.set(i, Eigen::Vector3d(std::sin(phase + 3.1 * i), std::cos(phase + 2.0 * i), std::sin(phase + 0.7 * i)));
    return v;
}

// x.H y = y.H x on two rough fields.
// x.H y = y.H x. With bodies in the mass the vectors hold their entries after the nodes', the
// tied nodes' entries are none of H's (it sets them to their bodies' motion) and the bodies turned.
void expectSymmetric(const ReciprocalMass& h, std::size_t n, std::span<const std::int32_t> tiedNodes = {})
{
    NodalVectors x = wavy(h.size(), 0.3), y = wavy(h.size(), 1.7), hx, hy;
    for (const auto node : tiedNodes) {
        x.set(node, Eigen::Vector3d::Zero());
        y.set(node, Eigen::Vector3d::Zero());
    }
    const std::vector<Eigen::Matrix3d> rotations(h.bodyCount(), Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix());
    h.accelerations(x, hx, 1, rotations);
    h.accelerations(y, hy, 1, rotations);
    EXPECT_NEAR(dot(y, hx), dot(x, hy), 1e-13 * std::sqrt(dot(hx, hx) * dot(y, y))) << "on " << n << " nodes";
}

TEST(SelectiveMass, KeepsTranslationAndScalesTheElementsDeformation)
{
    const mesh::HexMesh one = mesh::boxMesh({0, 0, 0}, {0.01, 0.02, 0.005}, {1, 1, 1});
    SolverOptions options;
    options.selectiveMassMethod = Method::consistent;
    options.selectiveMassScaling = 3;   // one element: beta = 3^2 - 1 = 8
    const ExplicitSolver solver(one, kRubber, options);
    const SelectiveMass& m = *solver.selectiveMass();
    EXPECT_DOUBLE_EQ(m.largestBeta(), 8.0);
    const auto lumped = solver.nodalMasses();
    NodalVectors translation(8), shear(8), product;
    for (int a = 0; a < 8; ++a) {
        translation.set(a, Eigen::Vector3d(0.3, -1.0, 2.0));
        shear.set(a, Eigen::Vector3d(one.nodes.y[a] - 0.01, 0.0, 0.0));   // mean zero: the box is symmetric
    }
    m.multiply(translation, product, 1);
    for (int a = 0; a < 8; ++a) EXPECT_NEAR((product[a] - lumped[a] * translation[a]).norm(), 0.0, 1e-15 * lumped[a]);
    m.multiply(shear, product, 1);
    for (int a = 0; a < 8; ++a) EXPECT_NEAR(product.x[a], 9.0 * lumped[a] * shear.x[a], 1e-14 * lumped[a] * 0.01);
}

TEST(SelectiveMass, SolveInvertsTheProductAndPointLoadMassBoundsTheExactOne)
{
    const mesh::HexMesh plate = mesh::boxMesh({0, 0, 0}, {0.03, 0.03, 0.002}, {15, 15, 2});   // 2 x 2 x 1 mm cells
    SolverOptions options;
    options.selectiveMassMethod = Method::consistent;
    options.selectiveMassScaling = 5;
    ExplicitSolver solver(plate, kRubber, options);
    solver.fixNodes(plate.nodesOf("xmin"));
    const SelectiveMass& m = *solver.selectiveMass();
    const std::size_t n = plate.nodes.size();
    NodalVectors rhs = wavy(n, 1.0), a(n), back;
    const int iterations = m.solve(rhs, a, 1, 1e-12);
    m.multiply(a, back, 1);
    double error = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        error += (back[i] - rhs[i]).squaredNorm();
        scale += rhs[i].squaredNorm();
    }
    std::cout << "solve: " << iterations << " iterations, relative residual " << std::sqrt(error / scale) << "\n";
    EXPECT_LT(std::sqrt(error / scale), 1e-10);

    // A node in the middle of the plate's top face: the exact 1 / (M^-1)_ii against the bound.
    const std::size_t node = 7 + 16 * (7 + 16 * 2);
    NodalVectors unit(n), column(n);
    unit.x[node] = 1.0;
    m.solve(unit, column, 1, 1e-13);
    const double exact = 1.0 / column.x[node], bound = m.pointLoadMass(node), lumped = solver.nodalMasses()[node];
    const double diagonal = m.diagonal()[3 * node];
    std::cout << "point-load mass: lumped " << lumped << " bound " << bound << " exact " << exact << " diagonal " << diagonal
              << " (bound / exact " << bound / exact << ")\n";
    EXPECT_GT(bound, 4.0 * lumped);
    EXPECT_LE(bound, exact * (1 + 1e-9));
    EXPECT_LE(exact, diagonal);
    EXPECT_GT(bound, 0.5 * exact);   // measured 0.6: a bound, not a loose guess
}

TEST(ReciprocalMass, SymmetricKeepsTranslationAndInvertsItsMomenta)
{
    const mesh::HexMesh plate = mesh::boxMesh({0, 0, 0}, {0.03, 0.02, 0.002}, {15, 10, 2});
    SolverOptions options;
    options.selectiveMassScaling = 5;
    ExplicitSolver solver(plate, kRubber, options);
    solver.fixNodes(plate.nodesOf("xmin"));
    const ReciprocalMass& h = *solver.reciprocalMass();
    EXPECT_EQ(solver.selectiveMass(), nullptr);
    const std::size_t n = plate.nodes.size();
    const auto lumped = solver.nodalMasses();
    const auto clamped = plate.nodesOf("xmin");
    expectSymmetric(h, n);
    // A force in proportion to the lumped masses accelerates every free node alike, g.
    const Eigen::Vector3d g(0.2, -9.81, 3.0);
    NodalVectors weight(n), acceleration;
    for (std::size_t i = 0; i < n; ++i) weight.set(i, lumped[i] * g);
    h.accelerations(weight, acceleration, 1);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (std::find(clamped.begin(), clamped.end(), std::int32_t(i)) == clamped.end()) worst = std::max(worst, (acceleration[i] - g).norm());
    std::cout << "uniform acceleration: largest deviation " << worst / g.norm() << " of g\n";
    EXPECT_LT(worst, 1e-13 * g.norm());
    // The momenta of velocities v give back v.
    const NodalVectors x = wavy(n, 0.3);
    NodalVectors momentum, back;
    h.momentum(x, momentum, 1);
    h.accelerations(momentum, back, 1);
    double error = 0;
    for (std::size_t i = 0; i < n; ++i) error = std::max(error, (back[i] - x[i]).norm());
    EXPECT_LT(error, 1e-9);
}

// The equilibrium measure with a scaled mass: the window's mean out-of-balance force, which the
// solver takes from the momenta its step carries (M dv) and their sum times dt (M dx), against the
// same balance M (dv + alpha dx) / span with M applied by a solve of the reciprocal mass
// (ReciprocalMass::momentum, conjugate gradients to 1e-12), on a clamped plate ringing under a
// suddenly applied tip load with mass damping. Measured: agreement to 4e-14; the tolerance is ten
// times the reference solve's own 1e-12.
TEST(ReciprocalMass, WindowResidualEqualsTheSolvedMomentumBalance)
{
    const mesh::HexMesh plate = mesh::boxMesh({0, 0, 0}, {0.03, 0.02, 0.002}, {15, 10, 2});
    SolverOptions options;
    options.selectiveMassScaling = 5;
    options.massDamping = 30;
    ExplicitSolver solver(plate, kRubber, options);
    const auto clamped = plate.nodesOf("xmin");
    solver.fixNodes(clamped);
    solver.addPointLoad(plate.nodesOf("xmax"), Eigen::Vector3d(0, 0, -0.01));
    const double dt = solver.stableTimeStep();
    for (int n = 0; n < 100; ++n) solver.step(dt);
    // The window read is the older of two marks: marked, stepped, handed on by a second mark.
    const double start = solver.time();
    const NodalVectors x0 = solver.positions(), v0 = solver.velocities();
    solver.markResidualWindow();
    solver.markResidualWindow();
    for (int n = 0; n < 50; ++n) solver.step(dt);
    solver.markResidualWindow();
    for (int n = 0; n < 100; ++n) solver.step(dt);
    const double measure = solver.relativeOutOfBalance();

    const std::size_t n = plate.nodes.size();
    const double alpha = solver.currentDampingCoefficient(), span = solver.time() - start;
    NodalVectors change(n), momentum;
    for (std::size_t i = 0; i < n; ++i) change.set(i, (solver.velocities()[i] - v0[i]) + alpha * (solver.positions()[i] - x0[i]));
    solver.reciprocalMass()->momentum(change, momentum, 1);
    double squared = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (std::find(clamped.begin(), clamped.end(), std::int32_t(i)) == clamped.end()) squared += (momentum[i] / span).squaredNorm();
    const double reference = std::sqrt(squared) / std::hypot(solver.externalForceNorm(), solver.reactionForceNorm());
    std::cout << "window residual: carried momenta " << measure << ", by a solve " << reference << " (relative difference "
              << std::abs(measure - reference) / reference << ")\n";
    EXPECT_GT(reference, 1e-3);   // ringing: far from equilibrium
    EXPECT_NEAR(measure, reference, 1e-11 * reference);
}

TEST(ReciprocalMass, PointLoadMassBoundsTheExactOne)
{
    const mesh::HexMesh plate = mesh::boxMesh({0, 0, 0}, {0.03, 0.03, 0.002}, {15, 15, 2});
    double exactAtEight = 0;
    for (int passes : {4, 8, 16, 32}) {
        SolverOptions options;
        options.selectiveMassScaling = 5;
        options.reciprocalSmoothingPasses = passes;
        ExplicitSolver solver(plate, kRubber, options);
        const ReciprocalMass& h = *solver.reciprocalMass();
        const std::size_t n = plate.nodes.size(), node = 7 + 16 * (7 + 16 * 2);   // the middle of the top face
        NodalVectors unit(n), column;
        unit.y[node] = 1.0;
        h.accelerations(unit, column, 1);
        const double exact = 1.0 / column.y[node], bound = h.pointLoadMasses()[node], lumped = solver.nodalMasses()[node];
        std::cout << passes << " passes: point-load mass " << bound << " (exact " << exact << ", lumped " << lumped << ")\n";
        EXPECT_LE(bound, exact * (1 + 1e-12));
        EXPECT_GT(bound, 5.0 * lumped);
        if (passes == 4) {
            EXPECT_NEAR(bound, exact, 1e-12 * exact);   // (S^4)_ii is the p = 4 value itself
        }
        if (passes == 8) exactAtEight = exact;
        if (passes == 16) {
            EXPECT_NEAR(bound, exactAtEight, 1e-12 * exact);   // (S^8)_ii, the p = 8 value
        }
    }
}

SolverOptions scaledOptions(double factor, Method method)
{
    SolverOptions options;
    options.selectiveMassScaling = factor;
    options.selectiveMassMethod = method;
    return options;
}

ExplicitSolver suddenlyLoadedBeam(double factor, Method method)
{
    static const mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {0.08, 0.03, 0.02}, {8, 3, 2});
    ExplicitSolver solver(beam, NeoHookean::fromYoungAndPoisson(1e6, 0.48), scaledOptions(factor, method));
    solver.fixNodes(beam.nodesOf("xmin"));
    // Excites every mode; 0.6 kPa bends the beam by about a fifth of its length (a larger load
    // swings it through its rest shape, where the energy scale of the relative error nears 0).
    solver.addSurfaceTraction("xmax", {0, -600, 300});
    return solver;
}

// The reciprocal mass's means over the whole element (SolverOptions::reciprocalMeansOverWholeElement)
// on a beam whose second and second-last columns of cells are thinned to a fifth, clamped at one
// end and its other end tied to a light rigid board (the finger's clamp and end board). Over the
// free mass, the free layers beside the clamp and the board move against them as free
// translations, only partly slowed, and set the step once the thin cells are slowed; over the
// whole element they are slowed as the deformation of the cells beside them they are.
// With the board's six motions in the mass (Means::withBoardMotion) the layer beside the board is
// slowed too, but the gain is less on this light board (1.2 g, a fifth of a column of the beam):
// the board's own mass, an element of its own that no mean smooths, moving against the thin cell
// is the likely limit (not checked). References: the bound sqrt(1 + beta) = 4, and the central-difference limit (stable at
// 0.9 of the calibrated step under a sudden load, stopped at 1.2 of it). Measured: gains over the
// lumped step of 1.40 over the free mass, 2.46 over the whole element and 1.85 with the board's
// motion; the worst balance error at 0.9 of it 2.3e-4, and 0.011 with the board's motion, whose
// coupling between the board and its neighbours turns with the board while the step takes the
// mass as constant (0.5 % at 0.7 of the step, 1.2e-4 with a load that only stretches the beam).
// The cost, measured on the beam with its board and no clamp: a uniform velocity's momentum on
// the free nodes exceeds their lumped one by 5.3 times the mass of the board-side column's free
// nodes over the whole element (a translation with the board is no longer free of added mass);
// over the free mass and with the board's motion (the board moving too) it is, to round-off.
using Means = ReciprocalMass::Means;

ExplicitSolver thinColumnBeam(double factor, Means means, bool clamped)
{
    mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {0.08, 0.03, 0.02}, {8, 3, 2});
    for (double& x : beam.nodes.x) {
        if (std::abs(x - 0.02) < 1e-9) x = 0.012;
        else if (std::abs(x - 0.06) < 1e-9) x = 0.068;
    }
    SolverOptions options = scaledOptions(factor, Method::reciprocal);
    options.reciprocalMeans = means;
    ExplicitSolver solver(beam, NeoHookean::fromYoungAndPoisson(1e6, 0.48), options);
    if (clamped) solver.fixNodes(beam.nodesOf("xmin"));
    solver.tieRigidBody(beam.nodesOf("xmax"), RigidBodyProperties::box(1000, {0.002, 0.03, 0.02}, {0.081, 0.015, 0.01}));
    solver.addSurfaceTraction("ymax", {100, -600, 300});
    return solver;
}

const char* nameOf(Means means)
{
    return means == Means::overFreeMass ? "over the free mass" : means == Means::overWholeElement ? "over the whole element" : "with the board's motion";
}

std::vector<std::int32_t> tiedNodesOf(const ExplicitSolver& solver)
{
    std::vector<std::int32_t> tied;
    for (std::size_t i = 0; i < solver.positions().size(); ++i)
        if (std::abs(solver.positions().x[i] - 0.08) < 1e-9) tied.push_back(std::int32_t(i));
    return tied;
}

TEST(ReciprocalMass, WholeElementMeansSlowTheLayersBesideAClampAndABoard)
{
    const double lumped = thinColumnBeam(1, Means::overFreeMass, true).criticalTimeStep();
    const double overFree = thinColumnBeam(4, Means::overFreeMass, true).criticalTimeStep() / lumped;
    std::cout << "step gain over the lumped mass: over the free mass " << overFree << "\n";
    EXPECT_LT(overFree, 1.6);   // the layers beside the constraints set the step
    struct Bracket {
        Means means;
        double gainLow, gainHigh, balance;
    };
    for (const Bracket c : {Bracket{Means::overWholeElement, 2.2, 4.0 * 1.01, 0.01}, Bracket{Means::withBoardMotion, 1.7, 2.0, 0.02}}) {
        const Means means = c.means;
        ExplicitSolver solver = thinColumnBeam(4, means, true);
        const std::vector<std::int32_t> tied = tiedNodesOf(solver);   // before anything moves
        const double critical = solver.criticalTimeStep();
        std::cout << "  " << nameOf(means) << " " << critical / lumped << "\n";
        EXPECT_GT(critical / lumped, c.gainLow);   // slowed
        EXPECT_LE(critical / lumped, c.gainHigh);
        double worst = 0;
        for (int step = 0; step < 8000; ++step) {
            ASSERT_NO_THROW(solver.step(0.9 * critical)) << nameOf(means) << ", at step " << step;
            worst = std::max(worst, solver.energy().relativeBalanceError());
        }
        std::cout << "    at 0.9 of it: worst balance error " << worst << "\n";
        EXPECT_LT(worst, c.balance);
        ExplicitSolver tooLarge = thinColumnBeam(4, means, true);
        EXPECT_THROW(
            {
                const double big = 1.2 * tooLarge.criticalTimeStep();
                for (int step = 0; step < 5000; ++step) tooLarge.step(big);
            },
            InstabilityError)
            << nameOf(means);
        expectSymmetric(*solver.reciprocalMass(), solver.nodalMasses().size(), tied);   // still symmetric
    }
}

TEST(ReciprocalMass, WholeElementMeansAddTranslationalMassBesideABoard)
{
    for (const Means means : {Means::overFreeMass, Means::overWholeElement, Means::withBoardMotion}) {
        ExplicitSolver solver = thinColumnBeam(4, means, false);
        const ReciprocalMass& h = *solver.reciprocalMass();
        const std::vector<double>& x = solver.positions().x;   // the mesh's (nothing has moved)
        const auto masses = solver.nodalMasses();
        const std::size_t n = masses.size();
        // A uniform velocity of the free nodes, and with the board's motion in the mass of the board too.
        NodalVectors uniform(h.size()), momentum;
        double lumpedMomentum = 0, columnMass = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (std::abs(x[i] - 0.08) > 1e-9) {   // the board's nodes move with it
                uniform.set(i, Eigen::Vector3d(1, 0, 0));
                lumpedMomentum += masses[i];
                if (std::abs(x[i] - 0.07) < 1e-9) columnMass += masses[i];
            }
        double boardMass = 0;
        if (h.bodyCount() == 1) {
            uniform.set(h.bodyEntry(0), Eigen::Vector3d(1, 0, 0));
            // The body's lumped mass: the board's and its tied nodes' (thinColumnBeam's board).
            boardMass = RigidBodyProperties::box(1000, {0.002, 0.03, 0.02}, {0.081, 0.015, 0.01}).mass;
            for (const auto node : tiedNodesOf(solver)) boardMass += masses[node];
        }
        const std::vector<Eigen::Matrix3d> still(h.bodyCount(), Eigen::Matrix3d::Identity());
        h.momentum(uniform, momentum, 1, still);
        double scaledMomentum = 0;
        for (std::size_t i = 0; i < h.size(); ++i)
            if (i >= n || std::abs(x[i] - 0.08) > 1e-9) scaledMomentum += momentum.x[i];
        const double excess = (scaledMomentum - lumpedMomentum - boardMass) / columnMass;
        std::cout << nameOf(means) << ": a uniform velocity's momentum exceeds the lumped one by " << excess << " of the board-side column's free mass\n";
        if (means == Means::overWholeElement) EXPECT_NEAR(excess, 5.3, 1.0);   // the cost, documented
        else EXPECT_NEAR(excess, 0.0, 1e-8);   // a translation with the board keeps its lumped momentum
    }
}

// A restart with the board's motion in the mass: the board's momenta are part of the state (the
// momentum entries of two of its tied nodes), so a fresh solver restored from a saved state takes
// the uninterrupted run's steps bit for bit.
TEST(ReciprocalMass, BoardMotionRestartContinuesIdentically)
{
    ExplicitSolver solver = thinColumnBeam(4, Means::withBoardMotion, true);
    const double dt = solver.stableTimeStep();
    for (int n = 0; n < 300; ++n) solver.step(dt);
    const SolverState saved = solver.saveState();
    for (int n = 0; n < 300; ++n) solver.step(dt);
    ExplicitSolver restarted = thinColumnBeam(4, Means::withBoardMotion, true);
    restarted.restoreState(saved);
    for (int n = 0; n < 300; ++n) restarted.step(dt);
    EXPECT_TRUE(restarted.positions().x == solver.positions().x && restarted.positions().y == solver.positions().y);
    EXPECT_EQ(restarted.energy().kinetic, solver.energy().kinetic);
    EXPECT_EQ(restarted.rigidBody(0).angularVelocity, solver.rigidBody(0).angularVelocity);
    EXPECT_GT(solver.rigidBody(0).velocity.norm(), 0.0) << "the board must move for the test to mean anything";
}

// Per method, measured (the references of the tolerances): the step gain on the coarse beam
// (consistent 3.12, reciprocal 2.60 for 4 x the smallest element's step asked: the assembled
// mesh gains less than the element), the worst balance error at 0.9 of it (0.0068, 0.0013) and
// the first bending period's change (0.0103, 0.0066).
struct MethodCase {
    Method method;
    const char* name;
    double gainLow, gainHigh;   // bracket of the measured step gain
    double balance;             // tolerance on the worst relative balance error
    double periodChange;        // tolerance on |T_scaled / T_lumped - 1|
};

class ScaledMass : public ::testing::TestWithParam<MethodCase> {};

TEST_P(ScaledMass, RaisesTheCriticalStepAndStaysStableBelowIt)
{
    const MethodCase c = GetParam();
    const double plain = suddenlyLoadedBeam(1, c.method).criticalTimeStep();
    ExplicitSolver scaled = suddenlyLoadedBeam(4, c.method);
    const double raised = scaled.criticalTimeStep();
    std::cout << c.name << ": critical step lumped " << plain << " s, scaled x4 " << raised << " s (gain " << raised / plain << ")\n";
    // Never more than sqrt(1 + beta) = 4 (the mass of no mode grows more), and the measured gain.
    EXPECT_LE(raised / plain, 4.0 * 1.01);
    EXPECT_GE(raised / plain, c.gainLow);
    EXPECT_LE(raised / plain, c.gainHigh);
    double worst = 0;
    const double dt = 0.9 * raised;
    for (int step = 0; step < 8000; ++step) {
        ASSERT_NO_THROW(scaled.step(dt)) << "at step " << step;
        worst = std::max(worst, scaled.energy().relativeBalanceError());
    }
    std::cout << "  at 0.9 of the scaled limit: worst balance error " << worst << "\n";
    EXPECT_LT(worst, c.balance);
    ExplicitSolver tooLarge = suddenlyLoadedBeam(4, c.method);
    EXPECT_THROW(
        {
            const double big = 1.2 * tooLarge.criticalTimeStep();
            for (int step = 0; step < 5000; ++step) tooLarge.step(big);
        },
        InstabilityError);
}

// Tip deflection of a free cantilever after a half-sine tip pulse: the mean period of its
// upward zero crossings over three periods.
double firstBendingPeriod(double factor, Method method, Means means = Means::overFreeMass, bool tipBoard = false)
{
    static const mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {0.2, 0.01, 0.01}, {40, 2, 2});
    SolverOptions options = scaledOptions(factor, method);
    options.reciprocalMeans = means;
    ExplicitSolver solver(beam, StVenantKirchhoff::fromYoungAndPoisson(1e6, 0.3), options);
    solver.fixNodes(beam.nodesOf("xmin"));
    // A rigid board of a tenth of the beam's mass on its tip (the finger's end board).
    if (tipBoard) solver.tieRigidBody(beam.nodesOf("xmax"), RigidBodyProperties::box(1000, {0.002, 0.01, 0.01}, {0.201, 0.005, 0.005}));
    const double pulse = 0.3;   // s, about 0.4 of the period: little of the higher modes
    solver.addSurfaceTraction("xmax", {0, -20.0, 0}, [pulse](double t) { return t < pulse ? std::sin(M_PI * t / pulse) : 0.0; });
    const auto tip = beam.nodesOf("xmax");
    const double dt = solver.stableTimeStep();
    std::vector<double> crossings;
    double previous = 0;
    while (crossings.size() < 4 && solver.time() < 5.0) {
        solver.step(dt);
        const double y = testing::meanDisplacement(solver, tip).y();
        if (solver.time() > pulse && previous < 0 && y >= 0) crossings.push_back(solver.time() - dt * y / (y - previous));
        previous = y;
    }
    EXPECT_EQ(crossings.size(), 4u);
    return (crossings.back() - crossings.front()) / 3.0;
}

TEST_P(ScaledMass, KeepsTheFirstBendingPeriod)
{
    const MethodCase c = GetParam();
    const double lumped = firstBendingPeriod(1, c.method), scaled = firstBendingPeriod(4, c.method);
    const double bendingStiffness = 1e6 * 0.01 * std::pow(0.01, 3) / 12, massPerLength = 1000 * 0.01 * 0.01;
    const double eulerBernoulli = 2 * M_PI / (1.8751 * 1.8751 * std::sqrt(bendingStiffness / (massPerLength * std::pow(0.2, 4))));
    std::cout << c.name << ": first bending period lumped " << lumped << " s, scaled x4 " << scaled << " s (" << scaled / lumped - 1
              << "), Euler-Bernoulli " << eulerBernoulli << " s\n";
    EXPECT_NEAR(scaled / lumped, 1.0, c.periodChange);
    EXPECT_NEAR(lumped / eulerBernoulli, 1.0, 0.005);   // measured 0.0016
}

// The cost of the whole element's means in the dynamics: the clamped beam of the test above with
// a rigid board of a tenth of its mass on its tip, its first bending period with the reciprocal
// mass x4 against the lumped mass's. Measured: +0.6 % over the free mass, +9.7 % over the whole
// element (without the board +0.66 %: the cost is the board's, whose free neighbours carry more
// than their lumped mass as they move with it), +0.5 % with the board's motion in the mass. The
// bracket of the whole element's documents its cost; it is no accuracy claim.
TEST(ReciprocalMass, WholeElementMeansLengthenTheFirstBendingPeriodWithATipBoard)
{
    const double lumped = firstBendingPeriod(1, Method::reciprocal, Means::overFreeMass, true);
    const double overFree = firstBendingPeriod(4, Method::reciprocal, Means::overFreeMass, true);
    const double overWhole = firstBendingPeriod(4, Method::reciprocal, Means::overWholeElement, true);
    const double withBoard = firstBendingPeriod(4, Method::reciprocal, Means::withBoardMotion, true);
    std::cout << "first bending period with a tip board: lumped " << lumped << " s, over the free mass " << overFree / lumped - 1
              << ", over the whole element " << overWhole / lumped - 1 << ", with the board's motion " << withBoard / lumped - 1 << "\n";
    EXPECT_NEAR(overFree / lumped, 1.0, 0.01);
    EXPECT_GT(overWhole / lumped - 1, 0.05);
    EXPECT_LT(overWhole / lumped - 1, 0.15);
    EXPECT_NEAR(withBoard / lumped, 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Methods, ScaledMass,
                         ::testing::Values(MethodCase{Method::consistent, "consistent", 3.0, 3.3, 0.015, 0.015},
                                           MethodCase{Method::reciprocal, "reciprocal", 2.4, 2.8, 0.004, 0.01}),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace softgrain::fem
