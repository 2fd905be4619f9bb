// Uniaxial stretch of a cube to twice its length against the analytic stress-stretch curve.
// Reference: homogeneous uniaxial stress, lateral stretch from the traction-free condition solved
// by bisection below; nominal stress P11 = tau11 / lambda. The deformation is homogeneous, so every
// formulation solves it exactly: measured errors up to 2e-11 (the hold's residual motion at the
// first stretch), 1e-14 after; tolerance 1e-9 on P11 and on the lateral stretch. The bulk modulus
// the reference uses is checked against K = 2 mu (1 + nu) / (3 (1 - 2 nu)) by hand.
#include <gtest/gtest.h>

#include <iostream>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

// Kirchhoff stress components of the split Neo-Hookean for F = diag(l, t, t).
struct PrincipalTau {
    double axial, lateral;
};
PrincipalTau neoHookeanTau(const NeoHookean& m, double l, double t)
{
    const double J = l * t * t;
    const double I1 = l * l + 2 * t * t;
    const double isochoric = std::pow(J, -2.0 / 3.0);
    const double volumetric = m.bulkModulus * J * (J - 1);
    return {m.shearModulus * isochoric * (l * l - I1 / 3) + volumetric, m.shearModulus * isochoric * (t * t - I1 / 3) + volumetric};
}
PrincipalTau stVenantTau(const StVenantKirchhoff& m, double l, double t)
{
    const double E11 = 0.5 * (l * l - 1), E22 = 0.5 * (t * t - 1);
    const double trE = E11 + 2 * E22;
    return {l * l * (m.lameLambda * trE + 2 * m.shearModulus * E11), t * t * (m.lameLambda * trE + 2 * m.shearModulus * E22)};
}

// Lateral stretch t with zero lateral stress, by bisection on (0.2, 1].
template <class Tau>
double lateralStretch(double l, Tau&& tau)
{
    double lo = 0.2, hi = 1.0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (tau(l, mid).lateral > 0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
}

template <class Tau>
void runUniaxial(const Material& material, Formulation formulation, Tau&& tau)
{
    const double side = 0.01;
    const std::array<int, 3> cells{2, 2, 2};
    const mesh::HexMesh cube = mesh::boxMesh({0, 0, 0}, {side, side, side}, cells);
    SolverOptions options;
    options.formulation = formulation;
    options.density = 950;
    options.kineticDamping = true;
    ExplicitSolver solver(cube, material, options);
    solver.fixNodes(cube.nodesOf("xmin"), {true, false, false});
    solver.fixNodes(cube.nodesOf("ymin"), {false, true, false});
    solver.fixNodes(cube.nodesOf("zmin"), {false, false, true});
    double pulled = 0;   // displacement of the xmax face, driven by the loop below
    const auto pulledFace = cube.nodesOf("xmax");
    solver.prescribeDisplacement(pulledFace, 0, [&pulled](double) { return pulled; });
    const auto lateralFace = cube.nodesOf("ymax");

    // The critical step falls as the cube thins; refresh it as a production run does.
    double dt = solver.stableTimeStep();
    auto advance = [&](int steps) {
        for (int n = 0; n < steps; ++n) {
            if (n % 100 == 0) dt = solver.stableTimeStep();
            solver.step(dt);
        }
    };
    double stretch = 1.0;
    for (double target : {1.25, 1.5, 1.75, 2.0}) {
        const int rampSteps = 4000;
        const double start = stretch;
        for (int n = 1; n <= rampSteps; ++n) {
            stretch = start + (target - start) * n / rampSteps;
            pulled = (stretch - 1) * side;
            advance(1);
        }
        advance(4000);   // hold: kinetic damping settles the lateral motion
        std::cout << "dt " << dt << "\n";
        double reaction = 0;
        for (auto node : pulledFace) reaction += solver.internalForces()[node].x();
        const double nominalStress = reaction / (side * side);
        const double t = lateralStretch(target, tau);
        const double expected = tau(target, t).axial / target;
        const double lateral = 1 + testing::meanDisplacement(solver, lateralFace).y() / side;
        std::cout << "stretch " << target << " P11 " << nominalStress << " expected " << expected << " error " << nominalStress / expected - 1 << " lateral " << lateral / t - 1 << "\n";
        EXPECT_NEAR(nominalStress, expected, 1e-9 * std::abs(expected)) << "stretch " << target;
        EXPECT_NEAR(lateral, t, 1e-9 * t) << "stretch " << target;
        ::testing::Test::RecordProperty("relativeErrorAtStretch" + std::to_string(int(target * 100)), std::to_string(nominalStress / expected - 1));
    }
}

const NeoHookean kMembrane = NeoHookean::fromShearAndPoisson(4.81e4, 0.48);   // Ecoflex 00-50, model.md
const StVenantKirchhoff kLinear = StVenantKirchhoff::fromYoungAndPoisson(1.4e5, 0.3);

TEST(UniaxialStretch, NeoHookeanOnePointToTwiceLength)
{
    EXPECT_NEAR(kMembrane.bulkModulus, 2 * 4.81e4 * 1.48 / (3 * (1 - 2 * 0.48)), 1e-9 * kMembrane.bulkModulus);
    runUniaxial(kMembrane, Formulation::onePointHourglass, [](double l, double t) { return neoHookeanTau(kMembrane, l, t); });
}
TEST(UniaxialStretch, NeoHookeanFBarToTwiceLength)
{
    runUniaxial(kMembrane, Formulation::fBar, [](double l, double t) { return neoHookeanTau(kMembrane, l, t); });
}
TEST(UniaxialStretch, StVenantKirchhoffOnePointToTwiceLength)
{
    EXPECT_NEAR(kLinear.lameLambda, 1.4e5 * 0.3 / (1.3 * 0.4), 1e-9 * kLinear.lameLambda);
    EXPECT_NEAR(kLinear.shearModulus, 1.4e5 / 2.6, 1e-9 * kLinear.shearModulus);
    runUniaxial(kLinear, Formulation::onePointHourglass, [](double l, double t) { return stVenantTau(kLinear, l, t); });
}

} // namespace
} // namespace softgrain::fem
