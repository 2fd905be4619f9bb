#pragma once
// Element formulations of the 8-node hexahedron, selected by name from a plain table.
#include <span>
#include <string_view>

namespace softgrain::fem {

enum class Formulation {
    // One integration point with the uniform gradient, plus co-rotational hourglass stabilisation.
    // Cheapest; one volumetric constraint per element, so it does not lock as nu -> 0.5. The
    // default.
    onePointHourglass,
    // 2x2x2 integration with F-bar (de Souza Neto et al. 1996): the volumetric part of F at each
    // Gauss point is replaced by the element-mean one. No volumetric locking; shear locking in
    // bending remains (as for any fully integrated trilinear element).
    fBar,
    // Plain 2x2x2 integration: locks volumetrically; kept as the reference the locking study needs.
    fullIntegration,
};

enum class HourglassType {
    // Physical stabilisation: each of the 12 hourglass modes gets the stiffness that makes a
    // rectangular element exact in pure bending (normal-strain parts with E, twist parts with mu,
    // the parasitic shear of the bending modes dropped). coefficient scales it (1 = physical).
    stiffness,
    // Flanagan-Belytschko viscous form: f = -coefficient rho c V^(2/3) gamma (gamma . v)/|gamma|^2,
    // coefficient typically 0.05 ... 0.15. Dissipates; for dynamic runs.
    viscous,
};

struct HourglassControl {
    HourglassType type = HourglassType::stiffness;
    double coefficient = 1.0;
};

struct FormulationEntry {
    std::string_view name;
    Formulation formulation;
};
inline constexpr FormulationEntry kFormulations[] = {
    {"onePointHourglass", Formulation::onePointHourglass},
    {"fBar", Formulation::fBar},
    {"fullIntegration", Formulation::fullIntegration},
};

// Throws std::invalid_argument with the valid names when the name is unknown.
Formulation formulationByName(std::string_view name);
std::string_view nameOf(Formulation formulation);
HourglassType hourglassTypeByName(std::string_view name);

} // namespace softgrain::fem
