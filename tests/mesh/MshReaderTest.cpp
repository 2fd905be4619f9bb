// The .msh reader on broken files: every one fails with the file and line, never a crash.
#include <fstream>

#include <gtest/gtest.h>

#include "core/InputError.hpp"
#include "mesh/BoxMesh.hpp"
#include "mesh/MeshChecks.hpp"
#include "mesh/MshReader.hpp"
#include "ScratchDirectory.hpp"

using namespace softgrain;

namespace {

const char* validMsh = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
2
2 1 "tip"
3 2 "membrane"
$EndPhysicalNames
$Entities
0 0 1 1
1 0 0 0 1 1 0 1 1 0
1 0 0 0 1 1 1 1 2 0
$EndEntities
$Nodes
1 8 1 8
3 1 0 8
1
2
3
4
5
6
7
8
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
$EndNodes
$Elements
2 2 1 2
2 1 3 1
1 1 2 3 4
3 1 5 1
2 1 2 3 4 5 6 7 8
$EndElements
)";

std::filesystem::path writeFile(const std::string& name, const std::string& text)
{
    const auto file = softgrain::testSupport::scratchDirectory("msh") / name;
    std::ofstream(file) << text;
    return file;
}

TEST(MshReader, ReadsAUnitCubeAndOrientsItsFace)
{
    const auto m = mesh::readMsh(writeFile("cube.msh", validMsh));
    ASSERT_EQ(m.nodes.size(), 8u);
    ASSERT_EQ(m.hexes.size(), 1u);
    EXPECT_NEAR(mesh::hexVolume(m.nodes, m.hexes[0]), 1.0, 1e-14);
    const auto& tip = m.faceGroups.at("tip").faces;
    ASSERT_EQ(tip.size(), 1u);
    // Out of the material: the z = 0 face's normal points along -z, so its flux of x/3 is 0 and
    // the orientation shows in the order: 0 -> 3 -> 2 -> 1.
    EXPECT_EQ(tip[0], (mesh::Quad{0, 3, 2, 1}));
}

struct Broken {
    const char* label;
    std::string text;
    int line;
    const char* message;
};

TEST(MshReader, BrokenFilesFailAtTheirLine)
{
    const std::string valid = validMsh;
    const std::vector<Broken> cases = {
        {"truncatedInNodes", valid.substr(0, valid.find("0 0 1\n1 0 1")), 28, "unexpected end of file"},
        {"badCoordinate", std::string(valid).replace(valid.find("1 1 1\n0 1 1"), 5, "1 x 1"), 31, "expected y"},
        {"version2", std::string(valid).replace(valid.find("4.1 0 8"), 7, "2.2 0 8"), 2, "not supported"},
        {"binary", std::string(valid).replace(valid.find("4.1 0 8"), 7, "4.1 1 8"), 2, "binary"},
        {"tetrahedra", std::string(valid).replace(valid.find("3 1 5 1"), 7, "3 1 4 1"), 39, "element type 4 is not supported"},
    };
    for (const auto& c : cases) {
        try {
            mesh::readMsh(writeFile(std::string(c.label) + ".msh", c.text));
            ADD_FAILURE() << c.label << ": no error";
        } catch (const core::InputError& e) {
            EXPECT_EQ(e.where().line, c.line) << c.label << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.label << ": " << e.what();
        }
    }
    EXPECT_THROW(mesh::readMsh("/nonexistent/membrane.msh"), core::InputError);
    EXPECT_THROW(mesh::readMsh(writeFile("empty.msh", "")), core::InputError);
}

TEST(MshReader, MissingPhysicalGroupIsNamed)
{
    const auto m = mesh::readMsh(writeFile("cube2.msh", validMsh));
    try {
        mesh::requireFaceGroups(m, "cube2.msh", {"tip", "chamber1"});
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no physical group 'chamber1' (it has: tip)"), std::string::npos) << e.what();
    }
}

TEST(MeshChecks, BoxMeshIsExactAndClosed)
{
    const auto m = mesh::boxMesh({0, 0, 0}, {2, 1, 0.5}, {4, 3, 2});
    EXPECT_NEAR(mesh::meshVolume(m), 1.0, 1e-14);
    std::vector<mesh::Quad> all;
    for (const auto& [n, g] : m.faceGroups) all.insert(all.end(), g.faces.begin(), g.faces.end());
    EXPECT_TRUE(mesh::checkClosure(all).closedAndConsistent());
    EXPECT_NEAR(mesh::enclosedVolume(m.nodes, all), 1.0, 1e-14);
    // One face missing: open. One face flipped: inconsistent.
    auto open = all;
    open.pop_back();
    EXPECT_GT(mesh::checkClosure(open).edgesNotShared, 0u);
    auto flipped = all;
    std::swap(flipped[0][1], flipped[0][3]);
    EXPECT_GT(mesh::checkClosure(flipped).edgesSameDirection, 0u);
}

} // namespace
