// holdingForce's pull-test analysis (postProcessing::analysePull) on a record made by hand.
// Reference: a sphere released at 0.1 s, held (it moves 1 um), pulled down from 0.2 s; the
// membrane's force on it rises linearly to 3 N at 0.3 s as it moves 0.5 mm, then falls to 2 N
// (sliding friction) while it slips 10 mm more. The peak, its displacement, the drift and each
// finger's share are known exactly (tolerances: 1e-12 of the forces, 1e-15 m, the round-off of a
// difference of coordinates near 0.065 m).
#include <cmath>

#include <gtest/gtest.h>

#include "core/InputError.hpp"
#include "postProcessing/HoldingForce.hpp"

using namespace softgrain::postProcessing;

namespace {

ParsedTable pullRecord()
{
    ParsedTable t;
    for (const char* name : {"time", "centre_x", "centre_y", "centre_z", "force_x", "force_y", "force_z", "contacts", "sticking", "area", "normalForce",
                             "penetration", "finger1_force_x", "finger1_force_y", "finger1_force_z", "finger1_area", "finger1_normalForce",
                             "finger2_force_x", "finger2_force_y", "finger2_force_z", "finger2_area", "finger2_normalForce"})
        t.columns.push_back({name, "-"});
    // Force on the object along +z (resisting a pull along -z), split 40/60 between the fingers.
    const auto row = [&](double time, double z, double fz) {
        t.rows.push_back({time, 0, 0, z, 0.1, 0, fz, 20, 10, 2e-4, 4.0, 1e-5, 0.05, 0, 0.4 * fz, 1e-4, 1.6, -0.05, 0, 0.6 * fz, 1e-4, 2.4});
    };
    row(0.0, -0.065, 0.0);
    row(0.1, -0.065, 0.5);
    row(0.15, -0.065 - 1e-6, 0.5);
    row(0.2, -0.065 - 1e-6, 0.5);
    for (int k = 1; k <= 10; ++k) row(0.2 + 0.01 * k, -0.065 - 1e-6 - 5e-5 * k, 0.5 + 0.25 * k);   // to 3 N at 0.3 s, 0.5 mm
    for (int k = 1; k <= 10; ++k) row(0.3 + 0.01 * k, -0.0655 - 1e-6 - 1e-3 * k, 2.0);             // slips at 2 N
    return t;
}

} // namespace

TEST(HoldingForce, ThePeakOfTheResistingForceAndWhereTheObjectSlips)
{
    PullTest test;
    test.direction = {0, 0, -1};
    test.releaseTime = 0.1;
    test.pullStart = 0.2;
    test.heldTolerance = 2.2e-4;
    const HoldingResult r = analysePull(pullRecord(), "objectForce.dat", test);
    EXPECT_NEAR(r.holdingForce, 3.0, 3e-12);
    EXPECT_NEAR(r.peakTime, 0.3, 1e-15);
    EXPECT_NEAR(r.slipDisplacement, 5e-4, 5e-16);
    EXPECT_NEAR(r.driftBeforePull, 1e-6, 1e-15);
    EXPECT_TRUE(r.heldBeforePull);
    EXPECT_NEAR(r.lastDisplacement, 5e-4 + 1e-2, 1e-15);
    ASSERT_EQ(r.gripAtPeak.size(), 2u);
    EXPECT_NEAR(r.gripAtPeak[0].resistingForce, 1.2, 1e-12);
    EXPECT_NEAR(r.gripAtPeak[1].resistingForce, 1.8, 1e-12);
    EXPECT_NEAR(r.gripAtPull[1].normalForce, 2.4, 1e-15);
    EXPECT_NEAR(r.contactAreaAtPull, 2e-4, 1e-18);
    EXPECT_EQ(r.curve.size(), 21u);   // from the pull's start on
    // Moving more than the tolerance along the pull before it: not held; against it: held.
    test.heldTolerance = 5e-7;
    EXPECT_FALSE(analysePull(pullRecord(), "objectForce.dat", test).heldBeforePull);
    test.direction = {0, 0, 1};
    const HoldingResult against = analysePull(pullRecord(), "objectForce.dat", test);
    EXPECT_TRUE(against.heldBeforePull);
    EXPECT_NEAR(against.driftBeforePull, -1e-6, 1e-15);
    EXPECT_NEAR(against.moveBeforePull, 1e-6, 1e-15);
}

TEST(HoldingForce, ARecordEndingBeforeThePullIsAnErrorNamingTheFile)
{
    PullTest test;
    test.pullStart = 1.0;
    try {
        (void)analysePull(pullRecord(), "case/postProcessing/demFemSolver/0/objectForce.dat", test);
        FAIL() << "expected an error";
    } catch (const softgrain::core::InputError& e) {
        const std::string text = e.what();
        EXPECT_NE(text.find("objectForce.dat"), std::string::npos) << text;
        EXPECT_NE(text.find("before the pull"), std::string::npos) << text;
    }
}
