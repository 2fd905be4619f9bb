#include "core/ArgList.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "core/InputError.hpp"
#include "core/Suggest.hpp"

namespace softgrain::core {
namespace {

std::vector<OptionSpec> allOptions(const AppInfo& info)
{
    std::vector<OptionSpec> options = {
        {"case", "DIR", "case directory (default: the current directory)"},
        {"help", "", "print this usage and exit"},
    };
    if (info.selectsTimes) {
        options.push_back({"time", "LIST", "times to process: comma-separated values and ranges, e.g. '0.5,1:2'"});
        options.push_back({"latestTime", "", "process only the latest time directory"});
    }
    options.insert(options.end(), info.options.begin(), info.options.end());
    return options;
}

bool parseNumber(const std::string& text, double& value)
{
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

} // namespace

ArgList::ArgList(int argc, const char* const* argv, const AppInfo& info) : info_(info)
{
    const auto options = allOptions(info);
    for (int i = 1; i < argc; ++i) {
        std::string word = argv[i];
        if (word.size() < 2 || word[0] != '-')
            throw InputError({"command line", 0}, word, "unexpected argument (options start with '-'); see -help");
        word = word.substr(word[1] == '-' ? 2 : 1);
        const auto spec = std::find_if(options.begin(), options.end(), [&](const OptionSpec& o) { return o.name == word; });
        if (spec == options.end()) {
            std::vector<std::string> names;
            for (const auto& o : options) names.push_back("-" + o.name);
            std::string message = "unknown option";
            if (const auto near = nearestName("-" + word, names)) message += "; did you mean '" + *near + "'?";
            else message += '.';
            throw InputError({"command line", 0}, "-" + word, message + " Valid options: " + joinSorted(names));
        }
        std::string value;
        if (!spec->argument.empty()) {
            if (i + 1 >= argc) throw InputError({"command line", 0}, "-" + word, "expects an argument " + spec->argument);
            value = argv[++i];
        }
        if (word == "help") help_ = true;
        else if (word == "case") case_ = value;
        else values_[word] = value;
    }
    if (found("time") && found("latestTime"))
        throw InputError({"command line", 0}, "-time", "give either -time or -latestTime, not both");
}

std::string ArgList::usage() const
{
    std::ostringstream out;
    out << "Usage: " << info_.name << " [OPTIONS]\n\n" << info_.description << "\n\nOptions:\n";
    for (const auto& o : allOptions(info_)) {
        std::string head = "  -" + o.name + (o.argument.empty() ? "" : " " + o.argument);
        if (head.size() < 24) head.resize(24, ' ');
        else head += "  ";
        out << head << o.help << '\n';
    }
    return out.str();
}

std::string ArgList::get(const std::string& option) const
{
    const auto it = values_.find(option);
    if (it == values_.end()) throw InputError({"command line", 0}, "-" + option, "option is required here");
    return it->second;
}

std::string ArgList::getOrDefault(const std::string& option, const std::string& fallback) const
{
    const auto it = values_.find(option);
    return it == values_.end() ? fallback : it->second;
}

double ArgList::getDouble(const std::string& option) const
{
    const std::string text = get(option);
    double value = 0;
    if (!parseNumber(text, value)) throw InputError({"command line", 0}, "-" + option, "expected a number, found '" + text + "'");
    return value;
}

std::vector<TimeDirectory> ArgList::selectTimes(const Case& theCase) const
{
    const auto all = theCase.times();
    std::error_code ec;
    if (all.empty()) throw InputError({std::filesystem::absolute(theCase.root(), ec).lexically_normal().string(), 0}, "", "the case has no time directories");
    if (found("latestTime")) return {all.back()};
    if (!found("time")) return all;

    std::vector<TimeDirectory> chosen;
    std::stringstream list(get("time"));
    std::string item;
    while (std::getline(list, item, ',')) {
        const auto colon = item.find(':');
        if (colon == std::string::npos) {
            chosen.push_back(theCase.findTime(item));
            continue;
        }
        double low = -1e300, high = 1e300;
        const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
        if ((!a.empty() && !parseNumber(a, low)) || (!b.empty() && !parseNumber(b, high)))
            throw InputError({"command line", 0}, "-time", "expected a range like 0.5:2, found '" + item + "'");
        bool any = false;
        for (const auto& t : all)
            if (t.value >= low && t.value <= high) { chosen.push_back(t); any = true; }
        if (!any) throw InputError({"command line", 0}, "-time", "no time directory in the range '" + item + "'");
    }
    std::sort(chosen.begin(), chosen.end(), [](const auto& x, const auto& y) { return x.value < y.value; });
    chosen.erase(std::unique(chosen.begin(), chosen.end(), [](const auto& x, const auto& y) { return x.name == y.name; }), chosen.end());
    return chosen;
}

} // namespace softgrain::core
