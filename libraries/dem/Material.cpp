#include "dem/Material.hpp"

#include <stdexcept>

namespace softgrain::dem {

void validate(const Material& material)
{
    const auto fail = [&](const std::string& what) {
        throw std::invalid_argument("material '" + material.name + "': " + what);
    };
    if (!(material.density > 0.0)) fail("density must be positive, got " + std::to_string(material.density));
    if (!(material.youngsModulus > 0.0))
        fail("Young's modulus must be positive, got " + std::to_string(material.youngsModulus));
    // The upper bound 0.5 is incompressibility; Hertz's 1 - nu^2 stays positive below it.
    if (!(material.poissonRatio > -1.0 && material.poissonRatio < 0.5))
        fail("Poisson's ratio must lie in (-1, 0.5), got " + std::to_string(material.poissonRatio));
}

} // namespace softgrain::dem
