#include "RunReport.hpp"

#include <cmath>
#include <cstdio>

#include "core/TimeLeft.hpp"

namespace softgrain::solvers {

bool holdsForEquilibrium(const coupling::CaseSettings& settings)
{
    return settings.control.equilibrium.hold && settings.control.endTime >= settings.actuation.actuationTime * (1 - 1e-12);
}

void describeRun(const coupling::CaseSettings& settings, const coupling::CoupledSolver& solver)
{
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
                    "inverse mass / %.3g, smooth ones and translation unchanged, %d smoothing passes per step (quasiStatic/selectiveMassScaling)%s\n",
                    q.selectiveMassScaling, 1.0 + reciprocal->beta(), reciprocal->smoothingPasses(),
                    q.selectiveMassBesideConstraints == "scaled"
                        ? "; beside the clamp and the end board too, the free nodes there heavier in a translation with the board "
                          "(quasiStatic/selectiveMassBesideConstraints scaled)"
                    : q.selectiveMassBesideConstraints == "boardMotion"
                        ? "; beside the clamp and the end board too, the board's motions degrees of freedom of the mass "
                          "(quasiStatic/selectiveMassBesideConstraints boardMotion)"
                        : "");
    const double endTime = settings.control.endTime;
    if (solver.time() < endTime) {
        const auto totalCycles = static_cast<long long>(std::ceil((endTime - solver.time()) / steps.fem - 1e-9));   // at the initial steps
        std::printf("End time %g s: %lld FEM steps, %lld DEM steps (the paper: 1e7 steps of 1e-6 s)\n", endTime, totalCycles,
                    totalCycles * steps.subCycles);
    } else {
        // A restart from a time directory written during the equilibrium hold.
        std::printf("End time %g s: already reached at the start time %g s\n", endTime, solver.time());
    }
    const auto& equilibrium = settings.control.equilibrium;
    const bool hold = holdsForEquilibrium(settings);
    if (equilibrium.hold && !hold)
        std::printf("Equilibrium hold off: endTime %g s ends the run during the actuation (actuationTime %g s), before there is a final load to hold\n",
                    endTime, settings.actuation.actuationTime);
    if (hold)
        std::printf("Equilibrium hold: from endTime on, the final load is held until the membrane's and the particles' force residuals are below %g, "
                    "for at most %g s more (controlDict equilibrium)\n\n", equilibrium.tolerance, equilibrium.maxHoldTime);
    else
        std::printf("Equilibrium: force residuals reported against a tolerance of %g (controlDict equilibrium; hold yes holds the load until reached)\n\n",
                    equilibrium.tolerance);
}

void reportEnd(const coupling::CaseSettings& settings, const coupling::CoupledSolver& solver, const TimeLoop& loop)
{
    const auto& steps = solver.timeSteps();
    const auto& equilibrium = settings.control.equilibrium;
    std::printf("\nEnd: t = %g s after %lld FEM and %lld DEM steps in %s wall time\n", solver.time(), static_cast<long long>(solver.cycles()),
                // (the cycles before a restart counted at the current sub-cycling)
                static_cast<long long>(loop.startCycles() * steps.subCycles + solver.demStepsTaken()),
                core::formatDuration(loop.elapsedSeconds()).c_str());
    if (solver.fem().selectiveMass())
        std::printf("Selective mass scaling: %.1f conjugate-gradient iterations of the mass solve per FEM step\n", solver.fem().meanMassSolveIterations());
    std::printf("Largest overlaps (at the health checks, every 200 cycles): %.3g of a radius, into the membrane %.3g mm\n", loop.deepest().overlap,
                1e3 * loop.deepest().wall);
    // The residuals that ended the hold, or those over the last 1000 to 2000 cycles.
    const auto final = loop.heldToEquilibrium() ? *loop.held() : solver.diagnostics();
    const bool balanced = final.inEquilibrium(equilibrium.tolerance);
    std::printf("Equilibrium at t = %g s: membrane out-of-balance force %.3g of its loads and reactions, particles' net force %.3g of their contact forces, "
                "E_kin/E_int %.3g: %s (tolerance %g)\n",
                solver.time(), final.membraneResidual, final.particleResidual, final.kineticToInternal(),
                balanced ? "in equilibrium" : "NOT in equilibrium", equilibrium.tolerance);
    const auto& ringing = loop.ringingInHold();
    if (holdsForEquilibrium(settings) && ringing.windows > 0)
        std::printf("Membrane kinetic energy after endTime: %.3g J averaged over its first equilibrium window, %.3g J over its last (%d windows)\n",
                    ringing.firstWindowKinetic, ringing.lastWindowKinetic, ringing.windows);
    if (!balanced) {
        const bool midRamp = solver.time() < settings.actuation.actuationTime;
        std::printf("Warning: not in equilibrium at the end: %s. Its results are a snapshot of a moving finger, not a quasi-static answer; %s\n",
                    midRamp ? "the run ended during the actuation ramp"
                            : (holdsForEquilibrium(settings) ? "equilibrium/maxHoldTime ran out first" : "the finger is still moving"),
                    midRamp ? "run to the end of the actuation (endTime >= actuationTime)"
                            : "hold it longer (controlDict equilibrium { hold yes; maxHoldTime ...; }) or damp its first mode closer to critical (quasiStatic/membraneDamping and particleDamping together: docs/model.md)");
        // A quarter of the checks: one negative product can be a reversal of slow motion.
        if (ringing.checks > 0 && 4 * ringing.negativeKinetic >= ringing.checks)
            std::printf("Warning: the membrane rings at its stability limit: its kinetic energy (the product of its half-step velocities) was negative "
                        "at %lld of %lld health checks after endTime, so its motion reverses from step to step. Such a mode is not damped out "
                        "while the particles' stiff contacts feed it and keeps the residual up; a smaller timeStep/femSafetyFactor lets it decay "
                        "(docs/model.md, \"Equilibrium\")\n",
                        static_cast<long long>(ringing.negativeKinetic), static_cast<long long>(ringing.checks));
        // Damping removes the membrane's motion under a held load (50 1/s leaves e^-4 of it after 0.08 s):
        // at least half of it left after two more windows is fed, not decaying.
        if (ringing.windows >= 3 && ringing.lastWindowKinetic >= 0.5 * ringing.firstWindowKinetic)
            std::printf("Warning: the membrane's motion does not die out under the held load: its kinetic energy averaged %.3g J over the first "
                        "equilibrium window after endTime and %.3g J over the last (%d windows), where the damping would take it away. "
                        "Something feeds a mode%s\n",
                        ringing.firstWindowKinetic, ringing.lastWindowKinetic, ringing.windows,
                        settings.control.quasiStatic.selectiveMassScaling > 1
                            ? ". With selective mass scaling this was seen on a membrane sucked onto a jammed bed (the vacuum finger), where "
                              "fewer timeStep/subCycles or selectiveMassScaling 1 let it come to rest (docs/stabilityMap.md, \"Selective mass "
                              "scaling on the other drives\")"
                            : "; this check does not know which (docs/model.md, \"Equilibrium\")");
    } else if (loop.heldToEquilibrium()) {
        std::printf("Equilibrium reached %g s after endTime (held)\n", solver.time() - settings.control.endTime);
    }
    std::printf("Membrane critical step calibrated %d times (power iterations of 50 x 2 force evaluations)\n", solver.fem().calibrationCount());
}

} // namespace softgrain::solvers
