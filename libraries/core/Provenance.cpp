#include "core/Provenance.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "core/Application.hpp"

namespace softgrain::core {

std::string fileChecksum(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) return "missing";
    std::uint64_t hash = 1469598103934665603ull;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        for (std::streamsize i = 0; i < in.gcount(); ++i) {
            hash ^= static_cast<unsigned char>(buffer[i]);
            hash *= 1099511628211ull;
        }
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

void recordProvenance(const std::filesystem::path& caseRoot, const std::string& application, const std::vector<std::filesystem::path>& inputs)
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    std::string record = std::string(date) + "  " + application + "  softgrain " + version() + "\n";
    for (const auto& file : inputs) {
        std::error_code ec;
        const auto relative = std::filesystem::relative(file, caseRoot, ec);
        record += "    fnv1a64 " + fileChecksum(file) + "  " + (ec ? file.string() : relative.string()) + "\n";
    }
    // One append of the whole record: concurrent runs of different applications do not interleave lines.
    std::ofstream out(caseRoot / "provenance.log", std::ios::app | std::ios::binary);
    out << record;
}

} // namespace softgrain::core
