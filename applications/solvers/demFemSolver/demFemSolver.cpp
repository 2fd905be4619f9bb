// demFemSolver: the coupled DEM-FEM solver for a particle-filled soft finger.
//
// Description
//     Reads constant/membrane.msh (gripperMesh), the particles of the start time directory
//     (packParticles writes 0/), constant/{materialProperties, contactProperties,
//     actuationProperties} and system/controlDict, and actuates the finger: shrinkage (membrane
//     eigenstrain), expansion (growing particles), pneumatic or vacuum (chamber pressure). Writes
//     a complete time directory every writeInterval; restarts from the latest one with
//     `startFrom latestTime;` or -latestTime. A run from a start time that has later time
//     directories after it would overwrite them: refused, unless -overwrite (which removes them
//     once every input has been read). Stops with a clear message, keeping the last good
//     time directory, on NaN, energy growth, an inverted element, excessive overlap, particles
//     escaping the membrane or the membrane touching itself (not modelled). SIGINT/SIGTERM write
//     the current state and stop cleanly. Reports equilibrium by force residual (the membrane's
//     out-of-balance force, the particles' net force) in each progress line and at the end, and
//     can hold the final load until it is reached (controlDict equilibrium).
//
// Usage
//     demFemSolver [-case DIR] [-latestTime] [-overwrite]
#include <atomic>
#include <memory>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>

#include "core/Application.hpp"
#include "core/CaseLock.hpp"
#include "core/Dictionary.hpp"
#include "core/Provenance.hpp"
#include "core/TimeLeft.hpp"
#include "coupling/CaseSettings.hpp"
#include "coupling/CoupledSolver.hpp"
#include "coupling/DemStateFile.hpp"
#include "coupling/FemStateFile.hpp"
#include "io/StateFiles.hpp"
#include "mesh/MshReader.hpp"

using namespace softgrain;

namespace {

// The one piece of process-wide state: a signal handler can only talk through a flag.
std::atomic<int> stopSignal{0};
extern "C" void requestStop(int signal) { stopSignal.store(signal); }

void writeTimeDirectory(const core::Case& theCase, const coupling::CoupledSolver& solver)
{
    const std::string name = core::Case::timeName(solver.time());
    theCase.writeTime(name, [&](const std::filesystem::path& dir) {
        // Particles with their physical masses (density scaling undone) so that the file
        // describes the material, not the numerical trick.
        dem::ParticleData particles = solver.dem().particles();
        const double scaling = solver.particleDensityScaling();
        for (std::size_t i = 0; i < particles.size(); ++i) {
            particles.mass[i] /= scaling;
            particles.inertia[i] /= scaling;
        }
        io::writeParticles(dir / "particles", particles);
        const auto& fem = solver.fem();
        io::MembraneState membrane;
        membrane.position.x = fem.positions().x; membrane.position.y = fem.positions().y; membrane.position.z = fem.positions().z;
        membrane.velocity.x = fem.velocities().x; membrane.velocity.y = fem.velocities().y; membrane.velocity.z = fem.velocities().z;
        io::writeMembrane(dir / "membrane", membrane);
        coupling::writeFemState(dir / "fem.state", fem.saveState());
        coupling::writeDemState(dir / "dem.state", solver.dem().saveState());

        core::Dictionary state;
        char value[128];
        const auto put = [&](const char* key, double v) { std::snprintf(value, sizeof value, "%.17g", v); state.set(key, value); };
        put("time", solver.time());
        put("cycle", static_cast<double>(solver.cycles()));
        put("demTimeStep", solver.timeSteps().dem);
        put("femTimeStep", solver.timeSteps().fem);
        put("particleDensityScaling", scaling);
        if (solver.endBoard()) {
            const auto& board = fem.rigidBody(*solver.endBoard());
            std::snprintf(value, sizeof value, "(%.17g %.17g %.17g)", board.centre.x(), board.centre.y(), board.centre.z());
            state.set("endBoardCentre", value);
            const Eigen::AngleAxisd rotation(board.rotation);
            const Eigen::Vector3d axis = rotation.axis() * rotation.angle();
            std::snprintf(value, sizeof value, "(%.17g %.17g %.17g)", axis.x(), axis.y(), axis.z());
            state.set("endBoardRotationVector", value);
        }
        state.writeFile(dir / "solverState", "solverState");
    });
}

std::string duration(double seconds)
{
    char text[32];
    if (seconds < 120) std::snprintf(text, sizeof text, "%.0f s", seconds);
    else if (seconds < 7200) std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
    else std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
    return text;
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"demFemSolver", "Coupled DEM-FEM solver: actuates a particle-filled membrane finger.",
                             {{"latestTime", "", "start from the latest time directory (overrides controlDict startFrom)"},
                              {"overwrite", "", "remove the time directories later than the start time and run again from it"}},
                             false};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const core::CaseLock lock(theCase.root(), "demFemSolver");

        // 1. Settings, mesh, start time.
        const auto settings = coupling::readCaseSettings(theCase);
        const auto control = core::Dictionary::readFile(theCase.system("controlDict"));
        static const std::vector<std::string> startChoices{"startTime", "latestTime"};
        std::string startFrom = control.getChoiceOrDefault("startFrom", startChoices, "startTime");
        if (args.found("latestTime")) startFrom = "latestTime";
        core::TimeDirectory start{0.0, "0"};
        if (startFrom == "latestTime") {
            const auto latest = theCase.latestTime();
            if (!latest) throw core::InputError({theCase.root().string(), 0}, "startFrom", "no time directory to start from: run packParticles first");
            start = *latest;
        } else {
            const std::string wanted = control.found("startTime") ? core::Case::timeName(control.get<double>("startTime")) : "0";
            try {
                start = theCase.findTime(wanted);
            } catch (const core::InputError&) {
                std::string available;
                for (const auto& t : theCase.times()) available += (available.empty() ? "" : ", ") + t.name;
                throw control.error(control.found("startTime") ? "startTime" : "startFrom",
                                    "no time directory '" + wanted + "'; available: " + (available.empty() ? "none (run packParticles first)" : available));
            }
        }
        // Nothing is overwritten silently: results after the start time stay unless asked for.
        std::vector<core::TimeDirectory> later;
        for (const auto& t : theCase.times())
            if (t.value > start.value) later.push_back(t);
        std::string laterNames = std::to_string(later.size()) + (later.size() == 1 ? " time directory" : " time directories") + " later than "
                                 + start.name + " (";
        for (std::size_t i = 0; i < later.size(); ++i) {
            if (i == 5 && later.size() > 6) { laterNames += ", ... " + later.back().name; break; }
            laterNames += (i ? ", " : "") + later[i].name;
        }
        laterNames += ")";
        if (!later.empty() && !args.found("overwrite")) {
            std::error_code error;
            throw core::InputError({std::filesystem::absolute(theCase.root(), error).lexically_normal().string(), 0}, "-overwrite",
                                   "a run from the start time " + start.name + " would overwrite the " + laterNames
                                       + ". Give -overwrite to remove them and run again, -latestTime (or startFrom latestTime) to continue from "
                                       + later.back().name + ", or move them away");
        }
        const auto mshFile = theCase.constant("membrane.msh");
        const auto mesh = mesh::readMsh(mshFile);
        mesh::requireFaceGroups(mesh, mshFile, {"fixed", "tip", "chamber1"});
        std::printf("Mesh: %zu nodes, %zu hexahedra\n", mesh.nodes.size(), mesh.hexes.size());

        // 2. Particles and, on a restart, the membrane state.
        auto particles = io::readParticles(theCase.time(start.name) / "particles", settings.particleMaterials.size());
        std::printf("Starting from time %s: %zu particles\n", start.name.c_str(), particles.size());
        const auto particleFile = theCase.time(start.name) / "particles";
        std::vector<std::filesystem::path> inputs{theCase.system("controlDict"), theCase.constant("materialProperties"),
                                                  theCase.constant("contactProperties"), theCase.constant("actuationProperties"), mshFile, particleFile};
        if (start.value > 0)
            for (const char* f : {"fem.state", "dem.state", "solverState"}) inputs.push_back(theCase.time(start.name) / f);
        core::recordProvenance(theCase.root(), "demFemSolver", inputs);
        // A time step the case fixed is an input: its refusal names controlDict's entry (and only
        // its refusal: any other fault keeps its own message).
        const auto makeSolver = [&] {
            try {
                return std::make_unique<coupling::CoupledSolver>(settings, mesh, std::move(particles));
            } catch (const coupling::FixedTimeStepRefused& e) {
                throw control.subDict("timeStep").error("demTimeStep", e.what());
            }
        };
        const auto solverOwner = makeSolver();
        coupling::CoupledSolver& solver = *solverOwner;
        if (start.value == 0) {
            // The particles as packed: none may start inside another or outside its cavity.
            const auto d = solver.diagnostics();
            if (d.largestOverlapFraction > settings.control.limits.maxOverlapFraction)
                throw core::InputError({particleFile.string(), 0}, "", "particle " + std::to_string(d.largestOverlapParticle) + " starts with an overlap of "
                                                                           + std::to_string(d.largestOverlapFraction) + " of its radius, above failure/maxOverlapFraction: "
                                                                             "repack the chambers (packParticles)");
            if (const std::size_t outside = solver.particlesOutside(); outside > 0)
                throw core::InputError({particleFile.string(), 0}, "", std::to_string(outside)
                                                                           + " particles lie outside their chamber's cavity (the chamber column names the cavity): repack the chambers (packParticles)");
        }
        if (start.value > 0) {
            // A restart continues bit for bit: the membrane's and the particles' complete states,
            // every tangential spring, and the time steps in use.
            const auto dir = theCase.time(start.name);
            solver.fem().restoreState(coupling::readFemState(dir / "fem.state"));
            solver.dem().restoreState(coupling::readDemState(dir / "dem.state"));
            const auto state = core::Dictionary::readFile(dir / "solverState");
            solver.restoreTimeSteps(state.getPositive("demTimeStep"), state.getPositive("femTimeStep"));
            std::printf("Restarted from %s: membrane (fem.state), particles and their contact springs (dem.state), cycle %lld\n", start.name.c_str(),
                        static_cast<long long>(solver.cycles()));
        }

        // 3. The quasi-static knobs, stated.
        const auto& q = settings.control.quasiStatic;
        const auto& steps = solver.timeSteps();
        if (solver.dem().particles().size() > 0)
            std::printf("\nTime steps: DEM %.4g s (%.3g of Rayleigh %.4g s), FEM %.4g s (critical %.4g s), %d DEM sub-steps per FEM step\n",
                        steps.dem, steps.dem / steps.rayleigh, steps.rayleigh, steps.fem, steps.femCritical, steps.subCycles);
        else
            std::printf("\nTime steps: FEM %.4g s (critical %.4g s); no particles\n", steps.fem, steps.femCritical);
        std::printf("Quasi-static acceleration: actuation in %g s (the paper: 10 s), membrane mass x%g (added %.3g kg), particle density x%g, "
                    "particle stiffness x%g, membrane damping %g 1/s, particle damping %g 1/s\n",
                    settings.actuation.actuationTime, q.membraneMassScaling, solver.fem().addedMass(), q.particleDensityScaling,
                    q.particleStiffnessScaling, q.membraneDamping, q.particleDamping);
        if (const fem::SelectiveMass* consistent = solver.fem().selectiveMass())
            std::printf("Selective mass scaling, consistent: the membrane's stable step x%g of its smallest element's, its elements' "
                        "deformation modes up to %.3g times their mass, their translation unchanged (quasiStatic/selectiveMassScaling)\n",
                        q.selectiveMassScaling, 1.0 + consistent->largestBeta());
        if (const fem::ReciprocalMass* reciprocal = solver.fem().reciprocalMass())
            std::printf("Selective mass scaling, reciprocal: the membrane's stable step x%g of its smallest element's, the roughest modes' "
                        "inverse mass / %.3g, smooth ones and translation unchanged, %d smoothing passes per step (quasiStatic/selectiveMassScaling)\n",
                        q.selectiveMassScaling, 1.0 + reciprocal->beta(), reciprocal->smoothingPasses());
        const double endTime = settings.control.endTime;
        const auto totalCycles = static_cast<long long>(std::ceil((endTime - solver.time()) / steps.fem - 1e-9));   // at the initial steps
        std::printf("End time %g s: %lld FEM steps, %lld DEM steps (the paper: 1e7 steps of 1e-6 s)\n", endTime, totalCycles,
                    totalCycles * steps.subCycles);
        const auto& equilibrium = settings.control.equilibrium;
        // A run that ends during the ramp (a pipeline check, a look at the start) has no final
        // load to hold.
        const bool hold = equilibrium.hold && endTime >= settings.actuation.actuationTime * (1 - 1e-12);
        if (equilibrium.hold && !hold)
            std::printf("Equilibrium hold off: endTime %g s ends the run during the actuation (actuationTime %g s), before there is a final load to hold\n",
                        endTime, settings.actuation.actuationTime);
        if (hold)
            std::printf("Equilibrium hold: from endTime on, the final load is held until the membrane's and the particles' force residuals are below %g, "
                        "for at most %g s more (controlDict equilibrium)\n\n", equilibrium.tolerance, equilibrium.maxHoldTime);
        else
            std::printf("Equilibrium: force residuals reported against a tolerance of %g (controlDict equilibrium; hold yes holds the load until reached)\n\n",
                        equilibrium.tolerance);

        // -overwrite: the later results go only now, when every input has been read and checked.
        for (const auto& t : later) theCase.removeTime(t.name);
        if (!later.empty())
            std::printf("Removed the %s (-overwrite)\n\n", laterNames.c_str());

        std::signal(SIGINT, requestStop);
        std::signal(SIGTERM, requestStop);

        // 4. The time loop.
        const auto wallStart = std::chrono::steady_clock::now();
        auto lastProgress = wallStart;
        const double interval = settings.control.writeInterval;
        // Writes every interval counted from the start time (after a restart from a time a SIGTERM
        // wrote, that grid is shifted; bendingStiffness relies on counting from its start).
        double nextWrite = start.value + interval;
        double lastWritten = start.value;
        const double startTime = solver.time();
        const std::int64_t startCycles = solver.cycles();
        core::TimeLeftEstimate timeLeft;
        if (start.value == 0 && !std::filesystem::exists(theCase.time("0") / "membrane")) {
            // Complete 0/ so that every time directory, the first included, holds the full state.
            theCase.writeTime("0", [&](const std::filesystem::path& dir) {
                for (const auto& f : std::filesystem::directory_iterator(theCase.time("0"))) std::filesystem::copy(f.path(), dir / f.path().filename());
                io::MembraneState membrane{mesh.nodes, mesh::NodeCoordinates{}};
                membrane.velocity.x.assign(mesh.nodes.size(), 0.0); membrane.velocity.y = membrane.velocity.x; membrane.velocity.z = membrane.velocity.x;
                io::writeMembrane(dir / "membrane", membrane);
            });
        }
        // The run ends at endTime or, holding for equilibrium, once it is reached after endTime
        // (checked with the health checks), at the latest maxHoldTime later.
        const double lastTime = hold ? endTime + equilibrium.maxHoldTime : endTime;
        const auto reached = [&](double t) { return solver.time() >= t - 1e-9 * steps.fem; };
        // The force residuals are means over 1000 to 2000 cycles (on the default finger about
        // 0.02 s): long against the vibrations near the step limit, short against the hold.
        constexpr std::int64_t kWindowCycles = 1000;
        std::optional<coupling::Diagnostics> held;   // the last window end after endTime
        bool heldToEquilibrium = false;
        struct { double overlap = 0, wall = 0; } deepest;   // over the health checks of the run
        try {
            while (!reached(lastTime)) {
                // Only a window that ends after endTime decides: one that holds the ramp's end does not.
                if (hold && held && held->inEquilibrium(equilibrium.tolerance)) {
                    heldToEquilibrium = true;
                    break;
                }
                if (solver.timeStepCheckDue() && solver.updateTimeSteps())
                    std::printf("Time steps shortened to DEM %.4g s, FEM %.4g s: %s\n", steps.dem, steps.fem,
                                solver.stepLimitedByContact() ? "the particles' contacts with the membrane are stiff for its nodes (materialProperties membrane/contact)"
                                                              : "the membrane's stable step fell as it deformed");
                // Land exactly on the next write time, without leaving a sliver of a step.
                const double remaining = std::min(nextWrite, reached(endTime) ? lastTime : endTime) - solver.time();
                double step = steps.fem;
                if (remaining <= step * (1 + 1e-9)) step = remaining;
                else if (remaining < 2 * step) step = 0.5 * remaining;
                solver.advanceCycle(step);
                const auto now = std::chrono::steady_clock::now();
                const bool writeNow = solver.time() >= nextWrite - 1e-9 * steps.fem;
                const bool progressNow = std::chrono::duration<double>(now - lastProgress).count() >= settings.control.progressInterval;
                if (writeNow || progressNow || solver.cycles() % 200 == 0) {
                    const auto d = solver.diagnostics();
                    solver.checkHealth(d);
                    // Windows of whole kWindowCycles intervals (the residuals average over one or
                    // two), and the hold decided only there: progress lines come at wall-clock
                    // times, and a restarted run must end where the uninterrupted one does.
                    if (solver.cycles() % kWindowCycles == 0) {
                        solver.markEquilibriumWindow();
                        if (reached(endTime)) held = d;
                    }
                    deepest.overlap = std::max(deepest.overlap, d.largestOverlapFraction);
                    deepest.wall = std::max(deepest.wall, d.largestWallOverlap);
                    if (writeNow || progressNow) {
                        const double elapsed = std::chrono::duration<double>(now - wallStart).count();
                        const double done = std::min(1.0, (solver.time() - startTime) / (endTime - startTime));
                        // The escape count costs a sweep over every cavity face: at writes only.
                        const std::size_t outside = writeNow ? solver.particlesOutside() : 0;
                        timeLeft.record(solver.time(), solver.cycles() - startCycles, elapsed);
                        const std::string left = reached(endTime) ? std::string("holding for equilibrium")
                                                                  : "left " + duration(timeLeft.secondsLeft(endTime, steps.fem));
                        std::printf("t = %.5g s  cycle %lld  %5.1f%%  %s  E_kin/E_int %.3g  E_kin dem %.3g J fem %.3g J  E_int fem %.3g J  contact %.3g J  "
                                    "FEM balance %.2g  residual fem %.2g dem %.2g  overlap %.3g r  wall %.3g mm  v_max %.3g m/s%s\n",
                                    solver.time(), static_cast<long long>(solver.cycles()), 100 * done, left.c_str(),
                                    d.kineticToInternal(), d.demKinetic, d.femKinetic, d.femInternal, d.contactElastic, d.femBalanceError,
                                    d.membraneResidual, d.particleResidual, d.largestOverlapFraction, 1e3 * d.largestWallOverlap, d.largestParticleSpeed,
                                    writeNow ? ("  outside " + std::to_string(outside)).c_str() : "");
                        std::fflush(stdout);
                        if (outside > 0)
                            throw coupling::SimulationFailure(std::to_string(outside) + " particles have escaped through the membrane by t = "
                                                              + std::to_string(solver.time()) + " s: the contact is too soft or the steps too long for the speeds reached");
                        lastProgress = now;
                    }
                }
                if (writeNow) {
                    writeTimeDirectory(theCase, solver);
                    lastWritten = solver.time();
                    std::printf("Wrote time directory %s\n", core::Case::timeName(solver.time()).c_str());
                    nextWrite += interval;
                }
                if (stopSignal.load()) {
                    writeTimeDirectory(theCase, solver);
                    std::printf("\nStopped by signal %d at t = %g s; wrote time directory %s. Restart with -latestTime.\n", stopSignal.load(), solver.time(),
                                core::Case::timeName(solver.time()).c_str());
                    return 0;
                }
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "\n--> demFemSolver: SIMULATION FAILED at t = %.6g s (cycle %lld)\n    %s\n    The last good time directory is %s.\n\n",
                         solver.time(), static_cast<long long>(solver.cycles()), e.what(),
                         theCase.latestTime() ? theCase.latestTime()->name.c_str() : "none");
            return 3;
        }
        if (solver.time() > lastWritten) writeTimeDirectory(theCase, solver);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        std::printf("\nEnd: t = %g s after %lld FEM and %lld DEM steps in %s wall time\n", solver.time(), static_cast<long long>(solver.cycles()),
                    // (the cycles before a restart counted at today's sub-cycling)
                    static_cast<long long>(startCycles * steps.subCycles + solver.demStepsTaken()),
                    duration(elapsed).c_str());
        if (solver.fem().selectiveMass())
            std::printf("Selective mass scaling: %.1f conjugate-gradient iterations of the mass solve per FEM step\n", solver.fem().meanMassSolveIterations());
        std::printf("Largest overlaps (at the health checks, every 200 cycles): %.3g of a radius, into the membrane %.3g mm\n", deepest.overlap,
                    1e3 * deepest.wall);
        // The residuals that ended the hold, or those over the last 1000 to 2000 cycles.
        const auto final = heldToEquilibrium ? *held : solver.diagnostics();
        const bool balanced = final.inEquilibrium(equilibrium.tolerance);
        std::printf("Equilibrium at t = %g s: membrane out-of-balance force %.3g of its loads and reactions, particles' net force %.3g of their contact forces, "
                    "E_kin/E_int %.3g: %s (tolerance %g)\n",
                    solver.time(), final.membraneResidual, final.particleResidual, final.kineticToInternal(),
                    balanced ? "in equilibrium" : "NOT in equilibrium", equilibrium.tolerance);
        if (!balanced) {
            const bool midRamp = solver.time() < settings.actuation.actuationTime;
            std::printf("Warning: not in equilibrium at the end: %s. Its results are a snapshot of a moving finger, not a quasi-static answer; %s\n",
                        midRamp ? "the run ended during the actuation ramp" : (hold ? "equilibrium/maxHoldTime ran out first" : "the finger is still moving"),
                        midRamp ? "run to the end of the actuation (endTime >= actuationTime)"
                                : "hold it longer (controlDict equilibrium { hold yes; maxHoldTime ...; }) or damp it closer to critical (quasiStatic/membraneDamping)");
        } else if (heldToEquilibrium) {
            std::printf("Equilibrium reached %g s after endTime (held)\n", solver.time() - endTime);
        }
        std::printf("Membrane critical step calibrated %d times (power iterations of 50 x 2 force evaluations)\n",
                    solver.fem().calibrationCount());
        return 0;
    });
}
