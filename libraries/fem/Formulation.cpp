#include "fem/Formulation.hpp"

#include <stdexcept>
#include <string>

namespace softgrain::fem {

Formulation formulationByName(std::string_view name)
{
    for (const auto& entry : kFormulations)
        if (entry.name == name) return entry.formulation;
    std::string valid;
    for (const auto& entry : kFormulations) valid.append(" ").append(entry.name);
    throw std::invalid_argument("unknown element formulation '" + std::string(name) + "'; valid names:" + valid);
}

std::string_view nameOf(Formulation formulation)
{
    for (const auto& entry : kFormulations)
        if (entry.formulation == formulation) return entry.name;
    return "unknown";
}

HourglassType hourglassTypeByName(std::string_view name)
{
    if (name == "stiffness") return HourglassType::stiffness;
    if (name == "viscous") return HourglassType::viscous;
    throw std::invalid_argument("unknown hourglass control '" + std::string(name) + "'; valid names: stiffness viscous");
}

} // namespace softgrain::fem
