#pragma once
// Hyperelastic materials for the membrane, selected by name. Each returns the first
// Piola-Kirchhoff stress P(F) and the strain energy per reference volume W(F), because the
// total-Lagrangian element integrates P over the reference volume and the energy account needs W.
#include <string_view>
#include <variant>

#include <Eigen/Core>

namespace softgrain::fem {

// Compressible Neo-Hookean with a split isochoric/volumetric energy (the form ABAQUS uses, so the
// paper's mu carries over):  W = mu/2 (J^(-2/3) tr(C) - 3) + K/2 (J - 1)^2.
// Kirchhoff stress tau = mu J^(-2/3) dev(F F^T) + K J (J - 1) I, and P = tau F^-T.
struct NeoHookean {
    double shearModulus;
    double bulkModulus;

    static NeoHookean fromShearAndPoisson(double mu, double poisson);
    static NeoHookean fromYoungAndPoisson(double young, double poisson);
};

// St Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E with the Green-Lagrange strain E = (C - I)/2.
// E is unchanged by a rigid rotation of the current configuration, so the small-strain elastic
// constants (the paper's linear membrane) stay correct at the large rotations of a bending
// finger; only the strain must stay moderate (the model softens in strong compression).
struct StVenantKirchhoff {
    double lameLambda;
    double shearModulus;

    static StVenantKirchhoff fromYoungAndPoisson(double young, double poisson);
};

using Material = std::variant<NeoHookean, StVenantKirchhoff>;

struct StressAndEnergy {
    Eigen::Matrix3d firstPiola;
    double energyDensity;   // per reference volume
};

StressAndEnergy stressAndEnergy(const NeoHookean& m, const Eigen::Matrix3d& F);
StressAndEnergy stressAndEnergy(const StVenantKirchhoff& m, const Eigen::Matrix3d& F);

// Small-strain moduli of a material: used for wave speeds (time step) and hourglass stiffness.
struct SmallStrainModuli {
    double young, poisson, shear, bulk;
    double pWave() const { return bulk + 4.0 / 3.0 * shear; }   // lambda + 2 mu
};
SmallStrainModuli smallStrainModuli(const Material& material);

// The materials by name, as a case names them (constant/materialProperties membrane/model,
// membraneSolverDict material; core::selectByName), each with the two coefficients it reads from
// the sub-dictionary named after it: a modulus (> 0) and Poisson's ratio (in (-1, 0.5]).
struct MaterialModelEntry {
    std::string_view name;
    std::string_view modulus;   // the coefficient's keyword
    Material (*make)(double modulus, double poissonRatio);
};
inline constexpr MaterialModelEntry kMaterialModels[] = {
    {"neoHookean", "shearModulus", [](double mu, double nu) -> Material { return NeoHookean::fromShearAndPoisson(mu, nu); }},
    {"stVenantKirchhoff", "youngsModulus", [](double e, double nu) -> Material { return StVenantKirchhoff::fromYoungAndPoisson(e, nu); }},
};

} // namespace softgrain::fem
