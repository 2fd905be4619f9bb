#include "core/RunStart.hpp"

#include <system_error>

#include "core/InputError.hpp"

namespace softgrain::core {

RunStart chooseRunStart(const Case& theCase, const Dictionary& control, bool latestTimeOption)
{
    static const std::vector<std::string> startChoices{"startTime", "latestTime"};
    std::string startFrom = control.getChoiceOrDefault("startFrom", startChoices, "startTime");
    if (latestTimeOption) startFrom = "latestTime";
    RunStart run;
    if (startFrom == "latestTime") {
        const auto latest = theCase.latestTime();
        if (!latest) throw InputError({theCase.root().string(), 0}, "startFrom", "no time directory to start from: run packParticles first");
        run.start = *latest;
    } else {
        const std::string wanted = control.found("startTime") ? Case::timeName(control.get<double>("startTime")) : "0";
        try {
            run.start = theCase.findTime(wanted);
        } catch (const InputError&) {
            std::string available;
            for (const auto& t : theCase.times()) available += (available.empty() ? "" : ", ") + t.name;
            throw control.error(control.found("startTime") ? "startTime" : "startFrom",
                                "no time directory '" + wanted + "'; available: " + (available.empty() ? "none (run packParticles first)" : available));
        }
    }
    for (const auto& t : theCase.times())
        if (t.value > run.start.value) run.later.push_back(t);
    return run;
}

std::string RunStart::laterDescription() const
{
    std::string names = std::to_string(later.size()) + (later.size() == 1 ? " time directory" : " time directories") + " later than " + start.name + " (";
    for (std::size_t i = 0; i < later.size(); ++i) {
        if (i == 5 && later.size() > 6) { names += ", ... " + later.back().name; break; }
        names += (i ? ", " : "") + later[i].name;
    }
    return names + ")";
}

void RunStart::refuseOverwrite(const Case& theCase, bool overwrite) const
{
    if (later.empty() || overwrite) return;
    std::error_code error;
    throw InputError({std::filesystem::absolute(theCase.root(), error).lexically_normal().string(), 0}, "-overwrite",
                     "a run from the start time " + start.name + " would overwrite the " + laterDescription()
                         + ". Give -overwrite to remove them and run again, -latestTime (or startFrom latestTime) to continue from "
                         + later.back().name + ", or move them away");
}

void RunStart::removeLater(const Case& theCase) const
{
    for (const auto& t : later) theCase.removeTime(t.name);
}

} // namespace softgrain::core
