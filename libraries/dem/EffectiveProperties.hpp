#pragma once
// Effective (reduced) properties of a contact pair, exactly as in docs model.md:
// 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j, 1/G* = (2-nu_i)/G_i + (2-nu_j)/G_j,
// R* = r_i r_j / (r_i + r_j) (R* = r for a wall: a sphere of infinite radius), m* likewise.
#include "dem/Material.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace softgrain::dem {

struct PairElasticity {
    double effectiveModulus = 0.0;      // E*, Pa
    double effectiveShearModulus = 0.0; // G*, Pa
    double tangentialStiffnessRatioRoot = 0.0; // sqrt(S_t / S_n) = sqrt(4 G* / E*)
};

[[nodiscard]] inline PairElasticity pairElasticity(const Material& a, const Material& b)
{
    const double inverseModulus = (1.0 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                                  (1.0 - b.poissonRatio * b.poissonRatio) / b.youngsModulus;
    const double inverseShear = (2.0 - a.poissonRatio) / a.shearModulus() + (2.0 - b.poissonRatio) / b.shearModulus();
    return {1.0 / inverseModulus, 1.0 / inverseShear, std::sqrt(4.0 * inverseModulus / inverseShear)};
}

[[nodiscard]] constexpr double reducedValue(double a, double b) { return a * b / (a + b); }

// E* and G* for every ordered pair of materials, looked up by index in the force loops.
class PairElasticityTable {
public:
    PairElasticityTable() = default;
    explicit PairElasticityTable(const MaterialTable& materials) : count_(materials.size())
    {
        table_.reserve(count_ * count_);
        for (const auto& a : materials)
            for (const auto& b : materials)
                table_.push_back(pairElasticity(a, b));
    }
    [[nodiscard]] const PairElasticity& operator()(int a, int b) const
    {
        return table_[static_cast<std::size_t>(a) * count_ + static_cast<std::size_t>(b)];
    }

private:
    std::size_t count_ = 0;
    std::vector<PairElasticity> table_;
};

} // namespace softgrain::dem
