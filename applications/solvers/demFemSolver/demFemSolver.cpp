// demFemSolver: the coupled DEM-FEM solver for a particle-filled soft finger.
//
// Description
//     Reads constant/membrane.msh (gripperMesh), the particles of the start time directory
//     (packParticles writes 0/), constant/{materialProperties, contactProperties,
//     actuationProperties} and system/controlDict, and actuates the finger: shrinkage (membrane
//     eigenstrain), expansion (growing particles), pneumatic or vacuum (chamber pressure). With
//     constant/objectProperties a rigid object meets the membrane (a gripper's grasp; its force
//     history goes to postProcessing/demFemSolver/<startTime>/objectForce.dat). Writes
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
#include <csignal>
#include <cstdio>

#include "RunReport.hpp"
#include "StartState.hpp"
#include "TimeDirectories.hpp"
#include "TimeLoop.hpp"
#include "RunHistory.hpp"
#include "core/Application.hpp"
#include "core/CaseLock.hpp"
#include "core/RunStart.hpp"
#include "coupling/CaseSettings.hpp"
#include "mesh/MshReader.hpp"

using namespace softgrain;

namespace {
// The one piece of process-wide state: a signal handler can only talk through a flag.
std::atomic<int> stopSignal{0};
extern "C" void requestStop(int signal) { stopSignal.store(signal); }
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

        // 1. Settings, start time, mesh. Nothing is overwritten silently: results after the start
        //    time stay unless asked for.
        const auto settings = coupling::readCaseSettings(theCase);
        const core::RunStart run = core::chooseRunStart(theCase, settings.controlDict, args.found("latestTime"));
        run.refuseOverwrite(theCase, args.found("overwrite"));
        const auto mshFile = theCase.constant("membrane.msh");
        const auto mesh = mesh::readMsh(mshFile);
        mesh::requireFaceGroups(mesh, mshFile, {"fixed", "tip", "chamber1"});
        std::printf("Mesh: %zu nodes, %zu hexahedra\n", mesh.nodes.size(), mesh.hexes.size());

        // 2. The solver, from the start time's particles (and, on a restart, its full state).
        const auto solver = solvers::startSolver(theCase, settings, mesh, run);

        // 3. The time steps and quasi-static knobs, stated.
        solvers::describeRun(settings, *solver);

        // 4. -overwrite: the later results go only now, when every input has been read and checked.
        run.removeLater(theCase);
        if (!run.later.empty()) std::printf("Removed the %s (-overwrite)\n\n", run.laterDescription().c_str());
        if (run.start.value == 0) solvers::completeStartDirectory(theCase, mesh);

        // 5. The time loop, recording the tip every few steps; a signal writes the state and stops.
        std::signal(SIGINT, requestStop);
        std::signal(SIGTERM, requestStop);
        solvers::RunHistory history(theCase, mesh, run.start.name, solver->object() != nullptr, solver->objectLoad().parts.size());
        history.record(*solver);
        solvers::TimeLoop loop(theCase, settings, *solver, run.start.value, solvers::holdsForEquilibrium(settings), stopSignal, history);
        switch (loop.run()) {
        case solvers::TimeLoop::Outcome::failed: return 3;
        case solvers::TimeLoop::Outcome::stopped: return 0;
        case solvers::TimeLoop::Outcome::finished: break;
        }

        // 6. The summary: steps, wall time, overlaps, equilibrium.
        solvers::reportEnd(settings, *solver, loop);
        return 0;
    });
}
