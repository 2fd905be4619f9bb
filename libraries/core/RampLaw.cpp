#include "core/RampLaw.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace softgrain::core {

namespace {
double linearRamp(double tau) { return tau; }
// Zero rate at both ends: excites less dynamics in a quasi-static run.
double smoothStepRamp(double tau) { return tau * tau * (3.0 - 2.0 * tau); }
double stepRamp(double) { return 1.0; }

constexpr std::array<RampLawEntry, 3> kRampLaws{{
    {"linear", linearRamp},
    {"smoothStep", smoothStepRamp},
    {"step", stepRamp},
}};
} // namespace

std::span<const RampLawEntry> rampLaws() { return kRampLaws; }

RampShape rampLawByName(std::string_view name)
{
    for (const auto& entry : kRampLaws)
        if (entry.name == name) return entry.shape;
    std::string valid;
    for (const auto& entry : kRampLaws) valid.append(" ").append(entry.name);
    throw std::invalid_argument("unknown ramp law '" + std::string(name) + "'; valid names:" + valid);
}

} // namespace softgrain::core
