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

    // Mode energy targets c (energy = c A^2 / 2 for nodal amplitude A of the pattern h) from the
    // exact strain of each pattern on a rectangular element:
    //  - bending modes (the pattern contains the component's own direction i): the normal strain
    //    du_i/dx_i is linear across the element, energy E V / (3 a_i^2); their shear part is the
    //    parasitic shear that locks a fully integrated element, and is left out;
    //  - twist modes (pattern in the two other directions p, q): pure shear, mu V/3 (1/a_p^2 + 1/a_q^2);
    //  - the xi*eta*zeta mode: bilinear normal strain, E V / (9 a_i^2).
    // Then k = c / (gamma . gamma)^2, since q = gamma . u = (gamma . gamma) A.
    static constexpr int kModeDirections[3][2] = {{0, 1}, {1, 2}, {2, 0}};
    const double V = el.volume;
    for (int alpha = 0; alpha < 4; ++alpha) {
        const double gg = el.hourglassVectors.row(alpha).squaredNorm();
        for (int i = 0; i < 3; ++i) {
            double c;
            if (alpha == 3) {
                c = moduli.young * V / (9.0 * halfLength(i) * halfLength(i));
            } else {
                const int p = kModeDirections[alpha][0], q = kModeDirections[alpha][1];
                if (i == p || i == q)
                    c = moduli.young * V / (3.0 * halfLength(i) * halfLength(i));
                else
                    c = moduli.shear * V / 3.0 * (1.0 / (halfLength(p) * halfLength(p)) + 1.0 / (halfLength(q) * halfLength(q)));
            }
            el.hourglassStiffness(i, alpha) = hourglass.coefficient * c / (gg * gg);
        }
    }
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
