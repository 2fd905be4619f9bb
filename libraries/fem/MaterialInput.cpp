#include "fem/MaterialInput.hpp"

#include <string>

#include "core/Selection.hpp"

namespace softgrain::fem {

Material readMaterial(const core::Dictionary& dict, std::string_view keyword, const core::Messages& out)
{
    const MaterialModelEntry& model = core::selectByName(dict, keyword, "membrane material", kMaterialModels, out);
    const core::Dictionary& coefficients = dict.subDict(std::string(model.name));
    const double poissonRatio = coefficients.getInRange("poissonRatio", -1.0, 0.5, true, true);
    return model.make(coefficients.getPositive(model.modulus), poissonRatio);
}

} // namespace softgrain::fem
