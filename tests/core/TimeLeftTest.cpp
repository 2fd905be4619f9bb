// The progress line's time-left estimate (core TimeLeftEstimate) on a run whose step halves
// midway. Reference: the run's own remaining wall time, counted step by step (1 ms per step;
// steps of 1e-5 s to t = 0.5 s, then 5e-6 s to 1 s). The estimate from the elapsed time over the
// done fraction under-reads it by half; the one from the current step and cost is exact here.
#include <cmath>

#include <gtest/gtest.h>

#include "core/TimeLeft.hpp"

using softgrain::core::TimeLeftEstimate;

TEST(TimeLeft, AStepThatHalvesMidwayIsCountedAtItsNewLength)
{
    const double endTime = 1.0, costPerStep = 1e-3;
    TimeLeftEstimate estimate;
    double t = 0, wall = 0, step = 1e-5;
    std::int64_t steps = 0;
    double checkedAt = -1, estimated = 0, elapsedOverDone = 0;
    while (t < endTime - 1e-12) {
        if (t >= 0.5 - 1e-12) step = 5e-6;
        t += step;
        wall += costPerStep;
        ++steps;
        if (steps % 1000 == 0) estimate.record(t, steps, wall);   // a progress line every second
        if (checkedAt < 0 && t >= 0.6) {
            estimate.record(t, steps, wall);
            checkedAt = t;
            estimated = estimate.secondsLeft(endTime, step);
            elapsedOverDone = wall / (t / endTime) * (1 - t / endTime);
        }
    }
    const double truth = (endTime - checkedAt) / 5e-6 * costPerStep;
    std::printf("at t = %.3f s: %.1f s left; estimated %.1f s; elapsed over done fraction %.1f s\n", checkedAt, truth, estimated, elapsedOverDone);
    EXPECT_NEAR(estimated / truth, 1.0, 0.01);
}
