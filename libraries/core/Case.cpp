#include "core/Case.hpp"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <unistd.h>

#include "core/AtomicFile.hpp"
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
    // The case by its absolute path: "." alone would not say which case was meant.
    std::error_code error;
    throw InputError({std::filesystem::absolute(root_, error).lexically_normal().string(), 0}, "-time",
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

namespace {

// What a writer killed inside writeTime (SIGKILL, power loss) leaves: `.<name>.writing-<pid>`, an
// incomplete copy, is removed; `.<name>.previous-<pid>` is the last complete <name> when the kill
// fell between writeTime's two renames, and goes back into place where <name> is missing.
// Leftovers of a process that still runs are not touched.
void recoverInterruptedWrites(const std::filesystem::path& root)
{
    namespace fs = std::filesystem;
    struct Leftover { fs::path path; fs::path target; bool previous; };
    std::vector<Leftover> leftovers;
    std::error_code ec;
    for (const auto& item : fs::directory_iterator(root, ec)) {
        const std::string file = item.path().filename().string();
        if (file.size() < 2 || file[0] != '.') continue;
        for (const std::string marker : {".writing-", ".previous-"}) {
            const auto at = file.rfind(marker);
            if (at == std::string::npos || at < 2) continue;
            long pid = 0;
            const char* first = file.data() + at + marker.size();
            const char* last = file.data() + file.size();
            const auto [end, error] = std::from_chars(first, last, pid);
            if (error != std::errc() || end != last || pid <= 0) continue;
            if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue;   // its writer runs
            leftovers.push_back({item.path(), root / file.substr(1, at - 1), marker == ".previous-"});
        }
    }
    // Restore first, so that a stale partial copy of the same name never wins over it.
    std::stable_partition(leftovers.begin(), leftovers.end(), [](const Leftover& l) { return l.previous; });
    for (const auto& l : leftovers) {
        if (l.previous && !fs::exists(l.target, ec)) fs::rename(l.path, l.target, ec);
        else fs::remove_all(l.path, ec);
    }
}

} // namespace

void Case::writeTime(const std::string& name, const std::function<void(const std::filesystem::path&)>& write) const
{
    namespace fs = std::filesystem;
    recoverInterruptedWrites(root_);
    const std::string tag = std::to_string(::getpid());
    const fs::path target = root_ / name;
    // Names built by appending: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
    const auto hidden = [&](const char* kind) { return root_ / std::string(1, '.').append(name).append(kind).append(tag); };
    const fs::path temporary = hidden(".writing-");
    const fs::path previous = hidden(".previous-");
    fs::remove_all(temporary);
    fs::create_directories(temporary);
    try {
        write(temporary);
        // Every file's data on the disk before the directory gets its name, whoever wrote the
        // files (a file written atomically is synced already; a second fsync of it costs little).
        syncTree(temporary);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(temporary, ignored);
        throw;
    }
    if (fs::exists(target)) {
        fs::rename(target, previous);
        fs::rename(temporary, target);
        syncDirectory(root_);
        fs::remove_all(previous);
    } else {
        fs::rename(temporary, target);
        syncDirectory(root_);
    }
}

void Case::removeTime(const std::string& name) const
{
    namespace fs = std::filesystem;
    recoverInterruptedWrites(root_);
    // Out of sight first, under the name of a half-written copy: if the removal is interrupted,
    // what is left is not a time directory, and the next writeTime clears it away.
    const fs::path hidden = root_ / std::string(1, '.').append(name).append(".writing-").append(std::to_string(::getpid()));
    fs::remove_all(hidden);
    fs::rename(root_ / name, hidden);
    syncDirectory(root_);
    fs::remove_all(hidden);
}

} // namespace softgrain::core
