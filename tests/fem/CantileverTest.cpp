// Cantilever beams under a dead tip load, quasi-static by kinetic damping.
//  - Small deflection: Euler-Bernoulli, delta = P L^3 / (3 E I); L/h = 20 so that shear adds only
//    ~0.3% (Timoshenko). Measured -0.32 % on a 40 x 2 x 1 mesh; tolerance 1 %.
//  - Large deflection: the elastica of Bisshopp & Drucker (1945), computed here by shooting on the
//    elastica ODE  theta'' = -alpha cos(theta), theta(0) = 0, theta'(1) = 0, alpha = P L^2 / (E I),
//    s in [0, 1] (RK4, 4000 steps, bisection on theta'(0)); tip deflections
//    delta_v / L = int sin(theta) ds, delta_h / L = 1 - int cos(theta) ds. Measured errors at
//    alpha = 1 ... 10 up to 0.26 % (vertical) and 0.47 % (horizontal); tolerance 1 % on each.
//  - The end board at large rotation: the same beam with a light rigid board tied to its tip face
//    (as the finger's end board), loaded through the board's nodes at alpha = 1 and 2; the board's
//    rotation must be the elastica's tip slope theta(1) (26.4 and 44.8 deg; measured -0.27 % and
//    -0.20 %, tolerance 1 %) and the tip face's deflection the elastica's (-0.26 %, -0.16 %). Catches a rigid body whose rotation is updated to first order only (a drift that grows
//    with the angle) or whose tied nodes do not follow its rotation.
#include <gtest/gtest.h>

#include <iostream>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

struct ElasticaTip {
    double vertical, horizontal;   // divided by L
    double slope = 0;              // theta(1), rad
};

// Integrates theta'' = -alpha cos(theta) from the clamp with slope rate kappa0; returns theta'(1)
// and the tip position.
struct ElasticaShot {
    double tipCurvature;
    ElasticaTip tip;
};
ElasticaShot shootElastica(double alpha, double kappa0)
{
    const int steps = 4000;
    const double h = 1.0 / steps;
    // state: theta, theta', x, y
    std::array<double, 4> s{0, kappa0, 0, 0};
    auto rhs = [alpha](const std::array<double, 4>& q) {
        return std::array<double, 4>{q[1], -alpha * std::cos(q[0]), std::cos(q[0]), std::sin(q[0])};
    };
    for (int i = 0; i < steps; ++i) {
        auto add = [](const std::array<double, 4>& a, const std::array<double, 4>& b, double f) {
            return std::array<double, 4>{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2], a[3] + f * b[3]};
        };
        const auto k1 = rhs(s);
        const auto k2 = rhs(add(s, k1, h / 2));
        const auto k3 = rhs(add(s, k2, h / 2));
        const auto k4 = rhs(add(s, k3, h));
        for (int j = 0; j < 4; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return {s[1], {s[3], 1.0 - s[2], s[0]}};
}

ElasticaTip elasticaTip(double alpha)
{
    // theta'(1) rises monotonically with kappa0 on [0, alpha] (kappa0 = alpha x_tip / L <= alpha).
    double lo = 0, hi = alpha;
    for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        (shootElastica(alpha, mid).tipCurvature > 0 ? hi : lo) = mid;
    }
    return shootElastica(alpha, 0.5 * (lo + hi)).tip;
}

TEST(Elastica, ReferenceMatchesBisshoppDrucker)
{
    // Elliptic-integral values tabulated by Mattiasson (1981, Int. J. Numer. Meth. Eng. 17) for the
    // Bisshopp-Drucker problem: alpha = 1: delta_h/L = 0.05643, delta_v/L = 0.30172;
    // alpha = 10: 0.55500, 0.81061. And the linear limit delta_v/L = alpha/3.
    EXPECT_NEAR(elasticaTip(1).vertical, 0.30172, 2e-5);
    EXPECT_NEAR(elasticaTip(1).horizontal, 0.05643, 2e-5);
    EXPECT_NEAR(elasticaTip(10).vertical, 0.81061, 2e-5);
    EXPECT_NEAR(elasticaTip(10).horizontal, 0.55500, 2e-5);
    EXPECT_NEAR(elasticaTip(0.003).vertical, 0.001, 1e-6);
}

struct CantileverModel {
    static constexpr double length = 0.2, height = 0.01, depth = 0.01;
    static constexpr double young = 1e6, poisson = 0.3;
    std::array<int, 3> cells;
    mesh::HexMesh mesh;
    explicit CantileverModel(std::array<int, 3> c) : cells(c), mesh(mesh::boxMesh({0, 0, 0}, {length, height, depth}, c)) {}
    double bendingStiffness() const { return young * depth * height * height * height / 12; }
};

// Tip deflection (mean over the tip face, divided by L) under a dead load -P e_y.
Eigen::Vector3d relaxedTipDisplacement(ExplicitSolver& solver, const CantileverModel& beam, std::int64_t maxSteps)
{
    const double dt = solver.stableTimeStep();
    const std::int64_t steps = testing::relax(solver, dt, maxSteps, 1e-6);
    EXPECT_LT(steps, maxSteps) << "did not converge";
    std::cout << "relaxed in " << steps << " steps\n";
    return testing::meanDisplacement(solver, beam.mesh.nodesOf("xmax")) / beam.length;
}

ExplicitSolver makeCantilever(const CantileverModel& beam, Formulation formulation, const Material& material)
{
    SolverOptions options;
    options.formulation = formulation;
    options.density = 1000;
    options.adaptiveDamping = true;
    ExplicitSolver solver(beam.mesh, material, options);
    solver.fixNodes(beam.mesh.nodesOf("xmin"));
    return solver;
}

TEST(Cantilever, SmallDeflectionAgainstEulerBernoulli)
{
    const CantileverModel beam({40, 2, 1});
    ExplicitSolver solver = makeCantilever(beam, Formulation::onePointHourglass,
                                           StVenantKirchhoff::fromYoungAndPoisson(beam.young, beam.poisson));
    const double load = 1e-3 * 3 * beam.bendingStiffness() / (beam.length * beam.length * beam.length) * beam.length;   // delta/L = 1e-3
    solver.addSurfaceTraction("xmax", {0, -load / (beam.height * beam.depth), 0});
    const double expected = load * beam.length * beam.length / (3 * beam.bendingStiffness());   // delta / L
    const double measured = -relaxedTipDisplacement(solver, beam, 400000).y();
    std::cout << "small deflection: measured " << measured << " Euler-Bernoulli " << expected << " error " << measured / expected - 1 << "\n";
    RecordProperty("relativeError", std::to_string(measured / expected - 1));
    EXPECT_NEAR(measured, expected, 0.01 * expected);
}

TEST(Cantilever, LargeDeflectionAgainstElastica)
{
    const CantileverModel beam({40, 2, 1});
    ExplicitSolver solver = makeCantilever(beam, Formulation::onePointHourglass,
                                           StVenantKirchhoff::fromYoungAndPoisson(beam.young, beam.poisson));
    double alpha = 0;
    const double toLoad = beam.bendingStiffness() / (beam.length * beam.length) / (beam.height * beam.depth);
    solver.addSurfaceTraction("xmax", {0, -toLoad, 0}, [&alpha](double) { return alpha; });
    for (double target : {1.0, 2.0, 5.0, 10.0}) {
        alpha = target;   // load steps, each relaxed from the previous equilibrium
        const Eigen::Vector3d tip = relaxedTipDisplacement(solver, beam, 600000);
        const ElasticaTip expected = elasticaTip(target);
        std::cout << "alpha " << target << ": vertical " << -tip.y() << " vs " << expected.vertical << " ("
                  << -tip.y() / expected.vertical - 1 << "), horizontal " << -tip.x() << " vs " << expected.horizontal << " ("
                  << -tip.x() / expected.horizontal - 1 << ")\n";
        EXPECT_NEAR(-tip.y(), expected.vertical, 0.01 * expected.vertical) << "alpha " << target;
        EXPECT_NEAR(-tip.x(), expected.horizontal, 0.01 * expected.horizontal) << "alpha " << target;
    }
}

TEST(Cantilever, TiedEndBoardTurnsWithTheElasticaTip)
{
    const CantileverModel beam({40, 2, 1});
    ExplicitSolver solver = makeCantilever(beam, Formulation::onePointHourglass,
                                           StVenantKirchhoff::fromYoungAndPoisson(beam.young, beam.poisson));
    const auto tip = beam.mesh.nodesOf("xmax");
    // A board 1 mm thick beyond the tip face, of the beam's density: light against the beam.
    const std::size_t board = solver.tieRigidBody(
        tip, RigidBodyProperties::box(1000.0, {0.001, beam.height, beam.depth}, {beam.length + 0.0005, beam.height / 2, beam.depth / 2}));
    double alpha = 0;
    const double toLoad = beam.bendingStiffness() / (beam.length * beam.length);
    solver.addPointLoad(tip, {0, -toLoad / double(tip.size()), 0}, [&alpha](double) { return alpha; });
    for (double target : {1.0, 2.0}) {
        alpha = target;
        const Eigen::Vector3d displacement = relaxedTipDisplacement(solver, beam, 600000);
        const Eigen::Matrix3d& rotation = solver.rigidBody(board).rotation;
        const double turned = -std::atan2(rotation(1, 0), rotation(0, 0));
        const ElasticaTip expected = elasticaTip(target);
        // The rotation is a rotation about z: its other entries stay those of one.
        EXPECT_NEAR(rotation(2, 2), 1.0, 1e-12);
        EXPECT_NEAR((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
        std::cout << "end board at alpha " << target << ": turned " << turned * 180 / M_PI << " deg vs elastica "
                  << expected.slope * 180 / M_PI << " (" << turned / expected.slope - 1 << "), tip vertical " << -displacement.y()
                  << " vs " << expected.vertical << " (" << -displacement.y() / expected.vertical - 1 << ")\n";
        EXPECT_NEAR(turned, expected.slope, 0.01 * expected.slope) << "alpha " << target;
        EXPECT_NEAR(-displacement.y(), expected.vertical, 0.01 * expected.vertical) << "alpha " << target;
    }
}

} // namespace
} // namespace softgrain::fem
