// plotCase end to end: a finger bending over time (a constant-curvature bend growing to 90
// degrees, with a uniform 10% shrinkage about the fixed end's centre; particles at the last
// time), then tipDisplacement,
// chamberVolume and plotCase. Checks that each PNG exists, is non-empty and is a PNG (its 8-byte
// signature). What the pictures show was checked by eye when this test was written (see
// docs/postProcessing.md); the case is left in the temporary directory for a look.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <numbers>

#include <gtest/gtest.h>

#include "SyntheticCase.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing::synthetic;

namespace {

constexpr double W = 0.046, b = 0.040, L = 0.048;

bool isPng(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    char signature[8] = {};
    in.read(signature, 8);
    return in && std::string(signature, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(PlotCase, WritesNonEmptyPngsOfABendingFinger)
{
    const auto dir = makeMeshedCase("plotCase", "L 0.048; elementSize 0.004;\n");
    const auto reference = readReferenceMesh(dir);
    const auto motionAt = [](double tau) {
        const double angle = tau * std::numbers::pi / 2, shrink = 1 - 0.1 * tau;
        return [=](const Eigen::Vector3d& p) -> Eigen::Vector3d {
            const Eigen::Vector3d q = Eigen::Vector3d(W / 2, b / 2, 0) + shrink * (p - Eigen::Vector3d(W / 2, b / 2, 0));
            if (angle == 0) return q;
            const double kappa = angle / (shrink * L), e = q.x() - W / 2, s = -q.z(), r = 1 / kappa - e;
            return {W / 2 + 1 / kappa - r * std::cos(kappa * s), q.y(), -r * std::sin(kappa * s)};
        };
    };
    for (int step = 0; step <= 5; ++step) {
        const std::string time = step == 0 ? "0" : step == 5 ? "1" : "0." + std::to_string(2 * step);
        writeMovedMembrane(dir, time, reference, motionAt(step / 5.0));
    }
    // Particles at the last time: a grid of 2 mm spheres in each cavity, moved with the membrane.
    {
        std::ofstream particles(dir / "1" / "particles");
        particles << "# softgrain particles 1\n# columns: chamber material radius[m] mass[kg] x y z[m] vx vy vz[m/s] wx wy wz[rad/s]\n100\n";
        for (int chamber = 1; chamber <= 2; ++chamber)
            for (int i = 0; i < 5; ++i)
                for (int k = 0; k < 10; ++k) {
                    const Eigen::Vector3d p = motionAt(1.0)({0.004 + 0.022 * (chamber - 1) + 0.004 * i, b / 2, -0.006 - 0.004 * k});
                    particles << chamber << " 0 0.0018 3e-5 " << p.x() << ' ' << p.y() << ' ' << p.z() << " 0 0 0 0 0 0\n";
                }
    }
    for (const char* exe : {TIP_DISPLACEMENT_EXE, CHAMBER_VOLUME_EXE}) {
        const auto run = runApplication(exe, dir);
        ASSERT_EQ(run.exitCode, 0) << run.log;
    }
    const auto run = runApplication(PLOT_CASE_EXE, dir);
    ASSERT_EQ(run.exitCode, 0) << run.log;
    for (const char* name : {"tipTrajectory.png", "bendingAngle.png", "fingerShape.png", "volumeRatio.png", "fingerImage.png"}) {
        const auto png = dir / "postProcessing" / "plotCase" / "0" / name;
        ASSERT_TRUE(std::filesystem::exists(png)) << png << '\n' << run.log;
        EXPECT_GT(std::filesystem::file_size(png), 1000u) << png;
        EXPECT_TRUE(isPng(png)) << png;
    }
    // The finger-shape window: true aspect ratio (size ratio -1), every point of both axes inside,
    // and no narrower than 3/4 of its height with about five ticks along x (a straight finger in
    // a strip-thin frame with overlapping tick labels was the fault). The synthetic finger spans
    // z from 0 to -L and bends within x of the cavities' width.
    {
        std::ifstream script(dir / "postProcessing" / "plotCase" / "0" / "plots.gp");
        std::string text((std::istreambuf_iterator<char>(script)), {});
        const auto shape = text.find("fingerShape.png");
        ASSERT_NE(shape, std::string::npos);
        double x0 = 0, x1 = 0, z0 = 0, z1 = 0, tick = 0;
        ASSERT_EQ(std::sscanf(text.c_str() + text.find("set xrange", shape), "set xrange [%lf:%lf]", &x0, &x1), 2) << text;
        ASSERT_EQ(std::sscanf(text.c_str() + text.find("set yrange", shape), "set yrange [%lf:%lf]", &z0, &z1), 2) << text;
        ASSERT_EQ(std::sscanf(text.c_str() + text.find("set xtics", shape), "set xtics %lf", &tick), 1) << text;
        EXPECT_NE(text.find("set size ratio -1", shape), std::string::npos);
        EXPECT_LE(z0, -1e3 * L);
        EXPECT_GE(z1, 0.0);
        EXPECT_GE(x1 - x0, 0.75 * (z1 - z0) - 1e-9);
        EXPECT_LE((x1 - x0) / tick, 6.0);
        EXPECT_GE((x1 - x0) / tick, 2.0);
        EXPECT_NE(text.find("title 'reference axis", shape), std::string::npos);
    }
    // A second run keeps the plots unless told otherwise.
    EXPECT_EQ(runApplication(PLOT_CASE_EXE, dir).exitCode, 1);
    EXPECT_EQ(runApplication(PLOT_CASE_EXE, dir, "-overwrite").exitCode, 0);
}

} // namespace
