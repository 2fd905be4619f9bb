// constant/objectProperties (coupling::readObject): an object read as written, and every wrong
// entry an InputError at its file, line and keyword with what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coupling/ObjectInput.hpp"
#include "core/InputError.hpp"

using namespace softgrain;

namespace {

core::Dictionary parse(const std::string& text) { return core::Dictionary::parse(text, "constant/objectProperties"); }

const std::string kContact = "contact { stiffness 1e10; friction 0.4; dampingRatio 0.5; maxPenetration 0.001; }\n";

// The error's text for a file whose readObject must fail.
std::string errorOf(const std::string& text)
{
    try {
        (void)coupling::readObject(parse(text), Eigen::Vector3d::Zero(), core::Messages::quiet());
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(ObjectInput, ASphereOfGivenDensityAndACylinderOfGivenMassMovedAtAVelocity)
{
    const Eigen::Vector3d controlGravity(0, 0, -9.81);
    const auto sphere = coupling::readObject(parse("shape sphere;\nsphere { radius 0.01; }\ndensity 1000;\ncentre (0 0 -0.1);\n" + kContact),
                                             controlGravity, core::Messages::quiet());
    EXPECT_NEAR(sphere.object.mass, 1000 * 4.0 / 3.0 * M_PI * 1e-6, 1e-15);
    EXPECT_EQ(sphere.object.motion, fem::ObjectMotion::free);
    EXPECT_DOUBLE_EQ(sphere.object.state.centre.z(), -0.1);
    EXPECT_DOUBLE_EQ(sphere.contact.normalStiffness, 1e10);
    EXPECT_DOUBLE_EQ(sphere.contact.friction, 0.4);
    // Free, released at once, weighed by controlDict's gravity, no pull.
    EXPECT_DOUBLE_EQ(sphere.object.releaseTime, 0.0);
    EXPECT_DOUBLE_EQ(sphere.object.appliedLoad(0.0).z(), sphere.object.mass * -9.81);
    // Held until its release, then its own gravity and a pull ramped from 0.3 s over 0.2 s.
    const auto pulled = coupling::readObject(parse("shape sphere;\nsphere { radius 0.01; }\ndensity 1000;\ncentre (0 0 -0.1);\nreleaseTime 0.2;\n"
                                                   "gravity (0 0 -1);\npull { force (0 0 -2); startTime 0.3; rampTime 0.2; }\n" + kContact),
                                             controlGravity, core::Messages::quiet());
    EXPECT_EQ(pulled.object.appliedLoad(0.1), Eigen::Vector3d::Zero());
    EXPECT_NEAR(pulled.object.appliedLoad(0.25).z(), -pulled.object.mass, 1e-15);
    EXPECT_NEAR(pulled.object.appliedLoad(0.4).z(), -pulled.object.mass - 1.0, 1e-12);
    EXPECT_NEAR(pulled.object.appliedLoad(0.6).z(), -pulled.object.mass - 2.0, 1e-12);
    const auto cylinder = coupling::readObject(
        parse("shape cylinder;\ncylinder { radius 0.01; length 0.05; }\nmass 0.2;\ncentre (0 0 0);\norientation (1.5707963267948966 0 0);\n"
              "motion prescribed;\nprescribed { velocity (0 0 -0.01); }\n" + kContact),
        controlGravity, core::Messages::quiet());
    EXPECT_NEAR(cylinder.object.mass, 0.2, 1e-15);
    EXPECT_EQ(cylinder.object.motion, fem::ObjectMotion::prescribed);
    EXPECT_DOUBLE_EQ(cylinder.object.state.velocity.z(), -0.01);
    // Turned a quarter about x: the cylinder's axis (its z) lies along the world's -y.
    EXPECT_NEAR((cylinder.object.state.rotation * Eigen::Vector3d::UnitZ()).y(), -1.0, 1e-15);
    // A path: at rest until 0.1 s, the velocity reached linearly over 0.02 s.
    const auto later = coupling::readObject(parse("shape sphere;\nsphere { radius 0.01; }\nmass 0.1;\ncentre (0 0 0);\nmotion prescribed;\n"
                                                  "prescribed { velocity (0 0 -0.01); startTime 0.1; rampTime 0.02; }\n" + kContact),
                                            controlGravity, core::Messages::quiet());
    EXPECT_EQ(later.object.state.velocity, Eigen::Vector3d::Zero());
    EXPECT_NEAR(later.object.prescribed.at(0.11).z(), -0.005, 1e-15);
    EXPECT_DOUBLE_EQ(later.object.prescribed.at(0.5).z(), -0.01);
}

TEST(ObjectInput, AWrongEntryIsAnErrorAtItsLineWithTheValidChoices)
{
    const std::string unknownShape = errorOf("shape cube;\ndensity 1000;\ncentre (0 0 0);\n" + kContact);
    EXPECT_NE(unknownShape.find("constant/objectProperties:1"), std::string::npos) << unknownShape;
    EXPECT_NE(unknownShape.find("box, cylinder, sphere"), std::string::npos) << unknownShape;
    const std::string both = errorOf("shape sphere;\nsphere { radius 0.01; }\ndensity 1000;\nmass 1;\ncentre (0 0 0);\n" + kContact);
    EXPECT_NE(both.find("not both or neither"), std::string::npos) << both;
    const std::string flatBox = errorOf("shape box;\nbox { size (0.01 0 0.01); }\ndensity 1000;\ncentre (0 0 0);\n" + kContact);
    EXPECT_NE(flatBox.find("constant/objectProperties:2"), std::string::npos) << flatBox;
    EXPECT_NE(flatBox.find("three positive lengths"), std::string::npos) << flatBox;
    const std::string noStiffness = errorOf("shape sphere;\nsphere { radius 0.01; }\ndensity 1000;\ncentre (0 0 0);\ncontact { friction 0.4; maxPenetration 0.001; }\n");
    EXPECT_NE(noStiffness.find("stiffness"), std::string::npos) << noStiffness;
    const std::string releasedPath = errorOf("shape sphere;\nsphere { radius 0.01; }\ndensity 1000;\ncentre (0 0 0);\nmotion prescribed;\n"
                                             "prescribed { velocity (0 0 -1); }\nreleaseTime 0.1;\n" + kContact);
    EXPECT_NE(releasedPath.find("constant/objectProperties:7"), std::string::npos) << releasedPath;
    EXPECT_NE(releasedPath.find("only with motion free"), std::string::npos) << releasedPath;
}
