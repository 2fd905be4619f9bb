#pragma once
// The particle side of a case's dictionaries, read the same way by packParticles and by
// demFemSolver: the particle materials (constant/materialProperties, sub-dictionary particles)
// and the contact model (constant/contactProperties): each slot's sub-model by name, with its
// coefficients in the sub-dictionary of that name.
#include "core/Dictionary.hpp"
#include "core/Messages.hpp"
#include "dem/ContactModel.hpp"
#include "dem/Material.hpp"

namespace softgrain::coupling {

dem::MaterialTable readParticleMaterials(const core::Dictionary& particles);

struct ContactSettings {
    dem::ContactModelSelection selection;
    dem::ContactModel model;
};
ContactSettings readContactSettings(const core::Dictionary& contactProperties, const core::Messages& messages = core::Messages::standard());

} // namespace softgrain::coupling
