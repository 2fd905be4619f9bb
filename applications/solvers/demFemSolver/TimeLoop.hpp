#pragma once
// The coupled run's time loop: advances the solver to endTime or, holding the final load, until
// its force residuals are below the tolerance (at most maxHoldTime after endTime), landing
// exactly on every write time. Health checks every 200 cycles and at each progress line;
// equilibrium windows of 1000 cycles; a progress line every progressInterval of wall-clock time
// and at each write; a stop signal writes the state and ends the run cleanly.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>

#include "core/Case.hpp"
#include "core/TimeLeft.hpp"
#include "coupling/CaseSettings.hpp"
#include "RunHistory.hpp"
#include "coupling/CoupledSolver.hpp"

namespace softgrain::solvers {

class TimeLoop {
public:
    enum class Outcome {
        finished,   // endTime reached, or equilibrium while holding, or maxHoldTime run out
        stopped,    // a signal: the state written, restart with -latestTime
        failed,     // a simulation failure, reported on stderr; the last good time directory kept
    };
    struct Deepest {
        double overlap = 0, wall = 0;   // the largest overlaps over the run's health checks
    };

    // startValue: the start time directory's value (the write grid counts from it); hold: whether
    // the final load is held for equilibrium past endTime; stopSignal: set by a signal handler;
    // history: the tip's record, kept every RunHistory::kCycles and written with every time
    // directory and at the end.
    TimeLoop(const core::Case& theCase, const coupling::CaseSettings& settings, coupling::CoupledSolver& solver, double startValue, bool hold,
             const std::atomic<int>& stopSignal, RunHistory& history);

    // Runs the loop; on `finished` the final state is written if the last write was earlier.
    Outcome run();

    // After run(): what the summary reports.
    [[nodiscard]] double elapsedSeconds() const;
    [[nodiscard]] std::int64_t startCycles() const { return startCycles_; }
    [[nodiscard]] bool heldToEquilibrium() const { return heldToEquilibrium_; }
    // The residuals that ended the hold (the last window end after endTime), if any.
    [[nodiscard]] const std::optional<coupling::Diagnostics>& held() const { return held_; }
    [[nodiscard]] const Deepest& deepest() const { return deepest_; }
    // Health checks after endTime (those every 200 cycles), and those of them at which the
    // membrane's kinetic energy (the product of its half-step velocities, ExplicitSolver) was
    // negative: its motion then reverses from one step to the next, a mode at the stability limit
    // ringing, which no damping of the hold removes while something (the particles' stiff
    // contacts) keeps feeding it.
    // Also the membrane's mean kinetic energy over the first and the latest equilibrium window
    // after endTime (the latest: the checks since the last window's end, at the run's end):
    // under the held load the damping takes it away, so one that has not fallen from the first
    // window to the last is being fed (a mode the coupling drives).
    struct Ringing {
        std::int64_t checks = 0, negativeKinetic = 0;
        int windows = 0;   // equilibrium windows ended after endTime
        double firstWindowKinetic = 0, lastWindowKinetic = 0;   // J
    };
    [[nodiscard]] const Ringing& ringingInHold() const { return ringing_; }

private:
    bool reached(double t) const;
    // Ends a window of the membrane's kinetic energy after endTime (ringing_), if it has checks.
    void closeKineticWindow();
    void printProgress(const coupling::Diagnostics& d, bool writeNow, std::chrono::steady_clock::time_point now);

    const core::Case& case_;
    const coupling::CaseSettings& settings_;
    coupling::CoupledSolver& solver_;
    const std::atomic<int>& stopSignal_;
    RunHistory& history_;
    const bool hold_;
    const double endTime_, lastTime_;
    const double startTime_;   // the solver's time at the start
    const std::int64_t startCycles_;
    std::chrono::steady_clock::time_point wallStart_, lastProgress_;
    double nextWrite_, lastWritten_;
    core::TimeLeftEstimate timeLeft_;
    std::optional<coupling::Diagnostics> held_;
    bool heldToEquilibrium_ = false;
    Deepest deepest_;
    Ringing ringing_;
    double windowKineticSum_ = 0;   // the membrane's kinetic energy summed over this window's checks after endTime
    int windowChecks_ = 0;
};

} // namespace softgrain::solvers
