#include "fem/HexGeometry.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace softgrain::fem {

Matrix38 gatherNodes(const mesh::NodeCoordinates& nodes, const mesh::Hex& hex)
{
    Matrix38 X;
    for (int a = 0; a < 8; ++a) X.col(a) << nodes.x[hex[a]], nodes.y[hex[a]], nodes.z[hex[a]];
    return X;
}

Eigen::Matrix<double, 1, 8> shapeFunctions(const Eigen::Vector3d& xi)
{
    Eigen::Matrix<double, 1, 8> N;
    for (int a = 0; a < 8; ++a) {
        const auto& n = kNaturalNodeCoordinates[a];
        N(a) = 0.125 * (1 + n[0] * xi(0)) * (1 + n[1] * xi(1)) * (1 + n[2] * xi(2));
    }
    return N;
}

Matrix38 naturalDerivatives(const Eigen::Vector3d& xi)
{
    Matrix38 dN;
    for (int a = 0; a < 8; ++a) {
        const auto& n = kNaturalNodeCoordinates[a];
        dN(0, a) = 0.125 * n[0] * (1 + n[1] * xi(1)) * (1 + n[2] * xi(2));
        dN(1, a) = 0.125 * n[1] * (1 + n[0] * xi(0)) * (1 + n[2] * xi(2));
        dN(2, a) = 0.125 * n[2] * (1 + n[0] * xi(0)) * (1 + n[1] * xi(1));
    }
    return dN;
}

const std::array<Eigen::Vector3d, 8>& gaussPoints2x2x2()
{
    static const std::array<Eigen::Vector3d, 8> points = [] {
        const double g = 1.0 / std::sqrt(3.0);
        std::array<Eigen::Vector3d, 8> p;
        for (int a = 0; a < 8; ++a) {
            const auto& n = kNaturalNodeCoordinates[a];
            p[a] = g * Eigen::Vector3d(n[0], n[1], n[2]);
        }
        return p;
    }();
    return points;
}

namespace {
// d N / d xi at the 2x2x2 Gauss points, made once: the per-step volume of every cell
// (hexVolume, for the stable step) would otherwise make them again.
const std::array<Matrix38, 8>& naturalDerivativesAtGaussPoints()
{
    static const std::array<Matrix38, 8> derivatives = [] {
        std::array<Matrix38, 8> dN;
        for (int q = 0; q < 8; ++q) dN[q] = naturalDerivatives(gaussPoints2x2x2()[q]);
        return dN;
    }();
    return derivatives;
}
} // namespace

double hexVolume(const Matrix38& x)
{
    double volume = 0;
    for (const Matrix38& dN : naturalDerivativesAtGaussPoints()) volume += Eigen::Matrix3d(x * dN.transpose()).determinant();
    return volume;
}

GaussPointGradients gaussPointGradients(const Matrix38& X)
{
    GaussPointGradients result;
    for (int q = 0; q < 8; ++q) {
        const Matrix38& dN = naturalDerivativesAtGaussPoints()[q];
        const Eigen::Matrix3d jacobian = X * dN.transpose();   // dX/dxi
        const double detJ = jacobian.determinant();
        result.gradient[q] = jacobian.transpose().inverse() * dN;
        result.weightedVolume[q] = detJ;
    }
    return result;
}

UniformGradient uniformGradient(const Matrix38& X)
{
    // integral of grad N dV = sum_q (J^-T dN) det J; 2x2x2 Gauss is exact for this integrand
    // (cubic in each natural coordinate).
    const GaussPointGradients gp = gaussPointGradients(X);
    Matrix38 integral = Matrix38::Zero();
    double volume = 0;
    for (int q = 0; q < 8; ++q) {
        integral += gp.weightedVolume[q] * gp.gradient[q];
        volume += gp.weightedVolume[q];
    }
    return {integral / volume, volume};
}

Matrix48 hourglassVectors(const Matrix38& X, const Matrix38& b)
{
    Matrix48 h;
    for (int a = 0; a < 8; ++a) {
        const auto& n = kNaturalNodeCoordinates[a];
        h(0, a) = n[0] * n[1];
        h(1, a) = n[1] * n[2];
        h(2, a) = n[2] * n[0];
        h(3, a) = n[0] * n[1] * n[2];
    }
    // gamma_alpha = h_alpha - sum_i (h_alpha . X_i) b_i
    const Eigen::Matrix<double, 4, 3> hDotX = h * X.transpose();
    return h - hDotX * b;
}

double largestFaceArea(const Matrix38& x)
{
    static constexpr std::array<std::array<int, 4>, 6> faces{
        {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
    double largest = 0;
    for (const auto& f : faces) {
        const Eigen::Vector3d d1 = x.col(f[2]) - x.col(f[0]);
        const Eigen::Vector3d d2 = x.col(f[3]) - x.col(f[1]);
        largest = std::max(largest, 0.5 * d1.cross(d2).norm());
    }
    return largest;
}

Eigen::Matrix<double, 1, 8> lumpedMasses(const Matrix38& X, double density)
{
    Eigen::Matrix<double, 1, 8> m = Eigen::Matrix<double, 1, 8>::Zero();
    for (const auto& xi : gaussPoints2x2x2()) {
        const double detJ = (X * naturalDerivatives(xi).transpose()).determinant();
        m += density * detJ * shapeFunctions(xi);
    }
    return m;
}

} // namespace softgrain::fem
