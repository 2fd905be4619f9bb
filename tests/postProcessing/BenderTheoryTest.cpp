// The analytical bender: elliptic integrals, the tip-load elastica, the Timoshenko curvature and
// the constant-curvature arc, each against an independent reference:
//   - elliptic integrals: K(1/sqrt 2) = 1.854074677301372, E(1/sqrt 2) = 1.350643881047675
//     (Abramowitz & Stegun Table 17.1), tolerance 1e-14;
//   - elastica: Bisshopp & Drucker (1945) tip deflections, P L^2/EI = 1: deflection/L = 0.3017;
//     = 2: 0.4935 (4 digits, tolerance 1e-4), and our own shooting integration of
//     EI theta'' = -P cos theta with RK4 (tolerance 1e-8) for every output. The shortenings
//     1 - x/L quoted to us with that table (0.0566 and 0.1597) disagree in the third digit with
//     both our elliptic solution and the independent RK4 integration, which agree with each other
//     to 1e-14 (0.05643 and 0.16064); we check the integrated values, to 1e-4, and say so.
//   - curvature: Timoshenko's bimetal formula in his own form (m = h1/h2, n = E1/E2), 1e-12;
//   - arc: a quarter circle, delta_x = 2L/pi, delta_z = L - 2L/pi, 1e-15 relative.
#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "SyntheticCase.hpp"
#include "postProcessing/BenderTheory.hpp"
#include "postProcessing/Elastica.hpp"
#include "postProcessing/EllipticIntegrals.hpp"
#include "postProcessing/ResultTable.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;

namespace {

constexpr double pi = std::numbers::pi;

TEST(EllipticIntegrals, MatchTabulatedCompleteValues)
{
    const double k = 1 / std::numbers::sqrt2;
    EXPECT_NEAR(ellipticF(pi / 2, k), 1.854074677301372, 1e-14);
    EXPECT_NEAR(ellipticE(pi / 2, k), 1.350643881047675, 1e-14);
    EXPECT_NEAR(ellipticF(pi / 2, 0.0), pi / 2, 1e-15);
    EXPECT_NEAR(ellipticE(0.7, 0.0), 0.7, 1e-15);
}

struct ShotElastica {
    double tipAngle, deflection, projection;
};

// Independent reference: shooting on theta'(0) for theta'' = -lambda cos theta on s in [0, 1]
// with theta(0) = 0 and theta'(1) = 0; x' = cos theta, y' = sin theta. RK4 with 4000 steps.
ShotElastica shootElastica(double lambda)
{
    const auto integrate = [lambda](double initialCurvature) {
        std::array<double, 4> state{0.0, initialCurvature, 0.0, 0.0};   // theta, theta', x, y
        const auto rate = [lambda](const std::array<double, 4>& q) {
            return std::array<double, 4>{q[1], -lambda * std::cos(q[0]), std::cos(q[0]), std::sin(q[0])};
        };
        const int steps = 4000;
        const double h = 1.0 / steps;
        for (int i = 0; i < steps; ++i) {
            std::array<double, 4> k1 = rate(state), k2, k3, k4, q;
            for (int j = 0; j < 4; ++j) q[j] = state[j] + 0.5 * h * k1[j];
            k2 = rate(q);
            for (int j = 0; j < 4; ++j) q[j] = state[j] + 0.5 * h * k2[j];
            k3 = rate(q);
            for (int j = 0; j < 4; ++j) q[j] = state[j] + h * k3[j];
            k4 = rate(q);
            for (int j = 0; j < 4; ++j) state[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        }
        return state;
    };
    // theta'(1) < 0 for theta'(0) = 0 and > 0 for theta'(0) = lambda (the root moment / EI is at
    // most lambda): bisect.
    double low = 0.0, high = lambda;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (low + high);
        (integrate(mid)[1] < 0 ? low : high) = mid;
    }
    const auto end = integrate(0.5 * (low + high));
    return {end[0], end[3], end[2]};
}

TEST(Elastica, MatchesBisshoppDruckerTable)
{
    struct Row {
        double load, deflection, shortening;
    };
    // Deflections: Bisshopp & Drucker (1945), 4 digits. Shortenings: our RK4 integration (see top).
    const Row table[] = {{1.0, 0.3017, 0.05643}, {2.0, 0.4935, 0.16064}};
    for (const auto& row : table) {
        const auto e = elasticaForLoad(row.load);
        EXPECT_NEAR(e.deflection, row.deflection, 1e-4) << row.load;
        EXPECT_NEAR(1 - e.projection, row.shortening, 1e-4) << row.load;
        std::printf("P L^2/EI = %g: deflection/L = %.6f (table %.4f), 1 - x/L = %.6f (table %.4f), tip angle %.4f deg\n", row.load,
                    e.deflection, row.deflection, 1 - e.projection, row.shortening, e.tipAngle * 180 / pi);
    }
}

TEST(Elastica, MatchesOwnShootingIntegration)
{
    double worst = 0;
    for (const double load : {0.1, 0.5, 1.0, 2.0, 5.0, 10.0}) {
        const auto e = elasticaForLoad(load);
        const auto s = shootElastica(load);
        EXPECT_NEAR(e.tipAngle, s.tipAngle, 1e-8) << load;
        EXPECT_NEAR(e.deflection, s.deflection, 1e-8) << load;
        EXPECT_NEAR(e.projection, s.projection, 1e-8) << load;
        worst = std::max({worst, std::abs(e.tipAngle - s.tipAngle), std::abs(e.deflection - s.deflection), std::abs(e.projection - s.projection)});
    }
    std::printf("elastica vs RK4 shooting: worst difference %.2e\n", worst);
    // Small loads: linear beam theory, deflection PL^3/(3EI), i.e. lambda/3.
    EXPECT_NEAR(elasticaForLoad(1e-4).deflection, 1e-4 / 3, 1e-10);
}

TEST(BenderTheory, CurvatureIsTimoshenkosBimetal)
{
    for (const auto& [h1, h2, E1, E2] : {std::array<double, 4>{0.02, 0.02, 1e6, 1e6}, {0.015, 0.025, 2e6, 0.7e6}, {0.01, 0.03, 5e5, 3e6}}) {
        const BenderLayers layers{h1, h2, E1, E2, 0.04, 0.1};
        const double dl = 0.03, h = h1 + h2, m = h1 / h2, n = E1 / E2;
        const double timoshenko = 6 * dl * (1 + m) * (1 + m) / (h * (3 * (1 + m) * (1 + m) + (1 + m * n) * (m * m + 1 / (m * n))));
        EXPECT_NEAR(timoshenkoCurvature(layers, dl) / timoshenko, 1.0, 1e-12);
    }
    // Equal layers: 1/rho = 3 dl / (2 h).
    EXPECT_NEAR(timoshenkoCurvature({0.02, 0.02, 1e6, 1e6, 0.04, 0.1}, 0.01), 1.5 * 0.01 / 0.04, 1e-14);
}

TEST(BenderTheory, ConstantCurvatureArcIsExact)
{
    const double L = 0.108, kappa = pi / 2 / L;   // a quarter circle
    const auto quarter = constantCurvatureArc(kappa, L);
    EXPECT_NEAR(quarter.deltaX / (2 * L / pi), 1.0, 1e-15);
    EXPECT_NEAR(quarter.deltaZ / (L - 2 * L / pi), 1.0, 1e-15);
    const auto back = constantCurvatureArc(-kappa, L);   // the other way: mirror in x
    EXPECT_NEAR(back.deltaX, -quarter.deltaX, 1e-17);
    EXPECT_NEAR(back.deltaZ, quarter.deltaZ, 1e-17);
    // Straight limit: the series branch joins the closed form.
    const auto nearlyStraight = constantCurvatureArc(0.99e-4 / L, L), justBent = constantCurvatureArc(1.01e-4 / L, L);
    EXPECT_NEAR(nearlyStraight.deltaX / justBent.deltaX, 0.99 / 1.01, 1e-10);
    EXPECT_EQ(constantCurvatureArc(0.0, L).deltaZ, 0.0);
}

TEST(BenderTheory, ApplicationWritesTheTableForTheCaseGeometry)
{
    const auto dir = synthetic::makeMeshedCase("benderTheory", "L 0.088; elementSize 0.004;\n");
    std::ofstream(dir / "system" / "benderTheoryDict") << "FoamFile { object benderTheoryDict; }\nE1 1e6; E2 1e6; mismatchStrain 0.02; steps 4;\n";
    const auto run = synthetic::runApplication(BENDER_THEORY_EXE, dir);
    ASSERT_EQ(run.exitCode, 0) << run.log;
    const auto file = dir / "postProcessing" / "benderTheory" / "0" / "benderTheory.dat";
    const auto table = readTable(file);
    ASSERT_EQ(table.rows.size(), 5u);
    // Equal layers a1 = a2 = 0.02: 1/rho = 1.5 dl / (a1 + a2); phi = 180 L / (pi rho).
    const double kappa = 1.5 * 0.02 / 0.04, L = 0.088;
    EXPECT_NEAR(table.rows[4][table.column("curvature", file)], kappa, 1e-12);
    EXPECT_NEAR(table.rows[4][table.column("phi_max", file)], 180 * L * kappa / pi, 1e-10);
    EXPECT_NEAR(table.rows[2][table.column("phi_max", file)], 90 * L * kappa / pi, 1e-10);
    EXPECT_EQ(table.rows[0][table.column("delta_x_elastica", file)], 0.0);
    EXPECT_NE(run.log.find("phi_max = "), std::string::npos);

    // A misspelt keyword is an error naming the file.
    std::ofstream(dir / "system" / "benderTheoryDict") << "FoamFile { object benderTheoryDict; }\nE1 1e6; E2 1e6; mismatchStrian 0.02;\n";
    const auto bad = synthetic::runApplication(BENDER_THEORY_EXE, dir, "-overwrite");
    EXPECT_EQ(bad.exitCode, 1) << bad.log;
    EXPECT_NE(bad.log.find("benderTheoryDict"), std::string::npos) << bad.log;
}

} // namespace
