#pragma once
// The particles' complete state as a binary file, <time>/dem.state: every particle array as
// simulated (masses with density scaling, forces of the last evaluation), the DEM time, and every
// tangential spring, so that a restart continues bit for bit and no contact force jumps.
// (<time>/particles holds the same particles as readable text, with physical masses.)
#include <filesystem>
#include <string>

#include "dem/DemState.hpp"

namespace softgrain::coupling {

void writeDemState(const std::filesystem::path& file, const dem::DemState& state);
// Throws core::InputError for a missing, truncated or foreign file.
dem::DemState readDemState(const std::filesystem::path& file);
// The same from the file's bytes; `file` names it in the messages (the fuzzer feeds bytes).
dem::DemState parseDemState(const std::string& bytes, const std::string& file);

} // namespace softgrain::coupling
