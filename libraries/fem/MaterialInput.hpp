#pragma once
// A membrane material read from a dictionary: the model by name (fem::kMaterialModels through
// core::selectByName, "Selecting membrane material ..."), then its modulus and Poisson's ratio
// from the sub-dictionary named after it, each checked at its own keyword.
//
//   model neoHookean;                                   (the keyword is the caller's)
//   neoHookean { shearModulus 48100; poissonRatio 0.48; }
#include <string_view>

#include "core/Dictionary.hpp"
#include "core/Messages.hpp"
#include "fem/Material.hpp"

namespace softgrain::fem {

Material readMaterial(const core::Dictionary& dict, std::string_view keyword, const core::Messages& out);

} // namespace softgrain::fem
