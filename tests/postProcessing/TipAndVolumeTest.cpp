// tipDisplacement and chamberVolume end to end, on cases with a known motion of the whole finger.
// References (exact, hand-computed from the geometry of system/gripperMeshDict):
//   - rigid rotation R_y(theta) about a pivot c plus a translation t: the tip face centre of the
//     symmetric paper cross-section is p0 = (W/2, b/2, -L) by symmetry, so delta = R(p0-c)+c+t-p0;
//     every axis segment turns by theta, so phi_max = phi_tip = theta. Tolerance 1e-9 (m, deg):
//     what is left is rounding, about 1e-15.
//   - uniform scaling by s about any point: each cavity a_k (b - 2 t0)(L - 2 t1) becomes s^3 times
//     that, so J = 1/s^3. Tolerance 1e-12 relative (rounding only).
//   - a constant-curvature bend kappa of the symmetric finger about its mid-plane: the tip centre
//     goes to delta_x = (1 - cos kappa L)/kappa, delta_z = L - sin(kappa L)/kappa; the last axis
//     segment is the chord of the arc's last layer interval h, at angle kappa (L - h/2), while
//     the tip face itself turns rigidly by kappa L: phi_board (the tip face's best-fit rotation)
//     is kappa L exactly. Under a rigid motion phi_board = theta as well. Tolerance 1e-9 deg.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "SyntheticCase.hpp"
#include "postProcessing/ResultTable.hpp"
#include "postProcessing/TipKinematics.hpp"

#include <Eigen/Geometry>

using namespace softgrain;
using namespace softgrain::postProcessing;
using namespace softgrain::postProcessing::synthetic;

namespace {

// The paper's cross-section, shortened, coarse: a few hundred nodes, a second to mesh.
constexpr double a = 0.020, t0 = 0.002, t1 = 0.004, t2 = 0.002, b = 0.040, L = 0.048;
constexpr double W = 2 * t0 + 2 * a + t2;
const char* const paperDict = "L 0.048; elementSize 0.004;\n";

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Each test meshes its own case, named after the test: ctest runs tests in parallel processes.
class TipAndVolume : public ::testing::Test {
protected:
    void SetUp() override
    {
        caseDir_ = makeMeshedCase(std::string("tipAndVolume_") + ::testing::UnitTest::GetInstance()->current_test_info()->name(), paperDict);
        reference_ = readReferenceMesh(caseDir_);
    }
    std::filesystem::path caseDir_;
    mesh::HexMesh reference_;
};

TEST_F(TipAndVolume, RigidRotationAndTranslationGiveExactTipAndAngle)
{
    struct Motion {
        const char* time;
        double angle;
        Eigen::Vector3d pivot, translation;
    };
    const Motion motions[] = {{"0", 0.0, {0, 0, 0}, {0, 0, 0}},
                              {"0.5", 30.0, {0.011, 0.02, 0.0}, {0.003, -0.001, 0.002}},
                              {"1", 100.0, {-0.02, 0.01, 0.005}, {-0.004, 0.002, 0.01}}};
    for (const auto& m : motions) writeMovedMembrane(caseDir_, m.time, reference_, rigidMotion(m.angle, m.pivot, m.translation));

    const auto run = runApplication(TIP_DISPLACEMENT_EXE, caseDir_, "-overwrite");
    ASSERT_EQ(run.exitCode, 0) << run.log;
    const auto table = readTable(caseDir_ / "postProcessing" / "tipDisplacement" / "0" / "tipDisplacement.dat");
    ASSERT_EQ(table.rows.size(), 3u);
    const auto file = caseDir_ / "tipDisplacement.dat";
    const auto dx = table.column("delta_x", file), dy = table.column("delta_y", file), dz = table.column("delta_z", file);
    const auto phiMax = table.column("phi_max", file), phiTip = table.column("phi_tip", file);
    const auto phiBoard = table.column("phi_board", file);
    EXPECT_EQ(table.columns[dx].unit, "m");
    EXPECT_EQ(table.columns[phiMax].unit, "deg");

    const Eigen::Vector3d tip0(W / 2, b / 2, -L);
    double worstLength = 0, worstAngle = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        const auto& m = motions[i];
        const Eigen::Vector3d expected = rigidMotion(m.angle, m.pivot, m.translation)(tip0) - tip0;
        const auto& row = table.rows[i];
        EXPECT_NEAR(row[dx], expected.x(), 1e-9);
        EXPECT_NEAR(row[dy], expected.y(), 1e-9);
        EXPECT_NEAR(row[dz], expected.z(), 1e-9);
        EXPECT_NEAR(row[phiMax], m.angle, 1e-9);
        EXPECT_NEAR(row[phiTip], m.angle, 1e-9);
        EXPECT_NEAR(row[phiBoard], m.angle, 1e-9);
        worstLength = std::max({worstLength, std::abs(row[dx] - expected.x()), std::abs(row[dz] - expected.z())});
        worstAngle = std::max({worstAngle, std::abs(row[phiMax] - m.angle), std::abs(row[phiTip] - m.angle)});
    }
    std::printf("rigid motion: worst |delta error| = %.2e m, worst |phi error| = %.2e deg\n", worstLength, worstAngle);
    // The final values are printed as `name = value unit`.
    EXPECT_NE(run.log.find("phi_max = 100"), std::string::npos) << run.log;

    // axis.dat: one point per layer, the last time's positions.
    const auto axis = readTable(caseDir_ / "postProcessing" / "tipDisplacement" / "0" / "axis.dat");
    ASSERT_GE(axis.rows.size(), 3u);
    EXPECT_EQ(axis.columns.size(), 7u);
}

TEST_F(TipAndVolume, AsymmetricCrossSectionStillGivesTheRotationAngle)
{
    // a1 != a2: the layer centroids of the caps and of the chamber region differ in x, so the
    // reference axis is not straight; angles against the reference segments still give theta.
    const auto dir = makeMeshedCase("asymmetric", "a1 0.015; a2 0.025; L 0.048; elementSize 0.004;\n");
    const auto reference = readReferenceMesh(dir);
    writeMovedMembrane(dir, "1", reference, rigidMotion(-47.0, {0.01, 0, -0.02}, {0.001, 0.002, 0.003}));
    const auto run = runApplication(TIP_DISPLACEMENT_EXE, dir);
    ASSERT_EQ(run.exitCode, 0) << run.log;
    const auto table = readTable(dir / "postProcessing" / "tipDisplacement" / "1" / "tipDisplacement.dat");
    ASSERT_EQ(table.rows.size(), 1u);
    EXPECT_NEAR(table.rows[0][4], 47.0, 1e-9);
    EXPECT_NEAR(table.rows[0][5], 47.0, 1e-9);
}

TEST_F(TipAndVolume, ConstantCurvatureBendMovesTheTipAlongTheArc)
{
    // Bend about the mid-plane x = W/2: a point at depth-from-top s = -z and offset e = x - W/2
    // goes to x = W/2 + 1/k - (1/k - e) cos(k s), z = -(1/k - e) sin(k s): lengths along the
    // mid-plane are kept, the axis (layer centroids, e averages to 0 by symmetry) lies on the arc.
    const auto dir = makeMeshedCase("arc", paperDict);
    const auto reference = readReferenceMesh(dir);
    const double kappa = radians(80.0) / L;   // 80 degrees at the tip
    writeMovedMembrane(dir, "1", reference, [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
        const double e = p.x() - W / 2, s = -p.z(), r = 1 / kappa - e;
        return {W / 2 + 1 / kappa - r * std::cos(kappa * s), p.y(), -r * std::sin(kappa * s)};
    });
    const auto run = runApplication(TIP_DISPLACEMENT_EXE, dir);
    ASSERT_EQ(run.exitCode, 0) << run.log;
    const auto table = readTable(dir / "postProcessing" / "tipDisplacement" / "1" / "tipDisplacement.dat");
    const auto& row = table.rows.at(0);
    EXPECT_NEAR(row[1], (1 - std::cos(kappa * L)) / kappa, 1e-12);
    EXPECT_NEAR(row[3], L - std::sin(kappa * L) / kappa, 1e-12);
    // The last layer interval of the mesh: the tip cap t1 in 2 cells (wallCells 2).
    const double h = t1 / 2;
    EXPECT_NEAR(row[5], 80.0 - kappa * h / 2 * 180 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(row[4], row[5], 1e-12);   // the angle grows towards the tip
    EXPECT_NEAR(row[6], 80.0, 1e-9);      // the tip face's own rotation: kappa L, not the chord's
}

TEST_F(TipAndVolume, UniformScalingGivesJOfOneOverSCubed)
{
    const double cavity = a * (b - 2 * t0) * (L - 2 * t1);
    const double scales[] = {1.0, 0.8, 1.25};
    const char* names[] = {"0", "0.5", "1"};
    const Eigen::Vector3d centre(0.013, -0.004, 0.02);
    for (int i = 0; i < 3; ++i) {
        const auto rotate = rigidMotion(20.0 * i, {0, 0, 0}, {0.001 * i, 0, 0});
        writeMovedMembrane(caseDir_, names[i], reference_,
                           [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return rotate(centre + scales[i] * (p - centre)); });
    }
    const auto run = runApplication(CHAMBER_VOLUME_EXE, caseDir_, "-overwrite");
    ASSERT_EQ(run.exitCode, 0) << run.log;
    const auto file = caseDir_ / "postProcessing" / "chamberVolume" / "0" / "chamberVolume.dat";
    const auto table = readTable(file);
    ASSERT_EQ(table.rows.size(), 3u);
    EXPECT_EQ(table.columns[table.column("V1", file)].unit, "m^3");
    double worst = 0;
    for (int i = 0; i < 3; ++i) {
        const double s3 = scales[i] * scales[i] * scales[i];
        for (const char* column : {"V1", "V2"}) {
            const double v = table.rows[i][table.column(column, file)];
            EXPECT_NEAR(v / (s3 * cavity), 1.0, 1e-12) << column;
            worst = std::max(worst, std::abs(v / (s3 * cavity) - 1));
        }
        for (const char* column : {"J1", "J2"}) {
            const double j = table.rows[i][table.column(column, file)];
            EXPECT_NEAR(j * s3, 1.0, 1e-12) << column;
            worst = std::max(worst, std::abs(j * s3 - 1));
        }
    }
    std::printf("uniform scaling: worst relative error of V and J = %.2e\n", worst);
}

TEST_F(TipAndVolume, ExistingResultIsNotReplacedWithoutOverwrite)
{
    writeMovedMembrane(caseDir_, "0", reference_, rigidMotion(0, {0, 0, 0}, {0, 0, 0}));
    ASSERT_EQ(runApplication(CHAMBER_VOLUME_EXE, caseDir_, "-overwrite").exitCode, 0);
    const auto again = runApplication(CHAMBER_VOLUME_EXE, caseDir_);
    EXPECT_EQ(again.exitCode, 1) << again.log;
    EXPECT_NE(again.log.find("chamberVolume.dat"), std::string::npos) << again.log;
    EXPECT_NE(again.log.find("-overwrite"), std::string::npos) << again.log;
}

TEST_F(TipAndVolume, BadInputIsAClearErrorNamingTheFile)
{
    const auto dir = makeMeshedCase("badInput", paperDict);
    const auto reference = readReferenceMesh(dir);
    writeMovedMembrane(dir, "1", reference, rigidMotion(0, {0, 0, 0}, {0, 0, 0}));

    // A time that is not there: the error lists it.
    auto run = runApplication(TIP_DISPLACEMENT_EXE, dir, "-time 7");
    EXPECT_EQ(run.exitCode, 1) << run.log;
    EXPECT_NE(run.log.find("7"), std::string::npos) << run.log;

    // A membrane file written for another mesh (one node fewer).
    {
        mesh::HexMesh smaller = reference;
        smaller.nodes.x.pop_back();
        smaller.nodes.y.pop_back();
        smaller.nodes.z.pop_back();
        writeMovedMembrane(dir, "2", smaller, rigidMotion(0, {0, 0, 0}, {0, 0, 0}));
    }
    run = runApplication(CHAMBER_VOLUME_EXE, dir, "-time 2");
    EXPECT_EQ(run.exitCode, 1) << run.log;
    EXPECT_NE(run.log.find((dir / "2" / "membrane").string()), std::string::npos) << run.log;
    EXPECT_NE(run.log.find("another mesh"), std::string::npos) << run.log;

    // No mesh at all.
    std::filesystem::remove(dir / "constant" / "membrane.msh");
    run = runApplication(TIP_DISPLACEMENT_EXE, dir, "-time 1");
    EXPECT_EQ(run.exitCode, 1) << run.log;
    EXPECT_NE(run.log.find("membrane.msh"), std::string::npos) << run.log;
}

} // namespace

TEST(BestFitRotation, RecoversARotationAndRefusesPointsOnALine)
{
    // A planar square of points (like a tip face) turned by 35 deg about an oblique axis and moved:
    // the recovered rotation equals the applied one to rounding. Points on one line leave the
    // rotation about that line free: refused.
    const Eigen::Matrix3d applied = Eigen::AngleAxisd(radians(35.0), Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    std::vector<Eigen::Vector3d> reference, moved;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) {
            reference.emplace_back(0.01 * i, 0.007 * j, -0.048);
            moved.push_back(applied * reference.back() + Eigen::Vector3d(0.003, -0.002, 0.01));
        }
    EXPECT_LT((bestFitRotation(reference, moved) - applied).norm(), 1e-12);
    const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {0, 0, 1}, {0, 0, 2}};
    EXPECT_THROW(bestFitRotation(line, line), std::invalid_argument);
}
