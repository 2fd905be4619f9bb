#pragma once
// Command-line arguments shared by every application: -case DIR, -help, the time selection
// (-time LIST, -latestTime) for applications that read time directories, and each application's
// own options.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/Case.hpp"

namespace softgrain::core {

struct OptionSpec {
    std::string name;      // without the leading '-'
    std::string argument;  // empty for a switch
    std::string help;
};

struct AppInfo {
    std::string name;
    std::string description;
    std::vector<OptionSpec> options;
    bool selectsTimes = false;   // accepts -time and -latestTime
};

class ArgList {
public:
    // Throws InputError for an unknown option or a missing argument.
    ArgList(int argc, const char* const* argv, const AppInfo& info);

    bool helpRequested() const { return help_; }
    std::string usage() const;

    const std::filesystem::path& casePath() const { return case_; }
    bool found(const std::string& option) const { return values_.count(option) > 0; }
    std::string get(const std::string& option) const;
    std::string getOrDefault(const std::string& option, const std::string& fallback) const;
    double getDouble(const std::string& option) const;

    // The times selected by -time/-latestTime (all times when neither is given).
    std::vector<TimeDirectory> selectTimes(const Case& theCase) const;

private:
    const AppInfo& info_;
    std::filesystem::path case_ = ".";
    bool help_ = false;
    std::map<std::string, std::string> values_;
};

} // namespace softgrain::core
