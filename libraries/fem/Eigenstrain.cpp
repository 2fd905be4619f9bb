#include "fem/Eigenstrain.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace softgrain::fem {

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

double EigenstrainHistory::strainAt(double time) const
{
    if (time <= startTime) return 0.0;
    const double tau = std::clamp((time - startTime) / duration, 0.0, 1.0);
    return finalStrain * shape(tau);
}

EigenstrainHistory paperShrinkage(double duration, double gamma, double temperatureRise)
{
    return {linearRamp, gamma * temperatureRise, 0.0, duration};
}

} // namespace softgrain::fem
