// Cantilever beams under a dead tip load, quasi-static by kinetic damping.
//  - Small deflection: Euler-Bernoulli, delta = P L^3 / (3 E I); L/h = 20 so that shear adds only
//    ~0.3% (Timoshenko). Tolerance 2% on a 40 x 2 x 1 mesh (issue 4).
//  - Large deflection: the elastica of Bisshopp & Drucker (1945), computed here by shooting on the
//    elastica ODE  theta'' = -alpha cos(theta), theta(0) = 0, theta'(1) = 0, alpha = P L^2 / (E I),
//    s in [0, 1] (RK4, 4000 steps, bisection on theta'(0)); tip deflections
//    delta_v / L = int sin(theta) ds, delta_h / L = 1 - int cos(theta) ds. Tolerance 2% on each.
#include <gtest/gtest.h>

#include <iostream>

#include "TestSupport.hpp"

namespace softgrain::fem {
namespace {

struct ElasticaTip {
    double vertical, horizontal;   // divided by L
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
    return {s[1], {s[3], 1.0 - s[2]}};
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
    EXPECT_NEAR(measured, expected, 0.02 * expected);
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
        EXPECT_NEAR(-tip.y(), expected.vertical, 0.02 * expected.vertical) << "alpha " << target;
        EXPECT_NEAR(-tip.x(), expected.horizontal, 0.02 * expected.horizontal) << "alpha " << target;
    }
}

} // namespace
} // namespace softgrain::fem
