#pragma once
// Internal-force kernels of the three formulations: reference data computed once per element,
// and the per-step evaluation templated on the material so the stress call inlines.
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "fem/Formulation.hpp"
#include "fem/HexGeometry.hpp"
#include "fem/Material.hpp"

namespace softgrain::fem {

// Modes 0..3 of the hourglass vectors: xi*eta, eta*zeta, zeta*xi, xi*eta*zeta. The bending pairs
// {component, mode, component, mode} whose normal strains are linear in the same coordinate:
// eta: (x, xi*eta) and (z, eta*zeta); xi: (y, xi*eta) and (z, zeta*xi); zeta: (x, zeta*xi) and
// (y, eta*zeta).
inline constexpr int kBendingPairs[3][4] = {{0, 0, 2, 1}, {1, 0, 2, 2}, {0, 2, 1, 1}};

// Per element, reference configuration, one-point formulation.
struct OnePointElement {
    Matrix38 gradient;              // uniform gradient b_a
    Matrix48 hourglassVectors;      // gamma_alpha
    Eigen::Matrix3d localAxes;      // orthonormal axes along the element's natural directions
    // Uncoupled hourglass stiffness per local component i and mode alpha (twist and xi*eta*zeta
    // modes; zero for the paired bending modes below).
    Eigen::Matrix<double, 3, 4> hourglassStiffness;
    // Bending modes come in pairs whose normal strains share one linear pattern (e.g. du_x/dx and
    // du_z/dz both linear in eta); strain amplitude e = q * strainScale, and each pair's energy is
    // (V/6) e^T D2 e with D2 the biaxial moduli E/(1-nu^2) [1 nu; nu 1] (the third normal stress,
    // whose pattern the element cannot represent, is free).
    Eigen::Matrix<double, 3, 4> strainScale;
    double pairDiagonal, pairOffDiagonal;   // V/3 * D2 entries, times the hourglass coefficient
    double volume;
    double viscousFactor;           // rho c V^(2/3) coefficient (viscous hourglass control)
};

// Per element, reference configuration, 2x2x2 formulations.
struct FullElement {
    GaussPointGradients gaussPoints;
    Matrix38 meanGradient;   // uniform gradient, for F-bar's element-mean deformation gradient
    double volume;
};

OnePointElement makeOnePointElement(const Matrix38& X, const SmallStrainModuli& moduli, double density,
                                    const HourglassControl& hourglass);
FullElement makeFullElement(const Matrix38& X);

// What one element returns per evaluation.
struct ElementResponse {
    Matrix38 force;            // internal nodal forces (resisting), global axes
    double strainEnergy;       // V0 J_theta W(Fe)
    double hourglassEnergy;    // stored hourglass energy (stiffness control)
    double hourglassPower;     // dissipation rate (viscous control)
    double eigenstrainSensitivity;   // V0 dW/d eps at fixed F
    double minJacobian;        // smallest det F over the integration points
};

inline Eigen::Matrix3d cofactorOf(const Eigen::Matrix3d& F)
{
    Eigen::Matrix3d c;   // = det(F) F^-T
    c.col(0) = F.col(1).cross(F.col(2));
    c.col(1) = F.col(2).cross(F.col(0));
    c.col(2) = F.col(0).cross(F.col(1));
    return c;
}

// Stress and energy with the multiplicative eigenstrain F = Fe (1 + eps) I:
// P = (1+eps)^2 Pe(Fe), W = (1+eps)^3 We(Fe), dW/deps = (1+eps)^2 (3 We - Pe : Fe).
template <class MaterialModel>
inline StressAndEnergy eigenstrainedStress(const MaterialModel& material, const Eigen::Matrix3d& F, double eps,
                                           double& sensitivity)
{
    const double s = 1.0 + eps;
    const Eigen::Matrix3d Fe = F / s;
    const StressAndEnergy e = stressAndEnergy(material, Fe);
    sensitivity = s * s * (3.0 * e.energyDensity - e.firstPiola.cwiseProduct(Fe).sum());
    return {s * s * e.firstPiola, s * s * s * e.energyDensity};
}

// Rotation of F by warm-started iteration on a unit quaternion (Mueller, Bender, Chentanez &
// Macklin 2016): the rotation R that maximises tr(R^T F), i.e. the polar rotation. One or two
// iterations per step track it because it changes little from one step to the next.
inline Eigen::Matrix3d trackRotation(const Eigen::Matrix3d& F, Eigen::Quaterniond& q, int maxIterations)
{
    Eigen::Matrix3d R = q.toRotationMatrix();
    for (int it = 0; it < maxIterations; ++it) {
        const Eigen::Vector3d torque = R.col(0).cross(F.col(0)) + R.col(1).cross(F.col(1)) + R.col(2).cross(F.col(2));
        const double alignment = std::abs(R.col(0).dot(F.col(0)) + R.col(1).dot(F.col(1)) + R.col(2).dot(F.col(2)));
        const Eigen::Vector3d omega = torque / (alignment + 1e-300);
        const double angle = omega.norm();
        if (angle < 1e-14) break;
        if (angle < 1e-2) {
            // Small correction (every step of a warm-started run): first-order quaternion update,
            // q += 1/2 (0, omega) q, without the sine and cosine; the fixed point is unchanged.
            const Eigen::Quaterniond dq(0.0, 0.5 * omega.x(), 0.5 * omega.y(), 0.5 * omega.z());
            q.coeffs() += (dq * q).coeffs();
        } else {
            q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / angle)) * q;
        }
        q.normalize();
        R = q.toRotationMatrix();
    }
    return R;
}

// Stored energy of the stiffness hourglass control for the local hourglass displacements q
// (q = gamma . local displacement), and its gradient dE/dq in `generalised`.
inline double hourglassStiffnessEnergy(const OnePointElement& el, const Eigen::Matrix<double, 3, 4>& q, Eigen::Matrix<double, 3, 4>& generalised)
{
    generalised = el.hourglassStiffness.cwiseProduct(q);
    double energy = 0.5 * generalised.cwiseProduct(q).sum();
    for (const auto& pair : kBendingPairs) {
        const double e1 = q(pair[0], pair[1]) * el.strainScale(pair[0], pair[1]);
        const double e2 = q(pair[2], pair[3]) * el.strainScale(pair[2], pair[3]);
        const double s1 = el.pairDiagonal * e1 + el.pairOffDiagonal * e2;
        const double s2 = el.pairOffDiagonal * e1 + el.pairDiagonal * e2;
        energy += 0.5 * (s1 * e1 + s2 * e2);
        generalised(pair[0], pair[1]) += s1 * el.strainScale(pair[0], pair[1]);
        generalised(pair[2], pair[3]) += s2 * el.strainScale(pair[2], pair[3]);
    }
    return energy;
}

template <class MaterialModel>
inline ElementResponse evaluateOnePoint(const OnePointElement& el, const MaterialModel& material, const Matrix38& x, const Matrix38& v, double eps, HourglassType hourglassType,
                                        Eigen::Quaterniond& rotation, int rotationIterations)
{
    ElementResponse r;
    const Eigen::Matrix3d F = x * el.gradient.transpose();
    r.minJacobian = F.determinant();
    const StressAndEnergy se = eigenstrainedStress(material, F, eps, r.eigenstrainSensitivity);
    r.force.noalias() = el.volume * se.firstPiola * el.gradient;
    r.strainEnergy = el.volume * se.energyDensity;
    r.eigenstrainSensitivity *= el.volume;
    r.hourglassEnergy = 0;
    r.hourglassPower = 0;
    if (hourglassType == HourglassType::stiffness) {
        // Co-rotational: hourglass displacements measured in the element's rotated frame, so that a
        // large rigid rotation of a bent element leaves its bending-mode stiffness unchanged.
        const Eigen::Matrix3d R = trackRotation(F, rotation, rotationIterations);
        const Eigen::Matrix3d toLocal = el.localAxes.transpose() * R.transpose();
        // q = gamma . (local displacement); gamma . X = 0 (X is a linear field), so only x enters.
        const Eigen::Matrix<double, 3, 4> q = toLocal * (x * el.hourglassVectors.transpose());
        Eigen::Matrix<double, 3, 4> generalised;
        r.hourglassEnergy = hourglassStiffnessEnergy(el, q, generalised);
        r.force.noalias() += toLocal.transpose() * (generalised * el.hourglassVectors);
    } else {
        // Viscous: velocities of linear fields (rigid rotation included) are orthogonal to gamma.
        const Eigen::Matrix<double, 3, 4> qdot = v * el.hourglassVectors.transpose();
        const Eigen::Matrix<double, 3, 8> f = el.viscousFactor * qdot * el.hourglassVectors;
        // For viscous control the stored gamma are normalised to unit length (makeOnePointElement).
        r.hourglassPower = f.cwiseProduct(v).sum();
        r.force += f;
    }
    return r;
}

template <class MaterialModel>
inline ElementResponse evaluateFull(const FullElement& el, const MaterialModel& material, const Matrix38& x, double eps,
                                    bool useFBar)
{
    ElementResponse r;
    r.force.setZero();
    r.strainEnergy = 0;
    r.hourglassEnergy = 0;
    r.hourglassPower = 0;
    r.eigenstrainSensitivity = 0;
    r.minJacobian = 1e300;
    const Eigen::Matrix3d F0 = x * el.meanGradient.transpose();
    const double J0 = F0.determinant();
    const Eigen::Matrix3d F0invT = cofactorOf(F0) / J0;
    for (int q = 0; q < 8; ++q) {
        const Matrix38& g = el.gaussPoints.gradient[q];
        const double w = el.gaussPoints.weightedVolume[q];
        const Eigen::Matrix3d F = x * g.transpose();
        const double J = F.determinant();
        r.minJacobian = std::min({r.minJacobian, J, J0});
        double sensitivity;
        if (!useFBar) {
            const StressAndEnergy se = eigenstrainedStress(material, F, eps, sensitivity);
            r.force.noalias() += w * se.firstPiola * g;
            r.strainEnergy += w * se.energyDensity;
            r.eigenstrainSensitivity += w * sensitivity;
            continue;
        }
        // F-bar: Fbar = (J0/J)^(1/3) F. Its variation
        //   dFbar = (J0/J)^(1/3) [dF + 1/3 (F0^-T : dF0 - F^-T : dF) F]
        // gives f_a = w (J0/J)^(1/3) [Pbar g_a + 1/3 (Pbar : F)(F0^-T b_a - F^-T g_a)].
        const double ratio = std::cbrt(J0 / J);
        const Eigen::Matrix3d Fbar = ratio * F;
        const StressAndEnergy se = eigenstrainedStress(material, Fbar, eps, sensitivity);
        const double pDotF = se.firstPiola.cwiseProduct(F).sum() / 3.0;
        const Eigen::Matrix3d FinvT = cofactorOf(F) / J;
        r.force.noalias() += (w * ratio) * ((se.firstPiola - pDotF * FinvT) * g + pDotF * F0invT * el.meanGradient);
        r.strainEnergy += w * se.energyDensity;
        r.eigenstrainSensitivity += w * sensitivity;
    }
    return r;
}

} // namespace softgrain::fem
