// The membrane's self-contact detection in the coupled solver: the default finger (gripperMesh,
// 108 mm, 2 mm elements) is never flagged straight, shrunk or bent, and the check costs a fraction
// of a FEM step; a membrane forced through itself stops the run with a message that says where,
// how deep and what it means; the gap is the case's failure/minSelfContactGapFraction.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>
#include <omp.h>

#include "SoftMembraneSettings.hpp"
#include "core/Case.hpp"
#include "core/InputError.hpp"
#include "coupling/CaseSettings.hpp"
#include "coupling/CoupledSolver.hpp"
#include "fem/SurfaceSelfContact.hpp"
#include "mesh/BoxMesh.hpp"
#include "mesh/MshReader.hpp"
#include "ScratchDirectory.hpp"

using namespace softgrain;

namespace {

using Vector = Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

std::filesystem::path freshDirectory(const std::string& name)
{
    const auto dir = softgrain::testSupport::scratchDirectory("selfContact_" + name);
    std::filesystem::create_directories(dir / "system");
    return dir;
}

mesh::HexMesh gripperMesh(const std::string& name, const std::string& dictText)
{
    const auto dir = freshDirectory(name);
    std::ofstream(dir / "system" / "gripperMeshDict") << "FoamFile { object gripperMeshDict; }\n" << dictText;
    const std::string command = std::string(GRIPPER_MESH_EXE) + " -case " + dir.string() + " > " + (dir / "log").string() + " 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("gripperMesh failed in " + dir.string());
    return mesh::readMsh(dir / "constant" / "membrane.msh");
}

fem::NodalVectors placed(const mesh::NodeCoordinates& nodes, const std::function<Vector(const Vector&)>& map)
{
    fem::NodalVectors x(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        const Vector p = map(nodes[n]);
        x.x[n] = p.x(), x.y[n] = p.y(), x.z[n] = p.z();
    }
    return x;
}

// The best of several runs of f, in wall-clock and in CPU seconds (of every thread: robust on a
// shared machine, where wall-clock time depends on what else runs).
struct Seconds {
    double wall = 1e300, cpu = 1e300;
};
template <class F>
Seconds best(int repeats, F&& f)
{
    const auto cpuNow = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
    };
    Seconds s;
    for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = cpuNow();
        f();
        s.cpu = std::min(s.cpu, cpuNow() - cpuStart);
        s.wall = std::min(s.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return s;
}

// The default finger: x the bending direction (46 mm), y the depth (40 mm), z its axis from the
// fixed end at 0 to the tip at -108 mm; 2 mm walls in two cells, 12,888 hexahedra.
TEST(SelfContact, DefaultFingerIsClearStraightShrunkAndBentAndTheCheckIsCheap)
{
    const auto mesh = gripperMesh("finger", "L 0.108; elementSize 0.002;\n");
    const fem::SurfaceSelfContact detector(mesh);
    std::printf("default finger: %zu nodes, %zu hexahedra, %zu boundary faces, element size %.3g mm, gap %.3g mm, neighbours within %.3g mm\n",
                mesh.nodes.size(), mesh.hexes.size(), detector.faces().size(), 1e3 * detector.elementSize(), 1e3 * detector.gap(),
                1e3 * detector.exclusionRadius());
    EXPECT_NEAR(detector.elementSize(), 0.002, 1e-4);

    const auto describe = [](const std::optional<fem::SelfContactEvent>& e) {
        if (!e) return std::string();
        char text[200];
        std::snprintf(text, sizeof text, "%s %.3g mm: node %d (mesh z %.4g mm), face %zu (mesh z %.4g mm)", e->crossing ? "crossing" : "gap", 1e3 * e->distance,
                      e->node, 1e3 * e->nodeReference.z(), e->face, 1e3 * e->faceReferenceCentre.z());
        return std::string(text);
    };
    const Vector centre(0.023, 0.020, -0.054);
    const auto identity = [](const Vector& p) { return p; };
    const auto straight = detector.check(placed(mesh.nodes, identity));
    EXPECT_FALSE(straight) << describe(straight);
    for (const double scale : {0.7, 0.5}) {
        const auto shrunk = detector.check(placed(mesh.nodes, [&](const Vector& p) { return Vector(centre + scale * (p - centre)); }));
        EXPECT_FALSE(shrunk) << "scale " << scale << ": " << describe(shrunk);
    }
    // Bent in x about the y axis, the septum's middle on an arc: 120 and 180 deg at the tip (the
    // tightest the 46 mm section allows before its concave side would invert is 270 deg).
    for (const double degrees : {120.0, 180.0}) {
        const double radius = 0.108 / (degrees * kPi / 180);
        const auto bent = detector.check(placed(mesh.nodes, [&](const Vector& p) {
            const double angle = -p.z() / radius, r = radius - (p.x() - centre.x());
            return Vector(centre.x() + radius - r * std::cos(angle), p.y(), -r * std::sin(angle));
        }));
        EXPECT_FALSE(bent) << degrees << " deg: " << describe(bent);
    }

    // One check against one FEM step of the same mesh (one-point elements with hourglass
    // control, the default), on 1 thread and on all: the best of several, on a shared machine.
    fem::ExplicitSolver fem(mesh, fem::NeoHookean::fromShearAndPoisson(48100, 0.48), fem::SolverOptions{});
    fem.fixNodes(mesh.nodesOf("fixed"));
    std::vector<std::int32_t> all(mesh.hexes.size());
    for (std::size_t e = 0; e < all.size(); ++e) all[e] = static_cast<std::int32_t>(e);
    fem.addEigenstrain(all, fem::EigenstrainHistory{fem::rampLawByName("linear"), -0.3, 0.0, 1.0});
    const double dt = fem.stableTimeStep();
    const int threads = omp_get_max_threads();
    for (const int t : {1, threads}) {
        omp_set_num_threads(t);
        for (int s = 0; s < 5; ++s) fem.step(dt);
        const Seconds step = best(10, [&] { fem.step(dt); });
        const auto& x = fem.positions();
        const Seconds check = best(10, [&] { EXPECT_FALSE(detector.check(x)); });
        std::printf("%d thread(s): one self-contact check %.3g ms (CPU %.3g ms), one FEM step %.3g ms (CPU %.3g ms): %.2g of a step in CPU time; "
                    "demFemSolver checks every 200 steps\n",
                    t, 1e3 * check.wall, 1e3 * check.cpu, 1e3 * step.wall, 1e3 * step.cpu, check.cpu / step.cpu);
        if (t == threads) break;
    }
    omp_set_num_threads(threads);
}

// The strip of tests/fem/SurfaceSelfContactTest (2 mm thick in 2 cells, 10 mm wide) as a
// coupled solver's membrane, without particles: its xmin end fixed, its zmax skin the particles'
// (unused) wall.
coupling::CaseSettings stripSettings(double gapFraction)
{
    auto s = coupledTests::softMembraneSettings();
    s.boundary = {"xmin", "", {"zmax"}};
    s.control.limits.minSelfContactGapFraction = gapFraction;
    return s;
}

// A strip along a centre line in the x-z plane: straight for `a`, an arc of `radius` turning
// towards +z by `angle`, then straight on; the reference point (s, y, n) goes to
// C(s) + y e_y + n N(s).
Vector laid(const Vector& p, double a, double radius, double angle)
{
    const double s = p.x();
    double theta = 0;
    Vector c;
    if (s <= a) c = {s, 0, 0};
    else if (s <= a + radius * angle) {
        theta = (s - a) / radius;
        c = {a + radius * std::sin(theta), 0, radius * (1 - std::cos(theta))};
    } else {
        theta = angle;
        const Vector end(a + radius * std::sin(angle), 0, radius * (1 - std::cos(angle)));
        c = end + (s - a - radius * angle) * Vector(std::cos(angle), 0, std::sin(angle));
    }
    return c + Vector(0, p.y(), 0) + p.z() * Vector(-std::sin(theta), 0, std::cos(theta));
}

// Puts the membrane at the given positions, as a restart would.
void force(coupling::CoupledSolver& solver, const std::function<Vector(const Vector&)>& map)
{
    auto state = solver.fem().saveState();
    state.position = placed(solver.mesh().nodes, map);
    solver.fem().restoreState(state);
}

std::optional<std::string> healthFailure(const coupling::CoupledSolver& solver)
{
    try {
        solver.checkHealth(solver.diagnostics());
    } catch (const coupling::SimulationFailure& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

// (4) Folded through itself (20 mm straight, three quarters of a turn of 6 mm radius, 9 mm down
// through the first piece), the coupled solver's health check stops the run: the message says
// it passed through itself, names the node and the face, now and in the mesh, with z, the depth
// and what to do. Straight, after a coupling cycle, it passes.
TEST(SelfContact, CoupledSolverStopsWhenTheMembranePassesThroughItself)
{
    const double a = 0.020, radius = 0.006, angle = 1.5 * kPi, tail = 0.009, length = a + radius * angle + tail;
    const auto strip = mesh::boxMesh({0, 0, -0.001}, {length, 0.010, 0.002}, {static_cast<int>(std::round(length / 0.002)), 5, 2});
    coupling::CoupledSolver solver(stripSettings(0.1), strip, dem::ParticleData{});
    solver.advanceCycle();
    const auto clean = healthFailure(solver);
    EXPECT_FALSE(clean) << *clean;

    force(solver, [&](const Vector& p) { return laid(p, a, radius, angle); });
    const auto failure = healthFailure(solver);
    ASSERT_TRUE(failure) << "the membrane passed through itself and the run went on";
    std::printf("%s\n", failure->c_str());
    for (const char* says : {"the membrane has passed through itself at t = ", "mm deep behind a face of another part", "from it in the mesh", "The node: now at (",
                             "The face (its centre): now at (", "mm along the finger", "pairs of faces flagged", "Self-contact is not modelled",
                             "curling onto itself", "wrinkle", "endTime"})
        EXPECT_NE(failure->find(says), std::string::npos) << says << " not in: " << *failure;
}

// The gap comes from failure/minSelfContactGapFraction: a U whose arms are a twentieth of an
// element apart stops a run at the default tenth, not at 0 (crossings only).
TEST(SelfContact, GapIsTheCasesMinSelfContactGapFraction)
{
    const double a = 0.020, radius = 0.5 * (0.05 * 0.002 + 0.002), length = 2 * a + kPi * radius;
    const auto strip = mesh::boxMesh({0, 0, -0.001}, {length, 0.010, 0.002}, {static_cast<int>(std::round(length / 0.002)), 5, 2});
    const auto closedU = [&](const Vector& p) { return laid(p, a, radius, kPi); };
    coupling::CoupledSolver tenth(stripSettings(0.1), strip, dem::ParticleData{});
    force(tenth, closedU);
    const auto failure = healthFailure(tenth);
    ASSERT_TRUE(failure) << "arms a twentieth of an element apart were not flagged";
    std::printf("%s\n", failure->c_str());
    EXPECT_NE(failure->find("the membrane touches itself at t = "), std::string::npos) << *failure;
    EXPECT_NE(failure->find("below failure/minSelfContactGapFraction = 0.1 of the 1.97 mm element size"), std::string::npos) << *failure;

    coupling::CoupledSolver crossingsOnly(stripSettings(0), strip, dem::ParticleData{});
    force(crossingsOnly, closedU);
    const auto none = healthFailure(crossingsOnly);
    EXPECT_FALSE(none) << *none;
}

// The keyword: read from system/controlDict's failure dictionary, in [0, 1], 0.1 when absent.
TEST(SelfContact, ControlDictKeywordIsReadAndRangeChecked)
{
    const auto dir = freshDirectory("settings");
    std::filesystem::copy(std::filesystem::path(SOFTGRAIN_SOURCE_DIR) / "tutorials/shrinkage/dualChamber/constant", dir / "constant");
    const auto read = [&](const std::string& failure) {
        std::ofstream(dir / "system" / "controlDict") << "FoamFile { object controlDict; }\nendTime 0.1;\nwriteInterval 0.05;\n" << failure;
        return coupling::readCaseSettings(core::Case(dir), core::Messages::quiet()).control.limits.minSelfContactGapFraction;
    };
    EXPECT_EQ(read(""), 0.1);
    EXPECT_EQ(read("failure { minSelfContactGapFraction 0.25; }\n"), 0.25);
    EXPECT_EQ(read("failure { minSelfContactGapFraction 0; }\n"), 0.0);
    try {
        read("failure { minSelfContactGapFraction 1.5; }\n");
        ADD_FAILURE() << "a gap of 1.5 element sizes was accepted";
    } catch (const core::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("minSelfContactGapFraction"), std::string::npos) << what;
        EXPECT_NE(what.find("[0, 1]"), std::string::npos) << what;
    }
}

} // namespace
