#pragma once
// Traceability: every run appends to <case>/provenance.log what made its results: the date, the
// application, the code version (git describe) and a checksum of every input file it read, so
// any result in the case can be traced to its inputs.
#include <filesystem>
#include <string>
#include <vector>

namespace softgrain::core {

// 64-bit FNV-1a of a file's bytes, as 16 hex digits; "missing" when the file cannot be read.
std::string fileChecksum(const std::filesystem::path& file);

// Appends one record (a header line and one line per input) to <caseRoot>/provenance.log.
void recordProvenance(const std::filesystem::path& caseRoot, const std::string& application, const std::vector<std::filesystem::path>& inputs);

} // namespace softgrain::core
