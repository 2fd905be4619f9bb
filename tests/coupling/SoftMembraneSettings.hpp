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
    s.messages = core::Messages::quiet();   // tests print their own findings only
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

// A tungsten sphere on a St Venant-Kirchhoff plate of Young's modulus E (nu 0.3, its own modulus
// as the wall): Hertz, restitution 0.5, Mindlin friction 0.5, and rolling resistance 0.3, which
// keeps the sphere in place on a bent plate (friction alone stops sliding, not rolling).
inline coupling::CaseSettings tungstenOnPlateSettings(double E)
{
    auto s = softMembraneSettings(0.5, 0.5);
    s.membrane.material = fem::StVenantKirchhoff::fromYoungAndPoisson(E, 0.3);
    s.membrane.contactYoungsModulus = E;
    s.membrane.contactPoissonRatio = 0.3;
    s.particleMaterials = {{"tungsten", 19300, 2.91e9, 0.38}};
    s.contactSelection = {"hertz", "restitution", "mindlin", "constantTorque"};
    dem::ModelCoefficients c;
    c.set("restitution", 0.5);
    c.set("friction", 0.5);
    c.set("rollingFriction", 0.3);
    s.contact = dem::makeContactModel(s.contactSelection, c);
    return s;
}

} // namespace softgrain::coupledTests
