// Head-on Hertz impacts without damping, sphere-sphere and sphere-wall.
// Reference: Hertz theory (Johnson, Contact Mechanics, 1985, Sec. 11.4):
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5),  delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
// Tolerance: 1% on both (the requirement); the step is t_c / 2000 so the sampling error
// is 0.05% of t_c.
#include "DemTestScenes.hpp"

#include "dem/EffectiveProperties.hpp"
#include "dem/TimeStep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

namespace softgrain::dem {
namespace {

struct ImpactMeasurement {
    double contactTime = 0.0;
    double largestOverlap = 0.0;
    double speedRatio = 0.0; // rebound / impact normal speed
};

double theoryOverlap(double mStar, double rStar, double eStar, double v)
{
    return std::pow(15.0 * mStar * v * v / (16.0 * eStar * std::sqrt(rStar)), 0.4);
}

// Steps until the bodies separate; overlap(sim) gives the current overlap (<= 0 when apart).
template <class Overlap, class NormalSpeed>
ImpactMeasurement measureImpact(DemSimulation& sim, double impactSpeed, Overlap overlap, NormalSpeed normalSpeed)
{
    ImpactMeasurement m;
    bool touched = false;
    for (int step = 0; step < 100000; ++step) {
        sim.step();
        const double delta = overlap(sim);
        if (delta > 0.0) {
            touched = true;
            m.contactTime += sim.settings().timeStep;
            m.largestOverlap = std::max(m.largestOverlap, delta);
        } else if (touched) {
            m.speedRatio = normalSpeed(sim) / impactSpeed;
            return m;
        }
    }
    ADD_FAILURE() << "bodies did not separate";
    return m;
}

ImpactMeasurement twoSphereImpact(const Material& material, double radius, double speed, double restitution)
{
    const MaterialTable materials{material};
    ParticleData particles;
    const double mass = material.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double eStar = pairElasticity(material, material).effectiveModulus;
    const double tc = hertzContactTime(0.5 * mass, 0.5 * radius, eStar, speed);
    const double dt = tc / 2000.0;
    const double gap = 5.0 * speed * dt;
    particles.addSphere({0.0, 0.0, 0.0}, radius, 0, materials, 0, {0.5 * speed, 0.0, 0.0});
    particles.addSphere({2.0 * radius + gap, 0.0, 0.0}, radius, 0, materials, 0, {-0.5 * speed, 0.0, 0.0});
    DemSimulation sim(particles, materials, test::hertzMindlin(restitution, 0.5), {dt, 0.1 * radius, {}});
    return measureImpact(
        sim, speed,
        [](const DemSimulation& s) { return s.particles().radius[0] * 2.0 - (s.particles().x[1] - s.particles().x[0]); },
        [](const DemSimulation& s) { return s.particles().vx[1] - s.particles().vx[0]; });
}

// A sphere falling onto a wall (plane, or two triangles of a square) from just above.
ImpactMeasurement sphereWallImpact(const Material& material, double radius, double speed, double restitution,
                                   bool triangulated)
{
    const MaterialTable materials{material};
    ParticleData particles;
    const double mass = material.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double eStar = pairElasticity(material, material).effectiveModulus;
    const double tc = hertzContactTime(mass, radius, eStar, speed);
    const double dt = tc / 2000.0;
    particles.addSphere({0.1 * radius, 0.2 * radius, radius + 5.0 * speed * dt}, radius, 0, materials, 0,
                        {0.0, 0.0, -speed});
    DemSimulation sim(particles, materials, test::hertzMindlin(restitution, 0.5), {dt, 0.1 * radius, {}});
    if (triangulated) {
        const double h = 4.0 * radius;
        sim.addTriangulatedWall(TriangulatedWall({-h, h, h, -h}, {-h, -h, h, h}, {0.0, 0.0, 0.0, 0.0},
                                                 {{0, 1, 2}, {0, 2, 3}}, 0));
    } else {
        sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0));
    }
    return measureImpact(
        sim, speed, [](const DemSimulation& s) { return s.particles().radius[0] - s.particles().z[0]; },
        [](const DemSimulation& s) { return s.particles().vz[0]; });
}

class HertzImpact : public ::testing::TestWithParam<std::tuple<int, double>> {
protected:
    [[nodiscard]] Material material() const
    {
        return std::get<0>(GetParam()) == 0 ? test::particleMaterial() : test::steel();
    }
    [[nodiscard]] double speed() const { return std::get<1>(GetParam()); }
};

TEST_P(HertzImpact, SphereSphereContactTimeAndOverlapMatchHertz)
{
    const double radius = 2e-3;
    const Material m = material();
    const double mass = m.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double eStar = pairElasticity(m, m).effectiveModulus;
    const auto measured = twoSphereImpact(m, radius, speed(), 1.0);
    const double tc = hertzContactTime(0.5 * mass, 0.5 * radius, eStar, speed());
    const double deltaMax = theoryOverlap(0.5 * mass, 0.5 * radius, eStar, speed());
    EXPECT_NEAR(measured.contactTime / tc, 1.0, 0.01);
    EXPECT_NEAR(measured.largestOverlap / deltaMax, 1.0, 0.01);
    std::printf("sphere-sphere E %.3g Pa, v %.2g m/s: contact time error %+.2e, overlap error %+.2e\n",
                m.youngsModulus, speed(), measured.contactTime / tc - 1.0, measured.largestOverlap / deltaMax - 1.0);
}

TEST_P(HertzImpact, SphereWallContactTimeAndOverlapMatchHertz)
{
    const double radius = 2e-3;
    const Material m = material();
    const double mass = m.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double eStar = pairElasticity(m, m).effectiveModulus;
    const double tc = hertzContactTime(mass, radius, eStar, speed());
    const double deltaMax = theoryOverlap(mass, radius, eStar, speed());
    for (const bool triangulated : {false, true}) {
        const auto measured = sphereWallImpact(m, radius, speed(), 1.0, triangulated);
        std::printf("sphere-%s E %.3g Pa, v %.2g m/s: contact time error %+.2e, overlap error %+.2e\n",
                    triangulated ? "triangles" : "plane", m.youngsModulus, speed(), measured.contactTime / tc - 1.0,
                    measured.largestOverlap / deltaMax - 1.0);
        EXPECT_NEAR(measured.contactTime / tc, 1.0, 0.01) << (triangulated ? "triangles" : "plane");
        EXPECT_NEAR(measured.largestOverlap / deltaMax, 1.0, 0.01) << (triangulated ? "triangles" : "plane");
    }
}

INSTANTIATE_TEST_SUITE_P(TwoMaterialsTwoSpeeds, HertzImpact,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::Values(0.1, 2.0)));

// Restitution-calibrated damping (LIGGGHTS/EDEM form). Reference: the requested e itself.
// Tolerance: 1% (the requirement).
class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, SphereSphereReboundRecoversRequestedRestitution)
{
    const double e = GetParam();
    for (const double speed : {0.1, 2.0}) {
        const auto measured = twoSphereImpact(test::particleMaterial(), 2e-3, speed, e);
        std::printf("sphere-sphere e %.1f, v %.1f m/s: restitution error %+.2e\n", e, speed, measured.speedRatio / e - 1.0);
        EXPECT_NEAR(measured.speedRatio / e, 1.0, 0.01) << "speed " << speed;
    }
}

TEST_P(Restitution, SphereWallReboundRecoversRequestedRestitution)
{
    const double e = GetParam();
    const auto measured = sphereWallImpact(test::particleMaterial(), 2e-3, 1.0, e, false);
    std::printf("sphere-plane e %.1f: restitution error %+.2e\n", e, measured.speedRatio / e - 1.0);
    EXPECT_NEAR(measured.speedRatio / e, 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(ThreeTargets, Restitution, ::testing::Values(0.3, 0.5, 0.9));

} // namespace
} // namespace softgrain::dem
