#pragma once
// The membrane solver's complete state as a binary file, <time>/fem.state, so that a restart
// continues bit for bit: positions and half-step velocities, last loads, element rotations of
// the hourglass frame, eigenstrain history, rigid bodies, energy account.
#include <filesystem>

#include "fem/ExplicitSolver.hpp"

namespace softgrain::coupling {

void writeFemState(const std::filesystem::path& file, const fem::SolverState& state);
// Throws core::InputError for a missing, truncated or foreign file.
fem::SolverState readFemState(const std::filesystem::path& file);

} // namespace softgrain::coupling
