// gripperMesh's gripper of 2, 3 and 4 fingers (gripperMeshDict gripper { fingers; palmRadius; }),
// and mesh::nodeParts, which tells the fingers apart.
// References: N times the single finger's exact volumes (tolerance 1e-9 relative, as the single
// finger's test); every finger's cavities closed; the fingers separate parts, each placed as
// GripperGeometry::place says: its chamber 1 nearer the axis than its chamber 2, its inner face
// at palmRadius (1e-12 m), the fingers evenly turned about the axis.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "ScratchDirectory.hpp"
#include "core/Dictionary.hpp"
#include "mesh/GripperGeometry.hpp"
#include "mesh/MeshChecks.hpp"
#include "mesh/MeshParts.hpp"
#include "mesh/MshReader.hpp"

using namespace softgrain;

namespace {

std::string gripperDict(int fingers) { return "elementSize 0.004; L 0.048;\ngripper { fingers " + std::to_string(fingers) + "; palmRadius 0.03; }\n"; }

mesh::HexMesh meshGripper(int fingers)
{
    const auto dir = testSupport::scratchDirectory("gripperLayout_" + std::to_string(fingers));
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system" / "gripperMeshDict") << "FoamFile { object gripperMeshDict; }\n" << gripperDict(fingers);
    const std::string command = std::string(GRIPPER_MESH_EXE) + " -case " + dir.string() + " > " + (dir / "log").string() + " 2>&1";
    EXPECT_EQ(WEXITSTATUS(std::system(command.c_str())), 0);
    return mesh::readMsh(dir / "constant" / "membrane.msh");
}

Eigen::Vector3d centroid(const mesh::HexMesh& m, const std::vector<mesh::Quad>& faces)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& q : faces)
        for (const auto n : q) sum += m.nodes[static_cast<std::size_t>(n)];
    return sum / (4.0 * static_cast<double>(faces.size()));
}

} // namespace

class GripperLayout : public ::testing::TestWithParam<int> {};

TEST_P(GripperLayout, FingersAreSeparateClosedAndFaceTheAxis)
{
    const int fingers = GetParam();
    const auto m = meshGripper(fingers);
    const auto geometry = mesh::GripperGeometry::read(core::Dictionary::parse(gripperDict(fingers), "test"));
    EXPECT_NEAR(mesh::meshVolume(m) / (fingers * geometry.solidVolume()), 1.0, 1e-9);
    for (const auto& hex : m.hexes) ASSERT_GT(mesh::scaledJacobian(m.nodes, hex), 0.0);

    const auto part = mesh::nodeParts(m);
    EXPECT_EQ(*std::max_element(part.begin(), part.end()), fingers - 1);
    // Each chamber group holds one closed cavity per finger.
    std::map<int, Eigen::Vector3d> chamberCentre[2];
    for (int k = 0; k < 2; ++k) {
        std::map<int, std::vector<mesh::Quad>> byPart;
        for (const auto& q : m.faceGroups.at("chamber" + std::to_string(k + 1)).faces) byPart[part[static_cast<std::size_t>(q[0])]].push_back(q);
        ASSERT_EQ(byPart.size(), static_cast<std::size_t>(fingers));
        for (const auto& [p, faces] : byPart) {
            EXPECT_TRUE(mesh::checkClosure(faces).closedAndConsistent()) << "finger " << p << " chamber" << k + 1;
            EXPECT_NEAR(-mesh::enclosedVolume(m.nodes, faces) / geometry.cavities()[static_cast<std::size_t>(k)].volume(), 1.0, 1e-9);
            chamberCentre[k][p] = centroid(m, faces);
        }
    }
    // Chamber 1 towards the axis, the fingers turned by 2 pi / N from each other.
    std::vector<double> angles;
    for (int p = 0; p < fingers; ++p) {
        const Eigen::Vector3d c1 = chamberCentre[0][p], c2 = chamberCentre[1][p];
        EXPECT_LT(c1.head<2>().norm(), c2.head<2>().norm()) << "finger " << p;
        angles.push_back(std::atan2(c1.y(), c1.x()));
    }
    std::sort(angles.begin(), angles.end());
    for (std::size_t k = 1; k < angles.size(); ++k) EXPECT_NEAR(angles[k] - angles[k - 1], 2 * std::numbers::pi / fingers, 1e-9);
    // The inner faces (x = 0 of each finger's frame) at palmRadius from the axis.
    for (int finger = 0; finger < fingers; ++finger) {
        const Eigen::Vector3d inner = geometry.place(finger, {0, 0.5 * geometry.b, -0.01});
        EXPECT_NEAR(inner.head<2>().norm(), 0.03, 1e-12);
        EXPECT_NEAR((geometry.local(finger, inner) - Eigen::Vector3d(0, 0.5 * geometry.b, -0.01)).norm(), 0.0, 1e-15);
    }
}

INSTANTIATE_TEST_SUITE_P(TwoThreeFour, GripperLayout, ::testing::Values(2, 3, 4), [](const auto& info) { return std::to_string(info.param) + "Fingers"; });

TEST(GripperLayout, OverlappingFingersAreRefusedAtTheirLine)
{
    // Four fingers of depth 40 mm about an axis 10 mm from their inner faces cross at the palm.
    const auto dict = core::Dictionary::parse("b 0.04;\ngripper\n{\n    fingers 4;\n    palmRadius 0.01;\n}\n", "system/gripperMeshDict");
    try {
        (void)mesh::GripperGeometry::read(dict);
        FAIL() << "expected an error";
    } catch (const core::InputError& e) {
        const std::string text = e.what();
        EXPECT_NE(text.find("system/gripperMeshDict:5"), std::string::npos) << text;
        EXPECT_NE(text.find("overlap"), std::string::npos) << text;
    }
    const auto five = core::Dictionary::parse("gripper { fingers 5; palmRadius 0.05; }\n", "system/gripperMeshDict");
    EXPECT_THROW((void)mesh::GripperGeometry::read(five), core::InputError);
}

TEST(MeshParts, NodesJoinedThroughHexahedraAreOnePart)
{
    // Two cubes sharing no node, and a lone node: three parts, numbered by their lowest node.
    mesh::HexMesh m;
    for (int cube = 0; cube < 2; ++cube)
        for (int k = 0; k < 8; ++k) m.nodes.push_back({(k & 1) + 3.0 * cube, (k >> 1) & 1, (k >> 2) & 1});
    m.nodes.push_back({9, 9, 9});
    m.hexes.push_back({8, 9, 11, 10, 12, 13, 15, 14});
    m.hexes.push_back({0, 1, 3, 2, 4, 5, 7, 6});
    const auto part = mesh::nodeParts(m);
    for (int k = 0; k < 8; ++k) {
        EXPECT_EQ(part[static_cast<std::size_t>(k)], 0);
        EXPECT_EQ(part[static_cast<std::size_t>(k + 8)], 1);
    }
    EXPECT_EQ(part[16], 2);
    const std::vector<std::int32_t> nodes{9, 0, 16, 3};
    const auto split = mesh::splitByPart(nodes, part);
    ASSERT_EQ(split.size(), 3u);
    EXPECT_EQ(split[0], (std::vector<std::int32_t>{0, 3}));
    EXPECT_EQ(split[1], (std::vector<std::int32_t>{9}));
    EXPECT_EQ(split[2], (std::vector<std::int32_t>{16}));
}
