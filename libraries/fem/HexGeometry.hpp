#pragma once
// Geometry of the trilinear 8-node hexahedron in gmsh's node order: shape functions, the
// Flanagan-Belytschko uniform gradient, Gauss points, hourglass base vectors.
// Matrices hold one node per column (3 x 8) so that F = x * grad^T and f = P * grad.
#include <array>

#include <Eigen/Core>

#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

using Matrix38 = Eigen::Matrix<double, 3, 8>;
using Matrix48 = Eigen::Matrix<double, 4, 8>;

// Natural coordinates (xi, eta, zeta) of the 8 nodes, gmsh order.
inline constexpr std::array<std::array<double, 3>, 8> kNaturalNodeCoordinates{{
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};

Matrix38 gatherNodes(const mesh::NodeCoordinates& nodes, const mesh::Hex& hex);

Eigen::Matrix<double, 1, 8> shapeFunctions(const Eigen::Vector3d& xi);
// d N_a / d xi_i, row i, column a.
Matrix38 naturalDerivatives(const Eigen::Vector3d& xi);

// The 2x2x2 Gauss points (weights are all 1).
const std::array<Eigen::Vector3d, 8>& gaussPoints2x2x2();

// b_a = (1/V) integral of grad N_a over the element (Flanagan & Belytschko 1981). With it the
// one-point deformation gradient is exact for every linear displacement field on any shape, which
// is what makes the one-point element pass the patch test on distorted meshes.
struct UniformGradient {
    Matrix38 gradient;
    double volume;
};
UniformGradient uniformGradient(const Matrix38& X);

// Shape-function gradients and quadrature weights (w * det J) at the 8 Gauss points.
struct GaussPointGradients {
    std::array<Matrix38, 8> gradient;
    std::array<double, 8> weightedVolume;
};
GaussPointGradients gaussPointGradients(const Matrix38& X);

// The element's volume, the sum of det J over the 2x2x2 Gauss points (exact for the trilinear
// hexahedron), as uniformGradient gives it but without the gradients.
double hexVolume(const Matrix38& x);

// Hourglass base vectors h (xi*eta, eta*zeta, zeta*xi, xi*eta*zeta at the nodes) made orthogonal
// to every linear field: gamma = h - (h . X_i) b_i (Flanagan & Belytschko 1981, eq. 34).
Matrix48 hourglassVectors(const Matrix38& X, const Matrix38& uniformGradient);

// Largest face area of the hexahedron (bilinear quads, area of the mean normal).
double largestFaceArea(const Matrix38& x);

// Lumped (row-sum) nodal masses of one element of density rho.
Eigen::Matrix<double, 1, 8> lumpedMasses(const Matrix38& X, double density);

} // namespace softgrain::fem
