#pragma once
// Per-element strain measures of the membrane for ParaView (caseToVTK): the solvers store only
// node positions, so strain is recomputed from them; no stress is stored, so none is written.
//
// - volumeRatio J = V / V0, the exact volumes of the current and reference trilinear hexahedra
//   (2x2x2 Gauss, mesh::hexVolume).
// - Green-Lagrange strain E = (F^T F - I) / 2 with the deformation gradient F at the element
//   centre (xi = eta = zeta = 0), the one-point value; exact for a homogeneous deformation.
// - Its von Mises equivalent, sqrt(2/3 dev(E):dev(E)): zero for a pure volume change, and equal
//   to |e| for an incompressible uniaxial strain e (small strain).
#include <array>
#include <vector>

#include <Eigen/Core>

#include "mesh/HexMesh.hpp"

namespace softgrain::postProcessing {

Eigen::Matrix3d centreDeformationGradient(const mesh::NodeCoordinates& reference, const mesh::NodeCoordinates& current, const mesh::Hex& hex);
Eigen::Matrix3d greenLagrangeStrain(const Eigen::Matrix3d& deformationGradient);
double vonMisesEquivalent(const Eigen::Matrix3d& strain);

struct ElementStrainFields {
    std::vector<double> volumeRatio;         // one per hexahedron
    std::vector<double> greenLagrange;       // 9 per hexahedron, row-major
    std::vector<double> vonMisesStrain;      // one per hexahedron
};
ElementStrainFields elementStrains(const mesh::HexMesh& reference, const mesh::NodeCoordinates& current);

} // namespace softgrain::postProcessing
