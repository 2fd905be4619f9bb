#pragma once
// The wall-clock time a run has left: the simulated time still to go at the step now in use,
// times what a step costs now. The run's elapsed time over its done fraction assumes the step
// and the cost per step it started with; a membrane's stable step falls as it deforms (on the
// 288 mm finger it fell to a third), so that estimate under-read badly ("left 2.3 min" at 71 %
// after 15 min of wall time).
#include <cstdint>
#include <string>

namespace softgrain::core {

class TimeLeftEstimate {
public:
    // At a progress line: the simulated time, the steps taken and the wall-clock seconds since the
    // run started.
    void record(double simulatedTime, std::int64_t steps, double wallSeconds);
    // Seconds left to simulated time `endTime` at step `step`, at the cost per step between the
    // last two records (the first record: since the start). 0 at or past endTime.
    [[nodiscard]] double secondsLeft(double endTime, double step) const;

private:
    double time_ = 0, wall_ = 0, previousWall_ = 0;
    std::int64_t steps_ = 0, previousSteps_ = 0;
};

// A wall-clock duration as a progress line prints it: "45 s", "6.2 min", "1.3 h".
std::string formatDuration(double seconds);

} // namespace softgrain::core
