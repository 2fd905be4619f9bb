#include "core/TimeLeft.hpp"

#include <algorithm>
#include <cstdio>

namespace softgrain::core {

void TimeLeftEstimate::record(double simulatedTime, std::int64_t steps, double wallSeconds)
{
    if (steps == steps_) return;   // nothing new since the last record
    previousWall_ = wall_;
    previousSteps_ = steps_;
    time_ = simulatedTime;
    steps_ = steps;
    wall_ = wallSeconds;
}

double TimeLeftEstimate::secondsLeft(double endTime, double step) const
{
    if (!(step > 0) || time_ >= endTime || steps_ <= previousSteps_) return 0.0;
    const double costPerStep = (wall_ - previousWall_) / static_cast<double>(steps_ - previousSteps_);
    return std::max(0.0, (endTime - time_) / step * costPerStep);
}

std::string formatDuration(double seconds)
{
    char text[32];
    if (seconds < 120) std::snprintf(text, sizeof text, "%.0f s", seconds);
    else if (seconds < 7200) std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
    else std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
    return text;
}

} // namespace softgrain::core
