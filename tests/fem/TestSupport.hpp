#pragma once
// Helpers shared by the FEM validation tests: meshes, quasi-static relaxation, beam readings.
#include <cmath>
#include <cstdint>
#include <vector>

#include "fem/ExplicitSolver.hpp"
#include "mesh/BoxMesh.hpp"

namespace softgrain::fem::testing {

// Runs until the out-of-balance force is below tolerance * the external force norm (checked every
// 200 steps, after at least minSteps) or maxSteps; returns the steps taken.
inline std::int64_t relax(ExplicitSolver& solver, double dt, std::int64_t maxSteps, double tolerance = 1e-5,
                          std::int64_t minSteps = 1000)
{
    for (std::int64_t n = 1; n <= maxSteps; ++n) {
        solver.step(dt);
        if (n >= minSteps && n % 200 == 0 && solver.outOfBalanceForce() < tolerance * solver.externalForceNorm()) return n;
    }
    return maxSteps;
}

// Mean displacement of a node set.
inline Eigen::Vector3d meanDisplacement(const ExplicitSolver& solver, const std::vector<std::int32_t>& nodes)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (auto n : nodes) sum += solver.positions()[n] - solver.referencePositions()[n];
    return sum / double(nodes.size());
}

// Nodes of a structured box mesh (boxMesh numbering) with the given i and any j, k.
inline std::vector<std::int32_t> boxNodesAtI(std::array<int, 3> cells, int i)
{
    std::vector<std::int32_t> nodes;
    for (int k = 0; k <= cells[2]; ++k)
        for (int j = 0; j <= cells[1]; ++j) nodes.push_back(std::int32_t(i + (cells[0] + 1) * (j + (cells[1] + 1) * k)));
    return nodes;
}

// A box whose rigid motion is removed by symmetry planes through its corner only (xmin, ymin,
// zmin held in their normal direction), so that it can swell or shrink freely; an eigenstrain
// history on every element.
inline void holdBySymmetryPlanesAndSwell(ExplicitSolver& solver, const mesh::HexMesh& box, const EigenstrainHistory& history)
{
    solver.fixNodes(box.nodesOf("xmin"), {true, false, false});
    solver.fixNodes(box.nodesOf("ymin"), {false, true, false});
    solver.fixNodes(box.nodesOf("zmin"), {false, false, true});
    std::vector<std::int32_t> all(box.hexes.size());
    for (std::size_t e = 0; e < all.size(); ++e) all[e] = std::int32_t(e);
    solver.addEigenstrain(all, history);
}

} // namespace softgrain::fem::testing
