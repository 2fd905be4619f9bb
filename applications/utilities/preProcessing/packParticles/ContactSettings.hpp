#pragma once
// Reads the particle materials (constant/materialProperties, sub-dictionary particles) and the
// contact model (constant/contactProperties) in the formats the coupled solver reads
// (docs/dem.md): each slot's model by name, with its coefficients in the sub-dictionary of that
// name.
#include "core/Dictionary.hpp"
#include "dem/ContactModel.hpp"
#include "dem/Material.hpp"

namespace softgrain::packing {

dem::MaterialTable readParticleMaterials(const core::Dictionary& particles);

struct ContactSettings {
    dem::ContactModelSelection selection;
    dem::ContactModel model;
};
ContactSettings readContactSettings(const core::Dictionary& contactProperties);

} // namespace softgrain::packing
