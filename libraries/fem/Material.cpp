#include "fem/Material.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace softgrain::fem {

namespace {

void requirePositive(double value, const char* what)
{
    if (!(value > 0.0)) throw std::invalid_argument(std::string(what) + " must be positive");
}

void requirePoisson(double poisson)
{
    if (!(poisson > -1.0 && poisson < 0.5))
        throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5), got " + std::to_string(poisson));
}

} // namespace

NeoHookean NeoHookean::fromShearAndPoisson(double mu, double poisson)
{
    requirePositive(mu, "shear modulus");
    requirePoisson(poisson);
    return {mu, 2.0 * mu * (1.0 + poisson) / (3.0 * (1.0 - 2.0 * poisson))};
}

NeoHookean NeoHookean::fromYoungAndPoisson(double young, double poisson)
{
    requirePositive(young, "Young's modulus");
    return fromShearAndPoisson(young / (2.0 * (1.0 + poisson)), poisson);
}

StVenantKirchhoff StVenantKirchhoff::fromYoungAndPoisson(double young, double poisson)
{
    requirePositive(young, "Young's modulus");
    requirePoisson(poisson);
    return {young * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson)), young / (2.0 * (1.0 + poisson))};
}

StressAndEnergy stressAndEnergy(const NeoHookean& m, const Eigen::Matrix3d& F)
{
    const double J = F.determinant();
    const Eigen::Matrix3d b = F * F.transpose();
    const double trB = b.trace();
    const double isochoricFactor = std::cbrt(1.0 / (J * J));   // J^(-2/3)
    Eigen::Matrix3d tau = m.shearModulus * isochoricFactor * b;
    tau.diagonal().array() += -m.shearModulus * isochoricFactor * trB / 3.0 + m.bulkModulus * J * (J - 1.0);
    // P = tau F^-T, and J F^-T is the cofactor matrix, whose columns are cross products of F's.
    Eigen::Matrix3d cofactor;
    cofactor.col(0) = F.col(1).cross(F.col(2));
    cofactor.col(1) = F.col(2).cross(F.col(0));
    cofactor.col(2) = F.col(0).cross(F.col(1));
    const double energy = 0.5 * m.shearModulus * (isochoricFactor * trB - 3.0) + 0.5 * m.bulkModulus * (J - 1.0) * (J - 1.0);
    return {tau * cofactor / J, energy};
}

StressAndEnergy stressAndEnergy(const StVenantKirchhoff& m, const Eigen::Matrix3d& F)
{
    Eigen::Matrix3d E = 0.5 * (F.transpose() * F);
    E.diagonal().array() -= 0.5;
    const double trE = E.trace();
    Eigen::Matrix3d S = 2.0 * m.shearModulus * E;
    S.diagonal().array() += m.lameLambda * trE;
    const double energy = 0.5 * m.lameLambda * trE * trE + m.shearModulus * E.squaredNorm();
    return {F * S, energy};
}

SmallStrainModuli smallStrainModuli(const Material& material)
{
    return std::visit(
        [](const auto& m) -> SmallStrainModuli {
            using T = std::decay_t<decltype(m)>;
            double shear = m.shearModulus;
            double bulk = 0;
            if constexpr (std::is_same_v<T, NeoHookean>) bulk = m.bulkModulus;
            else bulk = m.lameLambda + 2.0 / 3.0 * m.shearModulus;
            const double young = 9.0 * bulk * shear / (3.0 * bulk + shear);
            const double poisson = (3.0 * bulk - 2.0 * shear) / (2.0 * (3.0 * bulk + shear));
            return {young, poisson, shear, bulk};
        },
        material);
}

} // namespace softgrain::fem
