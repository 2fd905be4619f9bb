// The per-element strain of caseToVTK and the layer axis of tipDisplacement, on a structured box
// (mesh::boxMesh) under homogeneous deformations where the answers are exact:
//   - x = F X for a given F: every element's centre gradient is F (to rounding, 1e-13), its
//     Green-Lagrange strain (F^T F - I)/2 and its volume ratio det F;
//   - von Mises equivalent sqrt(2/3 dev E : dev E): 0 for a pure volume change, |e| for the
//     deviatoric strain diag(e, -e/2, -e/2);
//   - the box's z-layers: nz + 1 of them, each centroid at (x0 + sx/2, y0 + sy/2, z).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "mesh/BoxMesh.hpp"
#include "postProcessing/ElementStrain.hpp"
#include "postProcessing/FingerAxis.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;

namespace {

mesh::NodeCoordinates mapped(const mesh::NodeCoordinates& nodes, const Eigen::Matrix3d& F)
{
    mesh::NodeCoordinates out;
    for (std::size_t i = 0; i < nodes.size(); ++i) out.push_back(F * nodes[i] + Eigen::Vector3d(0.1, -0.2, 0.3));
    return out;
}

TEST(ElementStrain, HomogeneousDeformationIsRecoveredExactly)
{
    const auto box = mesh::boxMesh({0.01, 0.02, -0.05}, {0.03, 0.02, 0.05}, {3, 2, 5});
    Eigen::Matrix3d F;
    F << 1.1, 0.2, 0.0, -0.05, 0.9, 0.1, 0.03, 0.0, 1.2;
    const auto current = mapped(box.nodes, F);
    const Eigen::Matrix3d E = 0.5 * (F.transpose() * F - Eigen::Matrix3d::Identity());
    const auto fields = elementStrains(box, current);
    ASSERT_EQ(fields.volumeRatio.size(), box.hexes.size());
    ASSERT_EQ(fields.greenLagrange.size(), 9 * box.hexes.size());
    for (std::size_t e = 0; e < box.hexes.size(); ++e) {
        EXPECT_NEAR(fields.volumeRatio[e], F.determinant(), 1e-12);
        EXPECT_NEAR((centreDeformationGradient(box.nodes, current, box.hexes[e]) - F).norm(), 0.0, 1e-13);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(fields.greenLagrange[9 * e + 3 * i + j], E(i, j), 1e-13);
        EXPECT_NEAR(fields.vonMisesStrain[e], vonMisesEquivalent(E), 1e-13);
    }
}

TEST(ElementStrain, VonMisesEquivalentOfKnownStrains)
{
    EXPECT_NEAR(vonMisesEquivalent(0.07 * Eigen::Matrix3d::Identity()), 0.0, 1e-17);
    const double e = 0.04;
    EXPECT_NEAR(vonMisesEquivalent(Eigen::Vector3d(e, -e / 2, -e / 2).asDiagonal()), e, 1e-17);
    Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
    shear(0, 1) = shear(1, 0) = 0.01;   // tensor shear strain: equivalent 2/sqrt(3) of it
    EXPECT_NEAR(vonMisesEquivalent(shear), 2 / std::sqrt(3.0) * 0.01, 1e-17);
}

TEST(FingerAxis, LayersOfABoxAreItsZPlanes)
{
    const auto box = mesh::boxMesh({0.0, 0.0, -0.06}, {0.04, 0.02, 0.06}, {4, 2, 6});
    const FingerAxis axis(box.nodes);
    ASSERT_EQ(axis.layerCount(), 7u);
    const auto points = axis.points(box.nodes);
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_NEAR(axis.referenceZ()[i], -0.01 * static_cast<double>(i), 1e-15);   // fixed end (z = 0) first
        EXPECT_NEAR((points[i] - Eigen::Vector3d(0.02, 0.01, -0.01 * static_cast<double>(i))).norm(), 0.0, 1e-15);
    }
}

} // namespace
