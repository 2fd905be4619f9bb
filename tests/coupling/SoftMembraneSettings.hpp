#pragma once
// The coupled settings several tests build on: an Ecoflex-like neo-Hookean membrane (mu = 48.1 kPa,
// nu = 0.48, 950 kg/m^3) with its own small-strain moduli as the particles' wall, PMMA particles,
// Hertz with the given restitution (Mindlin friction when friction > 0), no gravity, a shrinkage
// too small to move anything. Each test sets its own boundary, actuation and limits.
#include "coupling/CaseSettings.hpp"
#include "dem/ContactModel.hpp"
#include "dem/ModelCoefficients.hpp"
#include "fem/Material.hpp"

namespace softgrain::coupledTests {

inline coupling::CaseSettings softMembraneSettings(double restitution = 0.5, double friction = 0.0)
{
    coupling::CaseSettings s;
    s.membrane.materialModel = "neoHookean";
    s.membrane.material = fem::NeoHookean::fromShearAndPoisson(48100, 0.48);
    s.membrane.density = 950;
    const auto moduli = fem::smallStrainModuli(s.membrane.material);
    s.membrane.contactYoungsModulus = moduli.young;
    s.membrane.contactPoissonRatio = moduli.poisson;
    s.particleMaterials = {{"pmma", 1180, 2.91e9, 0.38}};
    s.contactSelection = {"hertz", "restitution", friction > 0 ? "mindlin" : "none", "none"};
    dem::ModelCoefficients c;
    c.set("restitution", restitution);
    c.set("friction", friction);
    s.contact = dem::makeContactModel(s.contactSelection, c);
    s.actuation.mode = coupling::ActuationMode::shrinkage;
    s.actuation.finalStrain = -1e-9;
    s.actuation.actuationTime = 1;
    s.control.endTime = 1;
    s.control.writeInterval = 1;
    return s;
}

} // namespace softgrain::coupledTests
