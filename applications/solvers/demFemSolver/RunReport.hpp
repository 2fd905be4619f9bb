#pragma once
// What a coupled run states about itself: before the time loop, its time steps, quasi-static
// knobs, end time and equilibrium hold; after it, its steps and wall time, deepest overlaps and
// whether it ended in equilibrium (with what to do when not).
#include "TimeLoop.hpp"
#include "coupling/CaseSettings.hpp"
#include "coupling/CoupledSolver.hpp"

namespace softgrain::solvers {

// Whether the run holds its final load for equilibrium: asked for (controlDict equilibrium/hold),
// and the run reaches the end of the actuation (one that ends during the ramp, a pipeline check
// or a look at the start, has no final load to hold).
[[nodiscard]] bool holdsForEquilibrium(const coupling::CaseSettings& settings);

void describeRun(const coupling::CaseSettings& settings, const coupling::CoupledSolver& solver);

void reportEnd(const coupling::CaseSettings& settings, const coupling::CoupledSolver& solver, const TimeLoop& loop);

} // namespace softgrain::solvers
