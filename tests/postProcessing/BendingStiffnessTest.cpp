// bendingStiffness (Eq. 6): the measurement on exact synthetic motions, the input errors, and the
// whole second stage (demFemSolver as a child process) on a FEM-only cantilever of known bending
// stiffness against Euler-Bernoulli / Timoshenko beam theory.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "postProcessing/BendingStiffness.hpp"
#include "postProcessing/ResultTable.hpp"
#include "SyntheticCase.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

void writeFile(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

const std::string kHeader = "FoamFile { format ascii; class dictionary; object x; }\n";

// A slender, thick-walled dual-chamber finger: a hollow rectangular beam.
struct Beam {
    double a = 0.010, t0 = 0.004, t1 = 0.004, t2 = 0.004, b = 0.030, L = 0.25;
    double width() const { return 2 * t0 + 2 * a + t2; }
    std::string meshDict(double elementSize) const
    {
        return "variant dualChamber;\na1 " + std::to_string(a) + ";\na2 " + std::to_string(a) + ";\nt0 " + std::to_string(t0)
               + ";\nt1 " + std::to_string(t1) + ";\nt2 " + std::to_string(t2) + ";\nb " + std::to_string(b) + ";\nL " + std::to_string(L)
               + ";\nelementSize " + std::to_string(elementSize) + ";\nwallCells 2;\nrefinement 0;\n";
    }
    // Second moments about the y axis through the centroid (x = W/2 by symmetry), m^4: the solid
    // caps, and the chamber part (outer box minus the two cavities, parallel-axis theorem).
    double solidI() const { return b * std::pow(width(), 3) / 12; }
    double hollowI() const
    {
        const double h = b - 2 * t0, xc = width() / 2, offset = xc - (t0 + a / 2);
        return solidI() - 2 * (h * a * a * a / 12 + h * a * offset * offset);
    }
};

} // namespace

TEST(BendingStiffness, SignedAngleEq6AndRamp)
{
    const double a = 30 * kPi / 180;
    EXPECT_NEAR(signedAngleXZ({0, 0, -1}, {std::sin(a), 0.3, -std::cos(a)}), 30.0, 1e-12);   // y is ignored
    EXPECT_NEAR(signedAngleXZ({0, 0, -1}, {-std::sin(a), 0, -std::cos(a)}), -30.0, 1e-12);
    EXPECT_NEAR(bendingStiffness(2.0, 0.1, 0.5, 0.25), 2.0 * 0.1 / 0.25, 1e-15);
    EXPECT_THROW(bendingStiffness(2.0, 0.1, 0.25, 0.5), std::invalid_argument);
    EXPECT_DOUBLE_EQ(rampFactor(0.5, 1.0, 2.0), 0.0);
    EXPECT_DOUBLE_EQ(rampFactor(2.0, 1.0, 2.0), 0.5);
    EXPECT_DOUBLE_EQ(rampFactor(9.0, 1.0, 2.0), 1.0);
}

// A rigid rotation about the fixed end's centre line: phi = the rotation, exactly; z' = L cos.
TEST(BendingStiffness, RigidRotationIsMeasuredExactly)
{
    const Beam beam;
    const auto dir = synthetic::makeMeshedCase("bendingStiffnessRigid", beam.meshDict(0.01));
    const auto mesh = synthetic::readReferenceMesh(dir);
    const Eigen::Vector3d pivot(beam.width() / 2, beam.b / 2, 0);
    for (const double angle : {-40.0, 7.5, 100.0}) {
        // R_y(angle) turns -z towards -x for angle > 0: towards +x counts positive with sense +1.
        const auto motion = synthetic::rigidMotion(angle, pivot, Eigen::Vector3d::Zero());
        mesh::NodeCoordinates moved;
        for (std::size_t i = 0; i < mesh.nodes.size(); ++i) moved.push_back(motion(mesh.nodes[i]));
        const auto plus = BendingMeasurement(mesh, +1).measure(moved);
        const auto minus = BendingMeasurement(mesh, -1).measure(moved);
        EXPECT_NEAR(plus.phiTip, -angle, 1e-9);
        EXPECT_NEAR(minus.phiTip, angle, 1e-9);
        EXPECT_NEAR(plus.phiMax, std::abs(angle), 1e-9);
        EXPECT_NEAR(plus.tipHeight, beam.L * std::cos(angle * kPi / 180), 1e-12);
    }
}

TEST(BendingStiffness, BadInputIsAnErrorNamingTheFile)
{
    const Beam beam;
    const auto dir = synthetic::makeMeshedCase("bendingStiffnessBadInput", beam.meshDict(0.01));
    const auto mesh = synthetic::readReferenceMesh(dir);
    synthetic::writeMovedMembrane(dir, "1", mesh, [](const Eigen::Vector3d& p) { return p; });

    auto r = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, "-solver /bin/false");
    EXPECT_EQ(r.exitCode, 1) << r.log;
    EXPECT_NE(r.log.find("bendingStiffnessDict"), std::string::npos) << r.log;

    writeFile(dir / "system" / "bendingStiffnessDict", kHeader + "load 0.01; rampTime 1; holdTime 1; lod 2;\n");
    r = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, "-solver /bin/false");
    EXPECT_EQ(r.exitCode, 1) << r.log;
    EXPECT_NE(r.log.find("lod"), std::string::npos) << r.log;

    // An unknown probe names the valid ones; a pad without the object probe is refused.
    writeFile(dir / "system" / "bendingStiffnessDict", kHeader + "load 0.01; rampTime 1; holdTime 1; probe poke;\n");
    r = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, "-solver /bin/false");
    EXPECT_EQ(r.exitCode, 1) << r.log;
    EXPECT_NE(r.log.find("object"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("tipLoad"), std::string::npos) << r.log;
    writeFile(dir / "system" / "bendingStiffnessDict", kHeader + "load 0.01; rampTime 1; holdTime 1; pad { friction 1; }\n");
    r = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, "-solver /bin/false");
    EXPECT_EQ(r.exitCode, 1) << r.log;
    EXPECT_NE(r.log.find("probe object"), std::string::npos) << r.log;

    // A straight finger has no bending to oppose: the direction must be given.
    writeFile(dir / "system" / "bendingStiffnessDict", kHeader + "load 0.01; rampTime 1; holdTime 1;\n");
    r = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, "-solver /bin/false");
    EXPECT_EQ(r.exitCode, 1) << r.log;
    EXPECT_NE(r.log.find("straight"), std::string::npos) << r.log;
    EXPECT_FALSE(fs::exists(dir / "postProcessing" / "bendingStiffness" / "1" / "probe")) << "nothing is prepared on bad input";

    // A failing solver is reported, with a non-zero exit status. (The probe copy needs the
    // solver's dictionaries; their contents are the solver's business.)
    writeFile(dir / "system" / "controlDict", kHeader + "startFrom startTime; startTime 0; endTime 1; writeInterval 1;\n");
    writeFile(dir / "constant" / "actuationProperties", kHeader + "actuation shrinkage; actuationTime 1; shrinkage { gamma -1e-6; T0 300; T1 301; }\n");
    r = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, "-solver /bin/false -direction '(1 0 0)'");
    EXPECT_NE(r.exitCode, 0) << r.log;
    EXPECT_NE(r.log.find("log.demFemSolver"), std::string::npos) << r.log;
    EXPECT_TRUE(fs::exists(dir / "postProcessing" / "bendingStiffness" / "1" / "probe" / "constant" / "actuationProperties"));
    EXPECT_FALSE(fs::exists(dir / "postProcessing" / "bendingStiffness" / "1" / "bendingStiffness.dat"));
}

// The cantilever case of CantileverAgainstBeamTheory (below), actuated straight, with the probe's
// dictionary ending in `probeEntries`.
fs::path straightCantilever(const std::string& name, const Beam& beam, const std::string& probeEntries)
{
    const auto dir = synthetic::makeMeshedCase(name, beam.meshDict(0.005));
    writeFile(dir / "system" / "controlDict", kHeader + R"(
startFrom startTime; startTime 0; endTime 0.01; writeInterval 0.01; progressInterval 5;
deterministic yes; gravity (0 0 0);
timeStep { mode automatic; femSafetyFactor 0.9; subCycles 1; }
quasiStatic { membraneDamping 30; kineticDamping no; }
)");
    writeFile(dir / "constant" / "materialProperties", kHeader + R"(
membrane { model stVenantKirchhoff; density 1000;
  stVenantKirchhoff { youngsModulus 1e6; poissonRatio 0.3; }
  formulation onePointHourglass; hourglass { type stiffness; coefficient 1; } }
endBoard { density 1000; thickness 0.002; }
particles { pmma { density 1180; youngsModulus 2.91e9; poissonRatio 0.38; } }
)");
    writeFile(dir / "constant" / "contactProperties", kHeader + "normalModel hertz; dampingModel restitution; tangentialModel mindlin;\n"
                                                                "rollingModel none; restitution { restitution 0.5; } mindlin { friction 0.5; }\n");
    writeFile(dir / "constant" / "actuationProperties",
              kHeader + "actuation shrinkage; actuationTime 0.01;\nshrinkage { law linear; gamma -1e-6; T0 300; T1 301; }\n");
    writeFile(dir / "0" / "particles", "# softgrain particles 1\n# columns: chamber material radius[m] mass[kg] x y z[m] vx vy vz[m/s] wx wy wz[rad/s]\n0\n");
    writeFile(dir / "system" / "bendingStiffnessDict",
              kHeader + "load 0.03; direction (1 0 0); rampTime 0.3; holdTime 0.3; writeInterval 0.05;\n"
                        "quasiStatic { membraneDamping 30; kineticDamping no; }\n" + probeEntries);
    return dir;
}

// The must-show of issue 6: bendingStiffness on a FEM-only cantilever of known bending
// stiffness agrees with beam theory within 3%.
//
// The finger: dual chamber, a = 10 mm, walls t0 = t2 = 4 mm, caps t1 = 4 mm, b = 30 mm,
// L = 250 mm (L / W = 7.8), empty chambers, St Venant-Kirchhoff E = 1 MPa, nu = 0.3, fixed
// root face. Stage 1: a shrinkage of -1e-6 (straight). Stage 2 (bendingStiffness): a tip load of
// 0.03 N along +x (tip deflection ~ 1.1% of L: small-deflection theory holds to ~1e-4), ramped
// over 0.3 s and held 0.3 s, mass damping 30 1/s (0.8 of critical for the first mode, omega_1 =
// 19 rad/s).
//
// Reference (Timoshenko beam with a stepped section): the tip section turns by
//     psi = N' int_0^L (L - s) / (E I(s)) ds, I = I_solid on the caps, I_hollow between,
// and the measured angle (the last axis segment, inside the tip cap) adds the cap's shear angle
// N' / (kappa G A_solid), kappa = 5/6. phi_max = 0 and z' = L give S_a = N' L / (psi + gamma).
// Euler-Bernoulli for the uniform hollow section, 2 E I / L, differs from it by 0.4%.
TEST(BendingStiffness, CantileverAgainstBeamTheory)
{
    const Beam beam;
    const double E = 1e6, nu = 0.3, G = E / (2 * (1 + nu)), load = 0.03;
    const auto dir = straightCantilever("bendingStiffnessCantilever", beam, "");

    const auto actuation = synthetic::runApplication(DEM_FEM_SOLVER_EXE, dir);
    ASSERT_EQ(actuation.exitCode, 0) << actuation.log;
    const auto run = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, std::string("-solver ") + DEM_FEM_SOLVER_EXE);
    ASSERT_EQ(run.exitCode, 0) << run.log;

    // The table, read as its header says.
    const auto file = dir / "postProcessing" / "bendingStiffness" / "0.01" / "bendingStiffness.dat";
    const auto table = readTable(file);
    ASSERT_EQ(table.rows.size(), 13u);   // 0.01, 0.06, ..., 0.61
    const auto col = [&](const char* name) { return table.column(name, file); };
    const auto& first = table.rows.front();
    const auto& last = table.rows.back();
    EXPECT_NEAR(first[col("load")], 0.0, 1e-15);
    EXPECT_NEAR(last[col("load")], load, 1e-15);
    EXPECT_NEAR(first[col("phi")], 0.0, 1e-9) << "straight after stage 1";

    // Converged: over the last write interval of the hold the tip angle changes by < 0.5%.
    const double turn = first[col("phi")] - last[col("phi")];
    const double lastChange = std::abs(table.rows[table.rows.size() - 2][col("phi")] - last[col("phi")]);
    EXPECT_LT(lastChange, 0.005 * turn);
    EXPECT_GT(last[col("delta_x")], 0.0) << "the load pushes along +x";

    const double measured = load * last[col("zPrime")] / (turn * kPi / 180);
    EXPECT_NE(run.log.find("S_a = "), std::string::npos);

    const double L = beam.L, c = beam.t1, Is = beam.solidI(), Ih = beam.hollowI();
    const double psi = load / E * ((L * c - c * c / 2) / Is + (L * L / 2 - L * c) / Ih + c * c / 2 / Is);
    const double gamma = load / (5.0 / 6.0 * G * beam.b * beam.width());
    const double reference = load * L / (psi + gamma);
    const double eulerBernoulli = 2 * E * Ih / L;
    std::printf("S_a measured %.6g N m/rad, Timoshenko stepped beam %.6g (%+.2f%%), Euler-Bernoulli 2EI/L %.6g (%+.2f%%)\n", measured, reference,
                100 * (measured / reference - 1), eulerBernoulli, 100 * (measured / eulerBernoulli - 1));
    EXPECT_NEAR(measured / reference, 1.0, 0.03);

    // The result is not replaced silently.
    const auto again = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, std::string("-solver ") + DEM_FEM_SOLVER_EXE);
    EXPECT_EQ(again.exitCode, 1) << again.log;
    EXPECT_NE(again.log.find("-overwrite"), std::string::npos) << again.log;
}

// Eq. 6 by contact with an object (bendingStiffnessDict `probe object`): the same cantilever, a free
// rigid pad (a box 5 x 36 x 13 mm from 1 mm below the tip face up its -x side) pushed by N' =
// 0.03 N along +x. At rest the contact's resultant passes through the pad's centre, 5.5 mm above
// the tip face: the beam carries N' at a = L - 5.5 mm, with no load beyond it, so the tip section
// turns by psi(a) = N' / E (int_0^c (a - s) / I_solid ds + int_c^a (a - s) / I_hollow ds) and the
// last segment adds no shear angle. Eq. 6 with the load's moment arm z' = a (the pad centre's
// height, which the utility reads from the pad's last record): S_a = N' a / psi(a), 2.9 % above
// the tip load's. The contact carries N' to within the printed percentage.
TEST(BendingStiffness, CantileverPressedByAPadAgainstBeamTheory)
{
    const Beam beam;
    const double E = 1e6, load = 0.03;
    const auto dir = straightCantilever("bendingStiffnessCantileverPad", beam, "probe object;\npad { friction 1; }\n");
    const auto actuation = synthetic::runApplication(DEM_FEM_SOLVER_EXE, dir);
    ASSERT_EQ(actuation.exitCode, 0) << actuation.log;
    const auto run = synthetic::runApplication(BENDING_STIFFNESS_EXE, dir, std::string("-solver ") + DEM_FEM_SOLVER_EXE);
    const auto probe = dir / "postProcessing" / "bendingStiffness" / "0.01" / "probe";
    ASSERT_EQ(run.exitCode, 0) << run.log << std::ifstream(probe / "log.demFemSolver").rdbuf();
    const auto padLine = run.log.find("Pad contact at t = ");
    ASSERT_NE(padLine, std::string::npos) << run.log;
    std::printf("%s\n", run.log.substr(padLine, run.log.find('\n', padLine) - padLine).c_str());
    EXPECT_EQ(run.log.find("Warning: the pad"), std::string::npos) << run.log;
    EXPECT_TRUE(fs::exists(probe / "constant" / "objectProperties"));

    const auto file = dir / "postProcessing" / "bendingStiffness" / "0.01" / "bendingStiffness.dat";
    const auto table = readTable(file);
    const auto col = [&](const char* name) { return table.column(name, file); };
    const auto& first = table.rows.front();
    const auto& last = table.rows.back();
    const double turn = first[col("phi")] - last[col("phi")];
    const double lastChange = std::abs(table.rows[table.rows.size() - 2][col("phi")] - last[col("phi")]);
    EXPECT_LT(lastChange, 0.005 * turn);
    EXPECT_GT(last[col("delta_x")], 0.0) << "the pad pushes along +x";
    // Eq. 6 with the pad's moment arm, z' = L - e (the pad centre's height), as the utility prints it.
    const auto saLine = run.log.find("S_a = ");
    ASSERT_NE(saLine, std::string::npos) << run.log;
    const double measured = std::stod(run.log.substr(saLine + 6));

    const double L = beam.L, c = beam.t1, Is = beam.solidI(), Ih = beam.hollowI();
    const double a = L - (0.5 * 0.013 - 0.001);
    const double psi = load / E * ((a * c - c * c / 2) / Is + (a - c) * (a - c) / (2 * Ih));
    const double reference = load * a / psi;
    std::printf("S_a by the pad %.6g N m/rad, beam theory with the load at the pad's centre %.6g (%+.2f%%)\n", measured, reference,
                100 * (measured / reference - 1));
    EXPECT_NEAR(measured / reference, 1.0, 0.03);
}
