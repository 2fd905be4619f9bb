// gripperMesh end to end: runs the application on temporary cases and checks the mesh it wrote
// (read back with our own .msh reader, as the solver reads it).
// References: the exact volumes from the parameters (tolerance 1e-9 relative); a cube's scaled
// Jacobian of 1; closed surfaces (every edge shared by exactly two faces, traversed oppositely).
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "core/Dictionary.hpp"
#include "mesh/GripperGeometry.hpp"
#include "mesh/MeshChecks.hpp"
#include "mesh/MshReader.hpp"
#include "ScratchDirectory.hpp"

using namespace softgrain;

namespace {

struct ParameterSet {
    const char* label;
    const char* dict;
};

// Three parameter sets: the paper's finger, an asymmetric one, a single-chamber one.
const ParameterSet parameterSets[] = {
    {"paper", "elementSize 0.004;\n"},
    {"asymmetric", "a1 0.015; a2 0.025; t0 0.0025; t1 0.005; t2 0.0015; b 0.03; L 0.068; elementSize 0.003;\n"},
    {"singleChamber", "variant singleChamber; L 0.088; elementSize 0.004;\n"},
};

std::filesystem::path makeCase(const std::string& name, const std::string& dictText)
{
    const auto dir = softgrain::testSupport::scratchDirectory("gripperMesh_" + name);
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system" / "gripperMeshDict") << "FoamFile { object gripperMeshDict; }\n" << dictText;
    return dir;
}

int runGripperMesh(const std::filesystem::path& dir)
{
    const std::string command = std::string(GRIPPER_MESH_EXE) + " -case " + dir.string() + " > " + (dir / "log").string() + " 2>&1";
    return WEXITSTATUS(std::system(command.c_str()));
}

std::string readLog(const std::filesystem::path& dir)
{
    std::ifstream in(dir / "log");
    return {std::istreambuf_iterator<char>(in), {}};
}

class GripperMesh : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(GripperMesh, VolumesQualityAndClosedCavities)
{
    const auto dir = makeCase(GetParam().label, GetParam().dict);
    ASSERT_EQ(runGripperMesh(dir), 0) << readLog(dir);
    const auto m = mesh::readMsh(dir / "constant" / "membrane.msh");
    const auto dict = core::Dictionary::parse(std::string(GetParam().dict), "test");
    const auto geometry = mesh::GripperGeometry::read(dict);

    EXPECT_NEAR(mesh::meshVolume(m) / geometry.solidVolume(), 1.0, 1e-9);
    for (const auto& hex : m.hexes) ASSERT_GT(mesh::scaledJacobian(m.nodes, hex), 0.0);

    const auto cavities = geometry.cavities();
    EXPECT_EQ(m.faceGroups.count("chamber2"), cavities.size() == 2 ? 1u : 0u);
    for (std::size_t k = 0; k < cavities.size(); ++k) {
        const auto& faces = m.faceGroups.at("chamber" + std::to_string(k + 1)).faces;
        EXPECT_NEAR(-mesh::enclosedVolume(m.nodes, faces) / cavities[k].volume(), 1.0, 1e-9);
        const auto closure = mesh::checkClosure(faces);
        EXPECT_TRUE(closure.closedAndConsistent()) << closure.edgesNotShared << " open, " << closure.edgesSameDirection << " flipped";
    }
    // The whole boundary is closed too, and encloses the membrane volume.
    std::vector<mesh::Quad> boundary;
    for (const auto& [name, group] : m.faceGroups) boundary.insert(boundary.end(), group.faces.begin(), group.faces.end());
    EXPECT_TRUE(mesh::checkClosure(boundary).closedAndConsistent());
    EXPECT_NEAR(mesh::enclosedVolume(m.nodes, boundary) / geometry.solidVolume(), 1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(ThreeParameterSets, GripperMesh, ::testing::ValuesIn(parameterSets),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(GripperMeshRefinement, EachLevelMultipliesTheElementsByEight)
{
    std::size_t previous = 0;
    for (int level = 0; level <= 2; ++level) {
        const auto dir = makeCase("refine" + std::to_string(level), "L 0.048; elementSize 0.01; refinement " + std::to_string(level) + ";\n");
        ASSERT_EQ(runGripperMesh(dir), 0) << readLog(dir);
        const auto m = mesh::readMsh(dir / "constant" / "membrane.msh");
        if (previous > 0) {
            EXPECT_EQ(m.hexes.size(), 8 * previous) << "level " << level;
        }
        previous = m.hexes.size();
    }
}

TEST(GripperMeshRefinement, AtLeastTheWallCellsThroughEveryWall)
{
    const auto dict = core::Dictionary::parse("elementSize 0.01; wallCells 3;", "test");
    const auto g = mesh::GripperGeometry::read(dict);
    for (int n : g.cells(g.xBreaks())) EXPECT_GE(n, 3);
    EXPECT_EQ(g.cells(g.xBreaks())[0], 3);   // t0 = 2 mm with 10 mm elements: the minimum rules
}

struct BadInput {
    const char* label;
    const char* dict;
    const char* message;
};

const BadInput badInputs[] = {
    {"negativeWidth", "a1 -0.02;", "keyword 'a1': expected a positive number"},
    {"zeroLength", "L 0;", "keyword 'L': expected a positive number"},
    {"cavityNarrowerThanElement", "a2 0.001;", "narrower than elementSize"},
    {"oneWallCell", "wallCells 1;", "at least 2 cells through every wall"},
    {"unknownVariant", "variant tripleChamber;", "Valid choices: dualChamber, singleChamber"},
    {"typo", "elementSise 0.002;", "did you mean 'elementSize'"},
    {"capsLongerThanFinger", "L 0.007;", "must exceed 2 t1"},
};

class GripperMeshBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(GripperMeshBadInput, FailsWithAClearMessage)
{
    const auto dir = makeCase(std::string("bad_") + GetParam().label, std::string("\n") + GetParam().dict + "\n");
    EXPECT_EQ(runGripperMesh(dir), 1);
    const std::string log = readLog(dir);
    EXPECT_NE(log.find(GetParam().message), std::string::npos) << log;
    EXPECT_NE(log.find("gripperMeshDict:3"), std::string::npos) << log;
    EXPECT_FALSE(std::filesystem::exists(dir / "constant" / "membrane.msh"));
}

INSTANTIATE_TEST_SUITE_P(Table, GripperMeshBadInput, ::testing::ValuesIn(badInputs),
                         [](const auto& info) { return std::string(info.param.label); });

} // namespace
