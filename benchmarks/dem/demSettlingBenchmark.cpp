// Settling-bed benchmark driver for softgrain::dem, the counterpart of settling.liggghts.in.
//
// Usage: demSettlingBenchmark <bed.data> <steps> [--warmup N] [--write out.data] [--report N]
//                             [--gravity G]
//   bed.data  particles in LIGGGHTS' read_data format for atom_style granular
//             ("id type diameter density x y z" under "Atoms"); the box bounds of its header
//             become the walls: four sides and the floor (the top is open).
//   steps     timed steps of 1e-6 s after the warm-up steps (default 0).
//   --report  print the kinetic energy and the rate every N steps (settling progress).
//   --gravity magnitude of gravity, m/s^2 (default 9.81; the settling stage uses more).
//   --accumulation deterministic (default) or direct.
// Threads: OMP_NUM_THREADS. Prints one line with the particle-steps per second.
// The scene's constants (material, contact, time step, skin) are those of settling.liggghts.in.
#include "dem/DemSimulation.hpp"
#include "dem/TimeStep.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

using namespace softgrain::dem;

struct Bed {
    ParticleData particles;
    double lower[3] = {0, 0, 0};
    double upper[3] = {0, 0, 0};
};

Bed readBed(const std::string& file, const MaterialTable& materials)
{
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error("cannot open " + file);
    Bed bed;
    std::string line;
    std::size_t count = 0;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        double a = 0, b = 0;
        std::string first, second, third;
        if (line.find("atoms") != std::string::npos) {
            words >> count;
        } else if (line.find("xlo") != std::string::npos) {
            words >> a >> b; bed.lower[0] = a; bed.upper[0] = b;
        } else if (line.find("ylo") != std::string::npos) {
            words >> a >> b; bed.lower[1] = a; bed.upper[1] = b;
        } else if (line.find("zlo") != std::string::npos) {
            words >> a >> b; bed.lower[2] = a; bed.upper[2] = b;
        } else if (line.rfind("Atoms", 0) == 0) {
            break;
        }
    }
    bed.particles.reserve(count);
    while (bed.particles.size() < count && std::getline(in, line)) {
        std::istringstream words(line);
        long id = 0;
        int type = 0;
        double diameter = 0, density = 0, x = 0, y = 0, z = 0;
        if (!(words >> id >> type >> diameter >> density >> x >> y >> z))
            continue; // blank line after the section title
        bed.particles.addSphere({x, y, z}, 0.5 * diameter, 0, materials);
    }
    if (bed.particles.size() != count)
        throw std::runtime_error(file + ": expected " + std::to_string(count) + " atoms");
    return bed;
}

void writeBed(const std::string& file, const Bed& bed, const ParticleData& p)
{
    std::ofstream out(file);
    out.precision(10);
    out << "softgrain settled bed\n\n" << p.size() << " atoms\n1 atom types\n\n";
    out << bed.lower[0] << " " << bed.upper[0] << " xlo xhi\n" << bed.lower[1] << " " << bed.upper[1] << " ylo yhi\n"
        << bed.lower[2] << " " << bed.upper[2] << " zlo zhi\n\nAtoms\n\n";
    for (std::size_t i = 0; i < p.size(); ++i)
        out << i + 1 << " 1 " << 2.0 * p.radius[i] << " 1180 " << p.x[i] << " " << p.y[i] << " " << p.z[i] << "\n";
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 3) {
        std::cerr << "usage: demSettlingBenchmark <bed.data> <steps> [--warmup N] [--write out.data]\n";
        return 2;
    }
    try {
        const std::string input = argv[1];
        const long steps = std::stol(argv[2]);
        long warmup = 0;
        long report = 0;
        double gravity = 9.81;
        ForceAccumulation accumulation = ForceAccumulation::deterministic;
        std::string output;
        for (int a = 3; a + 1 < argc; a += 2) {
            const std::string option = argv[a];
            if (option == "--warmup")
                warmup = std::stol(argv[a + 1]);
            else if (option == "--accumulation")
                accumulation = std::string(argv[a + 1]) == "direct" ? ForceAccumulation::direct
                                                                     : ForceAccumulation::deterministic;
            else if (option == "--gravity")
                gravity = std::stod(argv[a + 1]);
            else if (option == "--report")
                report = std::stol(argv[a + 1]);
            else if (option == "--write")
                output = argv[a + 1];
            else
                throw std::invalid_argument("unknown option " + option);
        }
        // The paper's particles (Table 2), restitution 0.5, friction 0.5, as in the LIGGGHTS input.
        const MaterialTable materials{{"particles", 1180.0, 2.91e9, 0.38}};
        Bed bed = readBed(input, materials);
        const double dt = 1e-6;
        const auto check = checkTimeStep(dt, bed.particles, materials, 1.0);
        if (check.warning)
            std::cerr << "warning: " << *check.warning << "\n";
        DemSettings settings{dt, 4e-4, {0.0, 0.0, -gravity}};
        settings.accumulation = accumulation;
        DemSimulation sim(std::move(bed.particles), materials,
                          makeContactModel({}, {{"restitution", 0.5}, {"friction", 0.5}}), settings);
        sim.addPlaneWall(PlaneWall({bed.lower[0], 0, 0}, {1, 0, 0}, 0));
        sim.addPlaneWall(PlaneWall({bed.upper[0], 0, 0}, {-1, 0, 0}, 0));
        sim.addPlaneWall(PlaneWall({0, bed.lower[1], 0}, {0, 1, 0}, 0));
        sim.addPlaneWall(PlaneWall({0, bed.upper[1], 0}, {0, -1, 0}, 0));
        sim.addPlaneWall(PlaneWall({0, 0, bed.lower[2]}, {0, 0, 1}, 0));

        sim.run(static_cast<std::size_t>(warmup));
        const std::size_t buildsBefore = sim.neighbourList().buildCount();
        const auto start = std::chrono::steady_clock::now();
        // CPU time of all threads as well: on a shared machine the wall time mostly measures the
        // other users.
        const std::clock_t cpuStart = std::clock();
        if (report > 0) {
            auto lap = start;
            for (long done = 0; done < steps; done += report) {
                sim.run(static_cast<std::size_t>(std::min(report, steps - done)));
                const auto now = std::chrono::steady_clock::now();
                std::printf("step %ld kineticEnergy %.4g particleStepsPerSecond %.4g\n", done + report,
                            sim.particles().kineticEnergy(),
                            static_cast<double>(sim.particles().size()) * static_cast<double>(report) /
                                std::chrono::duration<double>(now - lap).count());
                std::fflush(stdout);
                lap = now;
            }
        } else {
            sim.run(static_cast<std::size_t>(steps));
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        const double n = static_cast<double>(sim.particles().size());
        const double particleSteps = n * static_cast<double>(steps);
        std::printf("softgrain threads %d particles %.0f steps %ld seconds %.3f particleStepsPerSecond %.4g "
                    "cpuSeconds %.3f particleStepsPerCpuSecond %.4g contactsPerParticle %.2f listBuilds %zu "
                    "kineticEnergy %.4g\n",
                    omp_get_max_threads(), n, steps, seconds, steps > 0 ? particleSteps / seconds : 0.0, cpuSeconds,
                    steps > 0 ? particleSteps / cpuSeconds : 0.0,
                    2.0 * static_cast<double>(sim.particleContactCount()) / n,
                    sim.neighbourList().buildCount() - buildsBefore, sim.particles().kineticEnergy());
        if (!output.empty())
            writeBed(output, bed, sim.particles());
    } catch (const std::exception& e) {
        std::cerr << "demSettlingBenchmark: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
