#pragma once
// Ramp laws s(tau) over normalised time tau in [0, 1], s(0) = 0, s(1) = 1, chosen by name: one
// table for every ramp the case dictionaries name (the membrane's eigenstrain, the particles'
// radius growth, a pressure's rise), so that a name one accepts the others accept too.
#include <span>
#include <string_view>

namespace softgrain::core {

using RampShape = double (*)(double tau);
struct RampLawEntry {
    std::string_view name;
    RampShape shape;
};
std::span<const RampLawEntry> rampLaws();
RampShape rampLawByName(std::string_view name);   // throws std::invalid_argument listing the names

} // namespace softgrain::core
