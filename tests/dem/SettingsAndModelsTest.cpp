// Model selection by name, time-step checks, radius growth.
#include "DemTestScenes.hpp"

#include "dem/RadiusGrowth.hpp"
#include "dem/TimeStep.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <string>

namespace softgrain::dem {
namespace {

std::string errorOf(const auto& action)
{
    try {
        action();
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

TEST(ContactModelTable, UnknownNameListsValidNamesSorted)
{
    ContactModelSelection selection;
    selection.damping = "tsuji";
    const std::string message = errorOf([&] { (void)makeContactModel(selection, {{"restitution", 0.5}}); });
    EXPECT_NE(message.find("unknown damping contact model 'tsuji'"), std::string::npos) << message;
    EXPECT_NE(message.find("valid names: restitution viscousReducedMass"), std::string::npos) << message;
}

TEST(ContactModelTable, MissingCoefficientIsNamed)
{
    const std::string message = errorOf([] { (void)makeContactModel({}, {{"restitution", 0.5}}); });
    EXPECT_NE(message.find("'friction' is required"), std::string::npos) << message;
}

TEST(ContactModelTable, EveryRegisteredSubModelBuilds)
{
    const ModelCoefficients all{{"restitution", 0.5}, {"friction", 0.5}, {"rollingFriction", 0.01},
                                {"normalDampingRate", 10.0}, {"tangentialDampingRate", 5.0}};
    for (const auto& d : dampingModels())
        for (const auto& t : tangentialModels())
            for (const auto& r : rollingModels()) {
                ContactModelSelection s{"hertz", d.name, t.name, r.name};
                EXPECT_NO_THROW((void)makeContactModel(s, all)) << describe(s);
            }
}

// Reference: beta = ln e / sqrt(ln^2 e + pi^2) (LIGGGHTS/EDEM); e = 1 gives no damping.
TEST(ContactModelTable, RestitutionDampingCoefficient)
{
    const auto d = RestitutionDamping::fromRestitution(0.5);
    EXPECT_NEAR(d.beta, std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + std::numbers::pi * std::numbers::pi),
                1e-15);
    EXPECT_EQ(RestitutionDamping::fromRestitution(1.0).coefficient(1e6, 1e-3), 0.0);
    EXPECT_THROW((void)RestitutionDamping::fromRestitution(0.0), std::invalid_argument);
    EXPECT_THROW((void)RestitutionDamping::fromRestitution(1.2), std::invalid_argument);
}

// Reference: the Rayleigh step pi r sqrt(rho/G) / (0.1631 nu + 0.8766) for the paper's particles
// (rho 1180, E 2.91 GPa, nu 0.38) of 2 mm radius: 7.08e-6 s (hand calculation, 3 digits).
TEST(TimeStep, RayleighEstimateAndCheck)
{
    const MaterialTable materials{test::particleMaterial()};
    ParticleData p;
    p.addSphere({}, 2e-3, 0, materials);
    const double rayleigh = rayleighTimeStep(p, materials);
    EXPECT_NEAR(rayleigh, 7.08e-6, 0.01e-6);
    const double speed = 1.0;
    EXPECT_FALSE(checkTimeStep(1e-6, p, materials, speed).warning.has_value());
    const auto warned = checkTimeStep(0.4 * rayleigh, p, materials, speed);
    ASSERT_TRUE(warned.warning.has_value());
    EXPECT_NE(warned.warning->find("Rayleigh"), std::string::npos);
    EXPECT_THROW((void)checkTimeStep(1.5 * rayleigh, p, materials, speed), std::invalid_argument);
    // A fast impact shortens the contact (t_c ~ v^(-1/5)): a step below 0.2 of Rayleigh is warned
    // about at 1000 m/s (t_c = 7.6e-6 s) and refused at 1e5 m/s (t_c = 3.0e-6 s).
    const auto fast = checkTimeStep(0.15 * rayleigh, p, materials, 1000.0);
    ASSERT_TRUE(fast.warning.has_value());
    EXPECT_GT(fast.contactFraction, 1.0 / 20.0);
    EXPECT_THROW((void)checkTimeStep(0.15 * rayleigh, p, materials, 1e5), std::invalid_argument);
}

// Reference: the law eps_e = alpha (T1 - T0) tau (model.md), alpha = 0.01 /K, T1 - T0 = 30 K:
// at tau = 0.5 the radius is 1.15 r0; mass constant, I = 2/5 m r^2.
TEST(RadiusGrowth, LinearLawKeepsMassAndGrowsOnlyTheChosenChamber)
{
    const MaterialTable materials{test::particleMaterial()};
    ParticleData p;
    p.addSphere({}, 1e-3, 0, materials, 1);
    p.addSphere({0.01, 0.0, 0.0}, 1e-3, 0, materials, 2);
    const double mass = p.mass[0];
    RadiusGrowthSettings settings;
    settings.chamber = 1;
    settings.startTime = 0.0;
    settings.endTime = 2.0;
    const RadiusGrowth growth(settings, p);
    growth.apply(p, 1.0);
    EXPECT_NEAR(p.radius[0], 1.15e-3, 1e-15);
    EXPECT_EQ(p.radius[1], 1e-3);
    EXPECT_EQ(p.mass[0], mass);
    EXPECT_NEAR(p.inertia[0], 0.4 * mass * 1.15e-3 * 1.15e-3, 1e-25);
    growth.apply(p, 5.0); // past the end: tau stays 1
    EXPECT_NEAR(p.radius[0], 1.3e-3, 1e-15);
    settings.law = "cubic";
    EXPECT_THROW(RadiusGrowth(settings, p), std::invalid_argument);
}

// Every ramp law a case dictionary accepts (core's one table, which the actuation's check reads)
// drives the radius growth: expansion with `law step;` once passed the check and then failed here
// with a bare exception. Each law reaches the full strain at the end and none before the start.
TEST(RadiusGrowth, EveryRampLawOfTheTableDrivesTheGrowth)
{
    const MaterialTable materials{test::particleMaterial()};
    ParticleData p;
    p.addSphere({}, 1e-3, 0, materials, 1);
    RadiusGrowthSettings settings;
    settings.chamber = 1;
    settings.startTime = 1.0;
    settings.endTime = 3.0;
    ASSERT_EQ(core::rampLaws().size(), 3u);
    for (const auto& law : core::rampLaws()) {
        settings.law = std::string(law.name);
        const RadiusGrowth growth(settings, p);
        EXPECT_EQ(growth.strain(0.5), 0.0) << law.name;
        EXPECT_EQ(growth.strain(1.0), 0.0) << law.name;
        EXPECT_NEAR(growth.strain(3.0), 0.3, 1e-15) << law.name;
        EXPECT_NEAR(growth.strain(2.0), 0.3 * law.shape(0.5), 1e-15) << law.name;
    }
    settings.law = "step";
    EXPECT_NEAR(RadiusGrowth(settings, p).strain(1.001), 0.3, 1e-15);   // at once after the start
}

// Growing spheres in a simulation: two touching spheres push apart as they swell, and the
// neighbour list notices growth (rebuild) without being told.
TEST(RadiusGrowth, GrowingNeighboursRepelEachOther)
{
    const MaterialTable materials{test::particleMaterial()};
    ParticleData p;
    p.addSphere({0.0, 0.0, 0.0}, 1e-3, 0, materials, 1);
    p.addSphere({2.0e-3, 0.0, 0.0}, 1e-3, 0, materials, 1);
    // The skin (2 um) is below the growth (3 um): the list must be rebuilt on growth alone.
    DemSimulation sim(p, materials, test::hertzMindlin(0.3, 0.5), {1e-7, 2e-6, {}});
    RadiusGrowthSettings settings;
    settings.chamber = 1;
    settings.endTime = 1e-3;
    settings.expansionCoefficient = 1e-4; // 0.3 % growth over 1 ms
    sim.setRadiusGrowth(RadiusGrowth(settings, sim.particles()));
    sim.run(10000);
    EXPECT_GT(sim.particles().x[1] - sim.particles().x[0], 2.0e-3 * 1.002);
    EXPECT_GT(sim.neighbourList().buildCount(), 1u);
}

} // namespace
} // namespace softgrain::dem
