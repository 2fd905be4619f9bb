#include "TimeLoop.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "TimeDirectories.hpp"

namespace softgrain::solvers {

namespace {
// The force residuals are means over 1000 to 2000 cycles (on the default finger about 0.02 s):
// long against the vibrations near the step limit, short against the hold.
constexpr std::int64_t kWindowCycles = 1000;
} // namespace

TimeLoop::TimeLoop(const core::Case& theCase, const coupling::CaseSettings& settings, coupling::CoupledSolver& solver, double startValue, bool hold,
                   const std::atomic<int>& stopSignal, RunHistory& history)
    : case_(theCase), settings_(settings), solver_(solver), stopSignal_(stopSignal), history_(history), hold_(hold), endTime_(settings.control.endTime),
      // The run ends at endTime or, holding for equilibrium, once it is reached after endTime
      // (checked with the health checks), at the latest maxHoldTime later.
      lastTime_(hold ? endTime_ + settings.control.equilibrium.maxHoldTime : endTime_), startTime_(solver.time()), startCycles_(solver.cycles()),
      wallStart_(std::chrono::steady_clock::now()), lastProgress_(wallStart_),
      // Writes every interval counted from the start time (after a restart from a time a SIGTERM
      // wrote, that grid is shifted; bendingStiffness relies on counting from its start).
      nextWrite_(startValue + settings.control.writeInterval), lastWritten_(startValue)
{
}

bool TimeLoop::reached(double t) const { return solver_.time() >= t - 1e-9 * solver_.timeSteps().fem; }

double TimeLoop::elapsedSeconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count(); }

TimeLoop::Outcome TimeLoop::run()
{
    const auto& steps = solver_.timeSteps();
    const auto& equilibrium = settings_.control.equilibrium;
    try {
        while (!reached(lastTime_)) {
            // Only a window that ends after endTime decides: one that holds the ramp's end does not.
            if (hold_ && held_ && held_->inEquilibrium(equilibrium.tolerance)) {
                heldToEquilibrium_ = true;
                break;
            }
            if (solver_.timeStepCheckDue() && solver_.updateTimeSteps())
                std::printf("Time steps shortened to DEM %.4g s, FEM %.4g s: %s\n", steps.dem, steps.fem,
                            solver_.stepLimitedByContact() ? "the particles' contacts with the membrane are stiff for its nodes (materialProperties membrane/contact)"
                                                           : "the membrane's stable step fell as it deformed");
            // Land exactly on the next write time, without leaving a sliver of a step.
            const double remaining = std::min(nextWrite_, reached(endTime_) ? lastTime_ : endTime_) - solver_.time();
            double step = steps.fem;
            if (remaining <= step * (1 + 1e-9)) step = remaining;
            else if (remaining < 2 * step) step = 0.5 * remaining;
            solver_.advanceCycle(step);
            if (solver_.cycles() % RunHistory::kCycles == 0) history_.record(solver_);
            const auto now = std::chrono::steady_clock::now();
            const bool writeNow = solver_.time() >= nextWrite_ - 1e-9 * steps.fem;
            const bool progressNow = std::chrono::duration<double>(now - lastProgress_).count() >= settings_.control.progressInterval;
            if (writeNow || progressNow || solver_.cycles() % 200 == 0) {
                const auto d = solver_.diagnostics();
                solver_.checkHealth(d);
                // Only the checks every 200 cycles: those at progress lines come at wall-clock times
                // and would make the counts and means depend on the machine's speed. A negative
                // product (a reversal at the step limit, which the count reports) adds none to the mean.
                if (reached(endTime_) && solver_.cycles() % 200 == 0) {
                    ++ringing_.checks;
                    if (d.femKinetic < 0) ++ringing_.negativeKinetic;
                    windowKineticSum_ += std::max(0.0, d.femKinetic);
                    ++windowChecks_;
                }
                // Windows of whole kWindowCycles intervals of the run's cycle count (the residuals
                // average over one or two), and the hold decided only there: progress lines come at
                // wall-clock times. (A restart's means begin at the restored state: the marks are
                // not saved, so a restart during the hold may end it at another window.)
                if (solver_.cycles() % kWindowCycles == 0) {
                    solver_.markEquilibriumWindow();
                    if (reached(endTime_)) held_ = d;
                    closeKineticWindow();
                }
                deepest_.overlap = std::max(deepest_.overlap, d.largestOverlapFraction);
                deepest_.wall = std::max(deepest_.wall, d.largestWallOverlap);
                if (writeNow || progressNow) printProgress(d, writeNow, now);
            }
            if (writeNow) {
                history_.record(solver_);
                history_.write();
                writeTimeDirectory(case_, solver_);
                lastWritten_ = solver_.time();
                std::printf("Wrote time directory %s\n", core::Case::timeName(solver_.time()).c_str());
                nextWrite_ += settings_.control.writeInterval;
            }
            if (stopSignal_.load()) {
                history_.record(solver_);
                history_.write();
                writeTimeDirectory(case_, solver_);
                std::printf("\nStopped by signal %d at t = %g s; wrote time directory %s. Restart with -latestTime.\n", stopSignal_.load(), solver_.time(),
                            core::Case::timeName(solver_.time()).c_str());
                return Outcome::stopped;
            }
        }
    } catch (const std::exception& e) {
        // The tip's record up to the last recorded cycle; a failure to write it (the disk that
        // stopped the run may be full) must not hide the run's own failure.
        try {
            history_.write();
        } catch (const std::exception& writeError) {
            std::fprintf(stderr, "Warning: the tip's record was not written: %s\n", writeError.what());
        }
        std::fprintf(stderr, "\n--> demFemSolver: SIMULATION FAILED at t = %.6g s (cycle %lld)\n    %s\n    The last good time directory is %s.\n\n",
                     solver_.time(), static_cast<long long>(solver_.cycles()), e.what(),
                     case_.latestTime() ? case_.latestTime()->name.c_str() : "none");
        return Outcome::failed;
    }
    // A window that ended on the run's last cycle, at maxHoldTime, is not looked at in the loop.
    if (hold_ && held_ && held_->inEquilibrium(equilibrium.tolerance)) heldToEquilibrium_ = true;
    closeKineticWindow();   // the checks since the last window's end: the latest motion
    history_.record(solver_);
    history_.write();
    if (solver_.time() > lastWritten_) writeTimeDirectory(case_, solver_);
    return Outcome::finished;
}

void TimeLoop::closeKineticWindow()
{
    if (windowChecks_ == 0) return;
    ringing_.lastWindowKinetic = windowKineticSum_ / windowChecks_;
    if (ringing_.windows++ == 0) ringing_.firstWindowKinetic = ringing_.lastWindowKinetic;
    windowKineticSum_ = 0;
    windowChecks_ = 0;
}

void TimeLoop::printProgress(const coupling::Diagnostics& d, bool writeNow, std::chrono::steady_clock::time_point now)
{
    const auto& steps = solver_.timeSteps();
    const double elapsed = std::chrono::duration<double>(now - wallStart_).count();
    // A restart during the equilibrium hold starts at or after endTime: the actuation is all done.
    const double done = endTime_ > startTime_ ? std::min(1.0, (solver_.time() - startTime_) / (endTime_ - startTime_)) : 1.0;
    // The escape count costs a sweep over every cavity face: at writes only.
    const std::size_t outside = writeNow ? solver_.particlesOutside() : 0;
    timeLeft_.record(solver_.time(), solver_.cycles() - startCycles_, elapsed);
    const std::string left = reached(endTime_) ? std::string("holding for equilibrium")
                                               : "left " + core::formatDuration(timeLeft_.secondsLeft(endTime_, steps.fem));
    std::printf("t = %.5g s  cycle %lld  %5.1f%%  %s  E_kin/E_int %.3g  E_kin dem %.3g J fem %.3g J  E_int fem %.3g J  contact %.3g J  "
                "FEM balance %.2g  residual fem %.2g dem %.2g  overlap %.3g r  wall %.3g mm  v_max %.3g m/s%s\n",
                solver_.time(), static_cast<long long>(solver_.cycles()), 100 * done, left.c_str(),
                d.kineticToInternal(), d.demKinetic, d.femKinetic, d.femInternal, d.contactElastic, d.femBalanceError,
                d.membraneResidual, d.particleResidual, d.largestOverlapFraction, 1e3 * d.largestWallOverlap, d.largestParticleSpeed,
                writeNow ? ("  outside " + std::to_string(outside)).c_str() : "");
    std::fflush(stdout);
    if (outside > 0)
        throw coupling::SimulationFailure(std::to_string(outside) + " particles have escaped through the membrane by t = "
                                          + std::to_string(solver_.time()) + " s: the contact is too soft or the steps too long for the speeds reached");
    lastProgress_ = now;
}

} // namespace softgrain::solvers
