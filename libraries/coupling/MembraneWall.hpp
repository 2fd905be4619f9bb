#pragma once
// The membrane's cavity surfaces as the particles see them: a DEM triangulated wall over the
// nodes of the chamber face groups, moved to the deformed FE positions every coupling step. The
// way back, the wall's node reactions as the membrane's loads, is ContactReaction's.
//
// Each quad face is split into two triangles. A contact's reaction goes to the triangle's three
// nodes with the contact point's barycentric weights, equal and opposite to the particle's force:
// linear momentum is conserved exactly.
#include <cstdint>
#include <string>
#include <vector>

#include "dem/TriangulatedWall.hpp"
#include "fem/ExplicitSolver.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::coupling {

class MembraneWall {
public:
    MembraneWall(const mesh::HexMesh& mesh, const std::vector<std::string>& faceGroups, int wallMaterial);

    // Builds the wall in the reference configuration (moved later with updateWall), with the
    // membrane's lumped nodal masses.
    dem::TriangulatedWall makeWall(const fem::ExplicitSolver& fem) const;
    // Stage 1 of a coupling cycle: the wall takes the FE surface's positions and velocities.
    void updateWall(dem::TriangulatedWall& wall, const fem::ExplicitSolver& fem);

    std::span<const std::int32_t> meshNodes() const { return meshNode_; }
    std::size_t triangleCount() const { return triangles_.size(); }

private:
    std::vector<std::int32_t> meshNode_;          // wall node -> mesh node
    std::vector<std::array<int, 3>> triangles_;   // over wall nodes
    std::vector<double> x_, y_, z_, vx_, vy_, vz_;
    int material_;
};

} // namespace softgrain::coupling
