#include "fem/ElementKernels.hpp"

#include <cmath>

#include <Eigen/SVD>

namespace softgrain::fem {

OnePointElement makeOnePointElement(const Matrix38& X, const SmallStrainModuli& moduli, double density,
                                    const HourglassControl& hourglass)
{
    OnePointElement el;
    const UniformGradient ug = uniformGradient(X);
    el.gradient = ug.gradient;
    el.volume = ug.volume;
    el.hourglassVectors = hourglassVectors(X, ug.gradient);

    // Natural-direction half-lengths a_i and the nearest rotation to dX/dxi at the centre.
    const Eigen::Matrix3d jacobian = X * naturalDerivatives(Eigen::Vector3d::Zero()).transpose();
    const Eigen::Vector3d halfLength = jacobian.colwise().norm().transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
    el.localAxes = svd.matrixU() * svd.matrixV().transpose();

    // Physical stabilisation from the exact strain of each pattern on a rectangular element (nodal
    // amplitude A of the pattern h, q = gamma . u = (gamma . gamma) A):
    //  - bending modes (the pattern contains the component's own direction i): the normal strain
    //    du_i/dx_i = A xi_k / a_i is linear across the element; the pairs sharing one linear
    //    pattern are coupled through the biaxial moduli (kBendingPairs), so that a pure bending
    //    field with its free anticlastic contraction costs exactly E kappa^2 / 2. Their shear part
    //    is the parasitic shear that locks a fully integrated element, and is left out;
    //  - twist modes (pattern in the two other directions p, q): pure shear, energy
    //    mu V/3 (1/a_p^2 + 1/a_q^2) A^2 / 2;
    //  - the xi*eta*zeta mode: bilinear normal strain, energy E V / 9 (A / a_i)^2 / 2.
    static constexpr int kModeDirections[3][2] = {{0, 1}, {1, 2}, {2, 0}};
    const double V = el.volume;
    const double coefficient = hourglass.coefficient;
    el.hourglassStiffness.setZero();
    el.strainScale.setZero();
    for (int alpha = 0; alpha < 4; ++alpha) {
        const double gg = el.hourglassVectors.row(alpha).squaredNorm();
        for (int i = 0; i < 3; ++i) {
            const double a2 = halfLength(i) * halfLength(i);
            if (alpha == 3) {
                el.hourglassStiffness(i, alpha) = coefficient * moduli.young * V / (9.0 * a2) / (gg * gg);
                continue;
            }
            const int p = kModeDirections[alpha][0], q = kModeDirections[alpha][1];
            if (i == p || i == q) {
                el.strainScale(i, alpha) = 1.0 / (gg * halfLength(i));
            } else {
                const double c = moduli.shear * V / 3.0 *
                                 (1.0 / (halfLength(p) * halfLength(p)) + 1.0 / (halfLength(q) * halfLength(q)));
                el.hourglassStiffness(i, alpha) = coefficient * c / (gg * gg);
            }
        }
    }
    const double biaxial = moduli.young / (1.0 - moduli.poisson * moduli.poisson);
    el.pairDiagonal = coefficient * V / 3.0 * biaxial;
    el.pairOffDiagonal = coefficient * V / 3.0 * biaxial * moduli.poisson;
    const double waveSpeed = std::sqrt(moduli.pWave() / density);
    el.viscousFactor = hourglass.coefficient * density * waveSpeed * std::cbrt(V * V);
    if (hourglass.type == HourglassType::viscous) el.hourglassVectors.rowwise().normalize();
    return el;
}

FullElement makeFullElement(const Matrix38& X)
{
    FullElement el;
    el.gaussPoints = gaussPointGradients(X);
    const UniformGradient ug = uniformGradient(X);
    el.meanGradient = ug.gradient;
    el.volume = ug.volume;
    return el;
}

} // namespace softgrain::fem
