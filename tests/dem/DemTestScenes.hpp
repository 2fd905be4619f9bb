#pragma once
// Small scenes shared by the DEM tests.
#include "dem/ContactModel.hpp"
#include "dem/DemSimulation.hpp"
#include "dem/Material.hpp"

namespace softgrain::dem::test {

// Table 2 of Chen et al. (2024): the particles.
inline Material particleMaterial() { return {"particles", 1180.0, 2.91e9, 0.38}; }
inline Material steel() { return {"steel", 7800.0, 210e9, 0.32}; }

inline ContactModel hertzMindlin(double restitution, double friction)
{
    return makeContactModel({}, {{"restitution", restitution}, {"friction", friction}});
}

inline ContactModel frictionlessHertz(double restitution)
{
    ContactModelSelection selection;
    selection.tangential = "none";
    return makeContactModel(selection, {{"restitution", restitution}});
}

} // namespace softgrain::dem::test
