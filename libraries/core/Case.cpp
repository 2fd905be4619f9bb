#include "core/Case.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <unistd.h>

#include "core/InputError.hpp"

namespace softgrain::core {

Case::Case(std::filesystem::path root) : root_(std::move(root))
{
    if (!std::filesystem::is_directory(root_))
        throw InputError({root_.string(), 0}, "-case", "is not a directory (the case directory must exist)");
}

std::vector<TimeDirectory> Case::times() const
{
    std::vector<TimeDirectory> found;
    for (const auto& item : std::filesystem::directory_iterator(root_)) {
        if (!item.is_directory()) continue;
        const std::string name = item.path().filename().string();
        double value = 0;
        const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
        if (ec == std::errc() && end == name.data() + name.size()) found.push_back({value, name});
    }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    return found;
}

std::optional<TimeDirectory> Case::latestTime() const
{
    const auto all = times();
    if (all.empty()) return std::nullopt;
    return all.back();
}

TimeDirectory Case::findTime(const std::string& name) const
{
    const auto all = times();
    double wanted = 0;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), wanted);
    if (ec == std::errc() && end == name.data() + name.size())
        for (const auto& t : all)
            if (t.name == name || t.value == wanted) return t;
    std::string available;
    for (const auto& t : all) available += (available.empty() ? "" : ", ") + t.name;
    throw InputError({root_.string(), 0}, "-time",
                     "no time directory '" + name + "'; available: " + (available.empty() ? "none" : available));
}

std::string Case::timeName(double value)
{
    char buffer[64];
    for (int precision = 1; precision <= 12; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
        double back = 0;
        std::from_chars(buffer, buffer + std::char_traits<char>::length(buffer), back);
        if (back == value) break;
    }
    return buffer;
}

void Case::writeTime(const std::string& name, const std::function<void(const std::filesystem::path&)>& write) const
{
    namespace fs = std::filesystem;
    const std::string tag = std::to_string(::getpid());
    const fs::path target = root_ / name;
    const fs::path temporary = root_ / ("." + name + ".writing-" + tag);
    const fs::path previous = root_ / ("." + name + ".previous-" + tag);
    fs::remove_all(temporary);
    fs::create_directories(temporary);
    try {
        write(temporary);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(temporary, ignored);
        throw;
    }
    if (fs::exists(target)) {
        fs::rename(target, previous);
        fs::rename(temporary, target);
        fs::remove_all(previous);
    } else {
        fs::rename(temporary, target);
    }
}

} // namespace softgrain::core
