#pragma once
// Where a run starts: the time directory named by controlDict (startFrom startTime | latestTime,
// startTime) or by -latestTime, and the time directories after it, which a run from there would
// overwrite. Nothing is overwritten silently: a run over later results is refused unless asked.
#include <string>
#include <vector>

#include "core/Case.hpp"
#include "core/Dictionary.hpp"

namespace softgrain::core {

struct RunStart {
    TimeDirectory start{0.0, "0"};
    std::vector<TimeDirectory> later;   // the time directories after start

    // "3 time directories later than 0 (0.0002, 0.0004, 0.0006)", the first six and the last.
    [[nodiscard]] std::string laterDescription() const;
    // Throws InputError (naming the case and -overwrite, and the ways out) when there are later
    // time directories and overwrite is not given.
    void refuseOverwrite(const Case& theCase, bool overwrite) const;
    // Removes the later time directories (-overwrite, once every input has been read and checked).
    void removeLater(const Case& theCase) const;
};

// Reads startFrom and startTime from control; -latestTime (latestTimeOption) overrides startFrom.
// Throws InputError naming the keyword and the available times when the start does not exist.
RunStart chooseRunStart(const Case& theCase, const Dictionary& control, bool latestTimeOption);

} // namespace softgrain::core
