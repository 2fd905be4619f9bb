// Eigenstrain tests.
//  - Free shrinkage: an unconstrained block with eps = -0.3 (the paper's final shrinkage) shrinks
//    to 0.7 of its size in every direction with zero stress (F_theta is stress-free by definition).
//    Reference: exact; tolerance 1e-8 relative.
//  - Free shrinkage and expansion in every formulation and material, of a free block turned by
//    60 deg about an oblique axis before the eigenstrain ramps: x = R (1 + eps) X stays stress-free.
//    Measured shape error up to 8e-13 of the length (one-point, its hourglass frame), 4e-15 for the
//    others, strain energy below 1.1e-17 J; tolerances 1e-11 and 1e-15 J.
//    Catches an eigenstrain applied additively (Fe = F - eps I is stress-free only while R = I) or
//    in the reference frame, and a formulation that drops it (F-bar's volumetric part, the
//    2x2x2 points).
//  - Bilayer strip: equal layers (same E, thickness h/2 each), mismatch eigenstrain d_eps in the
//    lower layer. Timoshenko (1925) bimetal curvature for m = h1/h2 = 1, n = E1/E2 = 1:
//    kappa = 6 d_eps (1+m)^2 / (h (3 (1+m)^2 + (1 + m n)(m^2 + 1/(m n)))) = 3 d_eps / (2 h).
//    Measured as the slope of the centreline angle over the middle 60% of the strip; tolerance 2%.
#include <gtest/gtest.h>

#include <iostream>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

TEST(Eigenstrain, FreeShrinkageIsStressFree)
{
    const mesh::HexMesh block = mesh::boxMesh({0, 0, 0}, {0.02, 0.01, 0.01}, {4, 2, 2});
    SolverOptions options;
    options.adaptiveDamping = true;
    ExplicitSolver solver(block, NeoHookean::fromShearAndPoisson(4.81e4, 0.48), options);
    testing::holdBySymmetryPlanesAndSwell(solver, block, paperShrinkage(0.05));
    const double dt = solver.stableTimeStep();
    while (solver.time() < 0.2) solver.step(std::min(dt, solver.stableTimeStep()));
    for (std::size_t n = 0; n < block.nodes.size(); ++n) {
        EXPECT_NEAR(solver.positions()[n].x(), 0.7 * block.nodes.x[n], 1e-8 * 0.02);
        EXPECT_NEAR(solver.positions()[n].y(), 0.7 * block.nodes.y[n], 1e-8 * 0.02);
    }
    EXPECT_LT(solver.energy().internal, 1e-12);
    // The eigenstrain did work on the way and it was dissipated: the account still balances.
    EXPECT_LT(solver.energy().relativeBalanceError(), 0.01);
}

struct FreeEigenstrainCase {
    Formulation formulation;
    bool neoHookean;
    double strain;
};

class RotatedFreeEigenstrain : public ::testing::TestWithParam<FreeEigenstrainCase> {};

TEST_P(RotatedFreeEigenstrain, StaysStressFree)
{
    const auto [formulation, neoHookean, strain] = GetParam();
    const mesh::HexMesh block = mesh::boxMesh({0, 0, 0}, {0.02, 0.01, 0.01}, {4, 2, 2});
    SolverOptions options;
    options.formulation = formulation;
    options.adaptiveDamping = true;
    const Material material = neoHookean ? Material(NeoHookean::fromShearAndPoisson(4.81e4, 0.48))
                                         : Material(StVenantKirchhoff::fromYoungAndPoisson(1.4e5, 0.3));
    ExplicitSolver solver(block, material, options);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    SolverState state = solver.saveState();
    for (std::size_t n = 0; n < block.nodes.size(); ++n) state.position.set(n, turn * block.nodes[n]);
    solver.restoreState(state);
    std::vector<std::int32_t> all(block.hexes.size());
    for (std::size_t e = 0; e < all.size(); ++e) all[e] = std::int32_t(e);
    solver.addEigenstrain(all, {paperShrinkage(0.05).shape, strain, 0.0, 0.05});
    while (solver.time() < 0.2) solver.step(solver.stableTimeStep());
    // Free: the block may drift and turn as a whole; compare shapes about node 0.
    const Eigen::Vector3d origin = solver.positions()[0];
    double largest = 0;
    for (std::size_t n = 0; n < block.nodes.size(); ++n)
        largest = std::max(largest, (solver.positions()[n] - origin - (1 + strain) * turn * block.nodes[n]).norm());
    std::cout << nameOf(formulation) << (neoHookean ? " neo-Hookean" : " St Venant-Kirchhoff") << " eps " << strain
              << ": shape error " << largest / 0.02 << " of the length, strain energy " << solver.energy().internal << " J\n";
    EXPECT_LT(largest, 1e-11 * 0.02);
    EXPECT_LT(std::abs(solver.energy().internal), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(EveryFormulation, RotatedFreeEigenstrain,
                         ::testing::Values(FreeEigenstrainCase{Formulation::onePointHourglass, true, -0.3},
                                           FreeEigenstrainCase{Formulation::onePointHourglass, true, 0.3},
                                           FreeEigenstrainCase{Formulation::fBar, true, -0.3},
                                           FreeEigenstrainCase{Formulation::fBar, true, 0.3},
                                           FreeEigenstrainCase{Formulation::fullIntegration, true, -0.3},
                                           FreeEigenstrainCase{Formulation::fullIntegration, true, 0.3},
                                           FreeEigenstrainCase{Formulation::onePointHourglass, false, -0.3},
                                           FreeEigenstrainCase{Formulation::fBar, false, 0.3},
                                           FreeEigenstrainCase{Formulation::fullIntegration, false, -0.3}),
                         [](const ::testing::TestParamInfo<FreeEigenstrainCase>& info) {
                             return std::string(nameOf(info.param.formulation)) + (info.param.neoHookean ? "NeoHookean" : "StVenantKirchhoff")
                                    + (info.param.strain < 0 ? "Shrunk" : "Expanded");
                         });

struct Strip {
    static constexpr double length = 0.2, height = 0.01, depth = 0.01;
    std::array<int, 3> cells{40, 4, 1};
    mesh::HexMesh mesh = mesh::boxMesh({0, 0, 0}, {length, height, depth}, cells);
    std::int32_t node(int i, int j, int k) const { return std::int32_t(i + (cells[0] + 1) * (j + (cells[1] + 1) * k)); }
};

// Centreline curvature: least-squares slope of the segment angle against arc length, middle 60%.
double centrelineCurvature(const ExplicitSolver& solver, const Strip& strip)
{
    const int nx = strip.cells[0], jMid = strip.cells[1] / 2;
    auto point = [&](int i) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int k = 0; k <= strip.cells[2]; ++k) p += solver.positions()[strip.node(i, jMid, k)];
        return Eigen::Vector3d(p / (strip.cells[2] + 1));
    };
    std::vector<double> s, angle;
    double arc = 0;
    for (int i = 0; i < nx; ++i) {
        const Eigen::Vector3d d = point(i + 1) - point(i);
        const double length = d.head<2>().norm();
        if (i >= nx / 5 && i < nx - nx / 5) {
            s.push_back(arc + 0.5 * length);
            angle.push_back(std::atan2(d.y(), d.x()));
        }
        arc += length;
    }
    const double n = double(s.size());
    double sm = 0, am = 0;
    for (std::size_t i = 0; i < s.size(); ++i) sm += s[i] / n, am += angle[i] / n;
    double num = 0, den = 0;
    for (std::size_t i = 0; i < s.size(); ++i) num += (s[i] - sm) * (angle[i] - am), den += (s[i] - sm) * (s[i] - sm);
    return num / den;
}

double runBilayer(Formulation formulation, const Material& material, double mismatch)
{
    const Strip strip;
    SolverOptions options;
    options.formulation = formulation;
    options.adaptiveDamping = true;
    ExplicitSolver solver(strip.mesh, material, options);
    // Symmetry plane at x = 0 (the strip is half of one twice as long), plus rigid-motion stops.
    solver.fixNodes(strip.mesh.nodesOf("xmin"), {true, false, false});
    std::vector<std::int32_t> midLine, backLine;
    for (int k = 0; k <= strip.cells[2]; ++k) midLine.push_back(strip.node(0, strip.cells[1] / 2, k));
    for (int j = 0; j <= strip.cells[1]; ++j) backLine.push_back(strip.node(0, j, 0));
    solver.fixNodes(midLine, {false, true, false});
    solver.fixNodes(backLine, {false, false, true});
    std::vector<std::int32_t> lowerLayer;
    for (std::size_t e = 0; e < strip.mesh.hexes.size(); ++e) {
        const int j = int(e / strip.cells[0]) % strip.cells[1];
        if (j < strip.cells[1] / 2) lowerLayer.push_back(std::int32_t(e));
    }
    solver.addEigenstrain(lowerLayer, {rampLawByName("smoothStep"), mismatch, 0.0, 0.05});
    const double dt = solver.stableTimeStep();
    double previous = 0, kappa = 0;
    for (int block = 0; block < 200; ++block) {
        for (int n = 0; n < 500; ++n) solver.step(dt);
        kappa = centrelineCurvature(solver, strip);
        if (solver.time() > 0.1 && std::abs(kappa - previous) < 1e-6 * std::abs(kappa)) break;
        previous = kappa;
    }
    EXPECT_LT(solver.energy().relativeBalanceError(), 0.01);
    return kappa;
}

TEST(Bilayer, TimoshenkoCurvatureOnePoint)
{
    const double mismatch = 0.002;
    const double expected = 3 * mismatch / (2 * Strip::height);
    const double kappa = runBilayer(Formulation::onePointHourglass, NeoHookean::fromShearAndPoisson(4.81e4, 0.3), mismatch);
    std::cout << "bilayer onePoint: kappa " << kappa << " Timoshenko " << expected << " error " << kappa / expected - 1 << "\n";
    RecordProperty("relativeError", std::to_string(kappa / expected - 1));
    EXPECT_NEAR(kappa, expected, 0.02 * expected);
}

TEST(Bilayer, TimoshenkoCurvatureOnePointMembraneRubber)
{
    // The membrane's own Poisson ratio 0.48 (model.md).
    const double mismatch = 0.002;
    const double expected = 3 * mismatch / (2 * Strip::height);
    const double kappa = runBilayer(Formulation::onePointHourglass, NeoHookean::fromShearAndPoisson(4.81e4, 0.48), mismatch);
    std::cout << "bilayer onePoint nu 0.48: kappa " << kappa << " Timoshenko " << expected << " error " << kappa / expected - 1 << "\n";
    RecordProperty("relativeError", std::to_string(kappa / expected - 1));
    EXPECT_NEAR(kappa, expected, 0.02 * expected);
}

} // namespace
} // namespace softgrain::fem
