// Boundary conditions with exact or classical references.
//  - Follower pressure: a Neo-Hookean cube (symmetry planes on three faces) under pressure p on the
//    other three, acting on the current area. Exact: sigma = -p I, so K (J - 1) = -p and every
//    stretch is J^(1/3) (a dead load on the reference area would give K (J-1) J^(2/3) = -p instead).
//    Tolerance 1e-6 relative on the stretch.
//  - Follower pressure on a closed surface that turns: a free cube spinning about an oblique axis
//    (86 deg in the run) under a pressure on all six faces. Exact: the pressure on a closed surface
//    has no net force and, on the flat faces of a cube, no net moment, in any orientation. So the
//    momentum keeps its start value to round-off (measured 6e-17 of one face's impulse; tolerance
//    1e-15), and so does the discrete angular momentum sum m x_(n+1) x v_(n+1/2) of central
//    differences, up to two measured effects: the vibrating faces warp a little, where a quarter
//    of the area vector per node is not moment-exact (measured 6e-9 of the spin's angular momentum
//    with full integration, 2e-8 with F-bar; tolerance 1e-7), and the one-point element's
//    co-rotational hourglass frame, two iterations per step, lags the spin (1.2e-7 even without
//    pressure, 1.3e-7 with; tolerance 5e-7). Catches a pressure that does not follow its face: with
//    the area vectors frozen at the reference the angular momentum changes by 80 times its value.
//    Also a face whose force has the wrong sign or area (a net force).
//  - Rigid end board: a cantilever (L/h = 20, 40 x 2 x 1) whose tip face is tied to a light rigid
//    body, loaded through the tied nodes. Euler-Bernoulli: tip slope P L^2 / (2 E I) and deflection
//    P L^3 / (3 E I); the body's rotation and centre must match within 2%.
#include <gtest/gtest.h>

#include <iostream>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

TEST(FollowerPressure, HydrostaticCompressionOfNeoHookeanCube)
{
    const double side = 0.01;
    const mesh::HexMesh cube = mesh::boxMesh({0, 0, 0}, {side, side, side}, {2, 2, 2});
    const NeoHookean material = NeoHookean::fromShearAndPoisson(4.81e4, 0.45);
    SolverOptions options;
    options.adaptiveDamping = true;
    ExplicitSolver solver(cube, material, options);
    solver.fixNodes(cube.nodesOf("xmin"), {true, false, false});
    solver.fixNodes(cube.nodesOf("ymin"), {false, true, false});
    solver.fixNodes(cube.nodesOf("zmin"), {false, false, true});
    const double pressure = 0.2 * material.bulkModulus;
    for (const char* face : {"xmax", "ymax", "zmax"})
        solver.addFollowerPressure(face, [pressure](double t) { return pressure * std::min(1.0, t / 0.02); });
    double dt = solver.stableTimeStep();
    for (int n = 0; n < 40000 && (solver.time() < 0.05 || solver.outOfBalanceForce() > 1e-9 * solver.externalForceNorm()); ++n) {
        if (n % 100 == 0) dt = solver.stableTimeStep();
        solver.step(dt);
    }
    const double stretch = std::cbrt(1.0 - pressure / material.bulkModulus);
    const auto corner = cube.nodesOf("xmax");
    for (auto n : corner) EXPECT_NEAR(solver.positions()[n].x(), stretch * side, 1e-6 * side);
    std::cout << "follower pressure: stretch " << solver.positions()[corner.back()].x() / side << " exact " << stretch << "\n";
}

void spinUnderClosedSurfacePressure(Formulation formulation, double angularTolerance)
{
    const double side = 0.01, spin = 30.0, pressure = 2e4;   // rad/s; 0.05 s turn 1.5 rad
    const mesh::HexMesh cube = mesh::boxMesh({0, 0, 0}, {side, side, side}, {3, 3, 3});
    SolverOptions options;
    options.formulation = formulation;
    ExplicitSolver solver(cube, NeoHookean::fromShearAndPoisson(4.81e4, 0.45), options);
    for (const char* face : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"})
        solver.addFollowerPressure(face, [pressure](double t) { return pressure * std::min(1.0, t / 0.02); });
    // A rigid spin about the cube's centre.
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized(), centre = Eigen::Vector3d::Constant(side / 2);
    SolverState state = solver.saveState();
    for (std::size_t n = 0; n < cube.nodes.size(); ++n) state.velocity.set(n, spin * axis.cross(cube.nodes[n] - centre));
    solver.restoreState(state);
    const auto mass = solver.nodalMasses();
    auto momenta = [&] {
        Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();
        for (std::size_t n = 0; n < mass.size(); ++n) {
            linear += mass[n] * solver.velocities()[n];
            angular += mass[n] * (solver.positions()[n] - centre).cross(solver.velocities()[n]);
        }
        return std::pair{linear, angular};
    };
    const double dt = 0.5 * solver.stableTimeStep();
    solver.step(dt);
    const auto [linear0, angular0] = momenta();
    double largestLinear = 0, largestAngular = 0;
    while (solver.time() < 0.05) {
        solver.step(dt);
        const auto [linear, angular] = momenta();
        largestLinear = std::max(largestLinear, (linear - linear0).norm());
        largestAngular = std::max(largestAngular, (angular - angular0).norm());
    }
    // Scales: the momentum the pressure on one face would give the cube in the run, and the start
    // angular momentum.
    const double impulse = pressure * side * side * solver.time();
    const Eigen::Vector3d turned = solver.positions()[cube.nodesOf("xmax").front()] - solver.positions()[cube.nodesOf("xmin").front()];
    std::cout << "closed-surface pressure (" << nameOf(formulation) << "): momentum change " << largestLinear / impulse
              << " of one face's impulse, angular momentum change " << largestAngular / angular0.norm() << " of its value; x edge turned "
              << std::acos(turned.normalized().x()) * 180 / M_PI << " deg\n";
    EXPECT_GT(std::acos(turned.normalized().x()), 0.5);   // the faces did turn
    EXPECT_LT(largestLinear, 1e-15 * impulse);
    EXPECT_LT(largestAngular, angularTolerance * angular0.norm());
}

TEST(FollowerPressure, SpinningCubeUnderClosedSurfacePressureKeepsItsMomentaOnePoint)
{
    spinUnderClosedSurfacePressure(Formulation::onePointHourglass, 5e-7);
}
TEST(FollowerPressure, SpinningCubeUnderClosedSurfacePressureKeepsItsMomentaFBar) { spinUnderClosedSurfacePressure(Formulation::fBar, 1e-7); }
TEST(FollowerPressure, SpinningCubeUnderClosedSurfacePressureKeepsItsMomentaFullIntegration)
{
    spinUnderClosedSurfacePressure(Formulation::fullIntegration, 1e-7);
}

TEST(RigidBody, TiedEndBoardFollowsEulerBernoulliTip)
{
    const double length = 0.2, height = 0.01, depth = 0.01, young = 1e6;
    const mesh::HexMesh beam = mesh::boxMesh({0, 0, 0}, {length, height, depth}, {40, 2, 1});
    SolverOptions options;
    options.adaptiveDamping = true;
    ExplicitSolver solver(beam, StVenantKirchhoff::fromYoungAndPoisson(young, 0.3), options);
    solver.fixNodes(beam.nodesOf("xmin"));
    const auto tip = beam.nodesOf("xmax");
    const std::size_t body = solver.tieRigidBody(
        tip, RigidBodyProperties::box(10.0, {0.001, height, depth}, {length + 0.0005, height / 2, depth / 2}));
    const double inertia = depth * height * height * height / 12;
    const double load = 1e-3 * 3 * young * inertia / (length * length);   // tip deflection 1e-3 L
    solver.addPointLoad(tip, {0, -load / double(tip.size()), 0});
    const Eigen::Vector3d start = solver.rigidBody(body).centre;
    const std::int64_t steps = testing::relax(solver, solver.stableTimeStep(), 400000, 1e-6);
    EXPECT_LT(steps, 400000);
    const RigidBodyState& board = solver.rigidBody(body);
    const double slope = -std::atan2(board.rotation(1, 0), board.rotation(0, 0));
    const double expectedSlope = load * length * length / (2 * young * inertia);
    const double deflection = -(board.centre - start).y();
    const double expectedDeflection = load * length * length * length / (3 * young * inertia);
    std::cout << "rigid end board: slope " << slope << " vs " << expectedSlope << " (" << slope / expectedSlope - 1
              << "), deflection " << deflection << " vs " << expectedDeflection << " (" << deflection / expectedDeflection - 1 << ")\n";
    EXPECT_NEAR(slope, expectedSlope, 0.02 * expectedSlope);
    // The board's centre sits half its thickness beyond the tip; it moves with the tip face centre
    // plus the rotation's lever (second order here).
    EXPECT_NEAR(deflection, expectedDeflection, 0.02 * expectedDeflection);
}

// A free block whose every node is tied to one heavy rigid body, pushed by a constant force
// against mass damping alpha: nothing deforms, so the work of the force is the body's kinetic
// energy plus what the damping took. The account books the kinetic energy at t_n as the product
// 1/2 m v_(n-1/2) v_(n+1/2), for which the force's trapezoidal work is exact; the body's damping
// is booked with the midpoint velocity, which leaves a first-order error, about alpha dt of the
// energy scale (measured 0.78 alpha dt, halving with dt). Booked with v_(n+1/2) in place of
// v_(n-1/2), the error was 45 % by the second step, and the solver stopped the run.
double freeTiedBodyBalance(double dt, int steps, double alpha)
{
    const mesh::HexMesh block = mesh::boxMesh({0, 0, 0}, {0.01, 0.01, 0.01}, {1, 1, 1});
    SolverOptions options;
    options.massDamping = alpha;
    ExplicitSolver solver(block, StVenantKirchhoff::fromYoungAndPoisson(1e6, 0.3), options);
    std::vector<std::int32_t> all(block.nodes.size());
    for (std::size_t n = 0; n < all.size(); ++n) all[n] = static_cast<std::int32_t>(n);
    solver.tieRigidBody(all, RigidBodyProperties::box(7800.0, {0.01, 0.01, 0.01}, {0.005, 0.005, 0.005}));
    solver.addPointLoad(all, {0.1, 0.0, 0.0});
    for (int k = 0; k < steps; ++k) solver.step(dt);
    const EnergyAccount& e = solver.energy();
    std::cout << "free tied body, dt " << dt << " s: kinetic " << e.kinetic << " J, damping " << e.damping << " J, work " << e.externalWork
              << " J, balance " << e.relativeBalanceError() << " of the scale (alpha dt " << alpha * dt << ")\n";
    EXPECT_GT(e.kinetic, 0.1 * e.externalWork);
    EXPECT_GT(e.damping, 0.1 * e.externalWork);
    return e.relativeBalanceError();
}

TEST(RigidBody, FreeTiedBodyKeepsTheEnergyBalanceUnderDamping)
{
    const double alpha = 20.0;
    const double coarse = freeTiedBodyBalance(1e-4, 200, alpha), fine = freeTiedBodyBalance(5e-5, 400, alpha);
    EXPECT_LT(coarse, 1.2 * alpha * 1e-4);
    EXPECT_NEAR(coarse / fine, 2.0, 0.1);   // first order in dt
}

} // namespace
} // namespace softgrain::fem
