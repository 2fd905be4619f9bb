#pragma once
// The membrane solver's complete state as a binary file, <time>/fem.state, so that a restart
// continues bit for bit: positions and half-step velocities, last loads, element rotations of
// the hourglass frame, eigenstrain history, rigid bodies, energy account.
#include <filesystem>
#include <string>

#include "fem/ExplicitSolver.hpp"

namespace softgrain::coupling {

void writeFemState(const std::filesystem::path& file, const fem::SolverState& state);
// Throws core::InputError for a missing, truncated or foreign file.
fem::SolverState readFemState(const std::filesystem::path& file);
// The same from the file's bytes; `file` names it in the messages (the fuzzer feeds bytes).
fem::SolverState parseFemState(const std::string& bytes, const std::string& file);

} // namespace softgrain::coupling
