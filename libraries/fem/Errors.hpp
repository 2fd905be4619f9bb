#pragma once
// What the solver throws when a run cannot go on; the message says what happened and what to try.
#include <stdexcept>

namespace softgrain::fem {

struct SimulationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// An element with det F <= 0 (turned inside out).
struct InvertedElementError : SimulationError {
    using SimulationError::SimulationError;
};
// Energy growing out of balance, or a NaN: the time step is above the stability limit.
struct InstabilityError : SimulationError {
    using SimulationError::SimulationError;
};

} // namespace softgrain::fem
