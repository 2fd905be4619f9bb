// Element-step throughput of softgrain::fem's explicit solver, per formulation and thread count.
//
// Usage: femBenchmark [--msh membrane.msh] [--steps N] [--threads T]
//        femBenchmark --bilayer MISMATCH    the CalculiX comparison case (calculixBilayer.py)
//   Without --msh: a gripper-sized box, 46 x 40 x 108 mm in 48 x 24 x 40 cells (46,080 hexahedra,
//   close to the element count of the default dual-chamber finger at 1-2 mm), top face fixed,
//   a follower pressure on one side so that every element deforms and the hourglass control works.
//   With --msh: the lead's gripperMesh output ("fixed" face group fixed, pressure on "chamber1").
// Prints, for each formulation, hexahedron-steps per second on 1 thread and on T threads (default 2),
// the best of two timed runs of N steps (default 100) after 20 warm-up steps.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include <omp.h>

#include "fem/ExplicitSolver.hpp"
#include "mesh/BoxMesh.hpp"
#include "mesh/MshReader.hpp"

using namespace softgrain;

namespace {

struct Throughput {
    double perWallSecond;   // hexahedron-steps per second of wall time
    double perCpuSecond;    // per second of CPU time summed over all threads (robust on a shared machine)
};

double processCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

Throughput hexStepsPerSecond(const mesh::HexMesh& mesh, fem::Formulation formulation, int threads, int steps,
                         const std::string& fixedGroup, const std::string& pressureGroup)
{
    fem::SolverOptions options;
    options.formulation = formulation;
    options.density = 950;
    options.threads = threads;
    fem::ExplicitSolver solver(mesh, fem::NeoHookean::fromShearAndPoisson(4.81e4, 0.48), options);
    solver.fixNodes(mesh.nodesOf(fixedGroup));
    solver.addFollowerPressure(pressureGroup, [](double t) { return 1e3 * std::min(1.0, t / 1e-3); });
    const double dt = 0.9 * solver.elementTimeStepEstimate();
    for (int n = 0; n < 20; ++n) solver.step(dt);
    Throughput best{0, 0};
    for (int run = 0; run < 2; ++run) {
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = processCpuSeconds();
        for (int n = 0; n < steps; ++n) solver.step(dt);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpu = processCpuSeconds() - cpuStart;
        const double work = double(mesh.hexes.size()) * steps;
        best.perWallSecond = std::max(best.perWallSecond, work / seconds);
        best.perCpuSecond = std::max(best.perCpuSecond, work / cpu);
    }
    return best;
}

// The bilayer strip of tests/fem/BilayerTest.cpp and calculixBilayer.py: prints the centreline
// curvature, Timoshenko's, the steps and the wall time of the quasi-static run.
int bilayer(double mismatch)
{
    const std::array<int, 3> cells{40, 4, 1};
    const double length = 0.2, height = 0.01, depth = 0.01;
    const mesh::HexMesh strip = mesh::boxMesh({0, 0, 0}, {length, height, depth}, cells);
    auto node = [&](int i, int j, int k) { return std::int32_t(i + (cells[0] + 1) * (j + (cells[1] + 1) * k)); };
    const auto start = std::chrono::steady_clock::now();
    fem::SolverOptions options;
    options.adaptiveDamping = true;
    options.threads = 1;
    fem::ExplicitSolver solver(strip, fem::NeoHookean::fromShearAndPoisson(4.81e4, 0.3), options);
    solver.fixNodes(strip.nodesOf("xmin"), {true, false, false});
    std::vector<std::int32_t> midLine, backLine, lowerLayer;
    for (int k = 0; k <= cells[2]; ++k) midLine.push_back(node(0, cells[1] / 2, k));
    for (int j = 0; j <= cells[1]; ++j) backLine.push_back(node(0, j, 0));
    solver.fixNodes(midLine, {false, true, false});
    solver.fixNodes(backLine, {false, false, true});
    for (std::size_t e = 0; e < strip.hexes.size(); ++e)
        if (int(e / cells[0]) % cells[1] < cells[1] / 2) lowerLayer.push_back(std::int32_t(e));
    solver.addEigenstrain(lowerLayer, {fem::rampLawByName("smoothStep"), mismatch, 0.0, 0.05});
    auto curvature = [&] {
        std::vector<double> s, angle;
        double arc = 0;
        auto point = [&](int i) -> Eigen::Vector3d { return 0.5 * (solver.positions()[node(i, 2, 0)] + solver.positions()[node(i, 2, 1)]); };
        for (int i = 0; i < cells[0]; ++i) {
            const Eigen::Vector3d d = point(i + 1) - point(i);
            if (i >= cells[0] / 5 && i < cells[0] - cells[0] / 5) {
                s.push_back(arc + 0.5 * d.head<2>().norm());
                angle.push_back(std::atan2(d.y(), d.x()));
            }
            arc += d.head<2>().norm();
        }
        double sm = 0, am = 0, num = 0, den = 0;
        for (std::size_t i = 0; i < s.size(); ++i) sm += s[i] / s.size(), am += angle[i] / s.size();
        for (std::size_t i = 0; i < s.size(); ++i) num += (s[i] - sm) * (angle[i] - am), den += (s[i] - sm) * (s[i] - sm);
        return num / den;
    };
    double previous = 0, kappa = 0;
    for (int block = 0; block < 400; ++block) {
        const double dt = solver.stableTimeStep();   // refreshed every 500 steps
        for (int n = 0; n < 500; ++n) solver.step(dt);
        kappa = curvature();
        if (solver.time() > 0.1 && std::abs(kappa - previous) < 1e-6 * std::abs(kappa)) break;
        previous = kappa;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("bilayer mismatch %g: kappa %.6g /m, Timoshenko %.6g /m, %lld steps, %.3f s (1 thread)\n", mismatch, kappa,
                3 * mismatch / (2 * height), static_cast<long long>(solver.stepCount()), seconds);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc == 3 && !std::strcmp(argv[1], "--bilayer")) return bilayer(std::stod(argv[2]));
    std::string msh;
    int steps = 100, threads = 2;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--msh")) msh = argv[i + 1];
        else if (!std::strcmp(argv[i], "--steps")) steps = std::stoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--threads")) threads = std::stoi(argv[i + 1]);
    }
    const mesh::HexMesh mesh = msh.empty() ? mesh::boxMesh({0, 0, 0}, {0.046, 0.040, 0.108}, {48, 24, 40}) : mesh::readMsh(msh);
    const std::string fixedGroup = msh.empty() ? "zmax" : "fixed";
    const std::string pressureGroup = msh.empty() ? "xmin" : "chamber1";
    std::printf("# mesh: %s, %zu hexahedra, %zu nodes; %d steps per run\n", msh.empty() ? "gripper-sized box" : msh.c_str(),
                mesh.hexes.size(), mesh.nodes.size(), steps);
    double load[3] = {0, 0, 0};
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
        std::fclose(f);
    }
    std::printf("# load average before the runs: %.2f (the machine may be shared)\n", load[0]);
    std::printf("# hexahedron-steps per second: wall (1 thread), per CPU-second (1 thread), wall (%d threads), per CPU-second\n"
                "# (%d threads), wall speed-up, CPU efficiency of %d threads (per-CPU-second ratio)\n", threads, threads, threads);
    for (auto formulation : {fem::Formulation::onePointHourglass, fem::Formulation::fBar, fem::Formulation::fullIntegration}) {
        const Throughput one = hexStepsPerSecond(mesh, formulation, 1, steps, fixedGroup, pressureGroup);
        const Throughput many = hexStepsPerSecond(mesh, formulation, threads, steps, fixedGroup, pressureGroup);
        std::printf("%-18s %10.4g %10.4g %10.4g %10.4g %7.3f %7.3f\n", std::string(fem::nameOf(formulation)).c_str(), one.perWallSecond,
                    one.perCpuSecond, many.perWallSecond, many.perCpuSecond, many.perWallSecond / one.perWallSecond,
                    many.perCpuSecond / one.perCpuSecond);
    }
}
