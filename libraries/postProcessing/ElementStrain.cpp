#include "postProcessing/ElementStrain.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "mesh/MeshChecks.hpp"

namespace softgrain::postProcessing {
namespace {

// gmsh's corner order in the reference cube [-1, 1]^3; at the centre dN_a/dxi = corner_a / 8.
constexpr double corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};

// d(position)/d(xi, eta, zeta) at the element centre.
Eigen::Matrix3d centreJacobian(const mesh::NodeCoordinates& nodes, const mesh::Hex& hex)
{
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    for (int a = 0; a < 8; ++a)
        jacobian += nodes[static_cast<std::size_t>(hex[a])] * Eigen::RowVector3d(corner[a][0], corner[a][1], corner[a][2]) / 8.0;
    return jacobian;
}

} // namespace

Eigen::Matrix3d centreDeformationGradient(const mesh::NodeCoordinates& reference, const mesh::NodeCoordinates& current, const mesh::Hex& hex)
{
    // F = dx/dX = (dx/dxi) (dX/dxi)^-1.
    return centreJacobian(current, hex) * centreJacobian(reference, hex).inverse();
}

Eigen::Matrix3d greenLagrangeStrain(const Eigen::Matrix3d& F) { return 0.5 * (F.transpose() * F - Eigen::Matrix3d::Identity()); }

double vonMisesEquivalent(const Eigen::Matrix3d& strain)
{
    const Eigen::Matrix3d deviator = strain - strain.trace() / 3.0 * Eigen::Matrix3d::Identity();
    return std::sqrt(2.0 / 3.0 * deviator.cwiseProduct(deviator).sum());
}

ElementStrainFields elementStrains(const mesh::HexMesh& reference, const mesh::NodeCoordinates& current)
{
    ElementStrainFields fields;
    fields.volumeRatio.reserve(reference.hexes.size());
    fields.greenLagrange.reserve(9 * reference.hexes.size());
    fields.vonMisesStrain.reserve(reference.hexes.size());
    for (const auto& hex : reference.hexes) {
        fields.volumeRatio.push_back(mesh::hexVolume(current, hex) / mesh::hexVolume(reference.nodes, hex));
        const Eigen::Matrix3d strain = greenLagrangeStrain(centreDeformationGradient(reference.nodes, current, hex));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) fields.greenLagrange.push_back(strain(i, j));
        fields.vonMisesStrain.push_back(vonMisesEquivalent(strain));
    }
    return fields;
}

} // namespace softgrain::postProcessing
