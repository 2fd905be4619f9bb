#pragma once
// Elastic properties of a particle or wall material. Any number of materials may be used; a
// particle refers to its material by index into a MaterialTable (std::vector<Material>).
#include <string>
#include <vector>

namespace softgrain::dem {

struct Material {
    std::string name;
    double density = 0.0;       // kg/m^3
    double youngsModulus = 0.0; // Pa
    double poissonRatio = 0.0;  // -

    [[nodiscard]] double shearModulus() const { return youngsModulus / (2.0 * (1.0 + poissonRatio)); }
};

using MaterialTable = std::vector<Material>;

// Throws std::invalid_argument naming the material and the offending value.
void validate(const Material& material);

} // namespace softgrain::dem
