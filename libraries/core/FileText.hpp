#pragma once
// A whole file's bytes, read at once (dictionaries, restart states, a file edited in place).
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace softgrain::core {

// The file's bytes, or nothing when it cannot be opened (the caller names what it wanted).
inline std::optional<std::string> readFileText(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

} // namespace softgrain::core
