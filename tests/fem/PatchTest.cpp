// Patch test: a uniform deformation gradient on a distorted mesh must give zero out-of-balance
// force at every interior node and the exact strain energy V W(A), for each formulation.
// Reference: the linear field itself; tolerance 1e-10 relative (round-off only).
#include <gtest/gtest.h>

#include <random>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

mesh::HexMesh distortedBox()
{
    const std::array<int, 3> cells{3, 3, 3};
    mesh::HexMesh m = mesh::boxMesh({0, 0, 0}, {0.03, 0.03, 0.03}, cells);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> shift(-0.3 * 0.01, 0.3 * 0.01);   // 30% of the cell size
    for (int k = 1; k < 3; ++k)
        for (int j = 1; j < 3; ++j)
            for (int i = 1; i < 3; ++i) {
                const int n = i + 4 * (j + 4 * k);
                m.nodes.x[n] += shift(random);
                m.nodes.y[n] += shift(random);
                m.nodes.z[n] += shift(random);
            }
    return m;
}

void runPatchTest(Formulation formulation, const Material& material)
{
    const mesh::HexMesh m = distortedBox();
    SolverOptions options;
    options.formulation = formulation;
    options.density = 1000;
    ExplicitSolver solver(m, material, options);

    // A finite, non-symmetric uniform deformation gradient (stretch, shear and rotation).
    Eigen::Matrix3d A;
    A << 1.10, 0.05, -0.02, 0.03, 0.95, 0.04, -0.01, 0.02, 1.05;
    SolverState state = solver.saveState();
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        const Eigen::Vector3d x = A * m.nodes[n];
        state.position.x[n] = x.x();
        state.position.y[n] = x.y();
        state.position.z[n] = x.z();
    }
    solver.restoreState(state);
    solver.step(1e-9);

    double forceScale = 0;
    for (std::size_t n = 0; n < m.nodes.size(); ++n) forceScale = std::max(forceScale, solver.internalForces()[n].norm());
    for (int k = 1; k < 3; ++k)
        for (int j = 1; j < 3; ++j)
            for (int i = 1; i < 3; ++i) {
                const int n = i + 4 * (j + 4 * k);
                EXPECT_LT(solver.internalForces()[n].norm(), 1e-10 * forceScale) << "interior node " << n;
            }
    const double volume = 0.03 * 0.03 * 0.03;
    const double exactEnergy = volume * std::visit([&](const auto& mat) { return stressAndEnergy(mat, A).energyDensity; }, material);
    EXPECT_NEAR(solver.energy().internal, exactEnergy, 1e-10 * exactEnergy);
    EXPECT_NEAR(solver.energy().hourglass, 0.0, 1e-12 * exactEnergy);
}

TEST(PatchTest, OnePointHourglassNeoHookean) { runPatchTest(Formulation::onePointHourglass, NeoHookean::fromShearAndPoisson(1e5, 0.45)); }
TEST(PatchTest, FBarNeoHookean) { runPatchTest(Formulation::fBar, NeoHookean::fromShearAndPoisson(1e5, 0.45)); }
TEST(PatchTest, FullIntegrationNeoHookean) { runPatchTest(Formulation::fullIntegration, NeoHookean::fromShearAndPoisson(1e5, 0.45)); }
TEST(PatchTest, OnePointHourglassStVenantKirchhoff) { runPatchTest(Formulation::onePointHourglass, StVenantKirchhoff::fromYoungAndPoisson(1e6, 0.3)); }
TEST(PatchTest, FBarStVenantKirchhoff) { runPatchTest(Formulation::fBar, StVenantKirchhoff::fromYoungAndPoisson(1e6, 0.3)); }

} // namespace
} // namespace softgrain::fem
