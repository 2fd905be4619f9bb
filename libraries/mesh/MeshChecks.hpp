#pragma once
// Geometric checks of a hexahedral mesh: element quality, volumes, and closed surfaces.
#include <span>

#include "mesh/HexMesh.hpp"

namespace softgrain::mesh {

// Scaled Jacobian of a hexahedron: the smallest, over its 8 corners, of the determinant of the
// three unit edge vectors leaving that corner. 1 for a cube, <= 0 for an inverted element.
double scaledJacobian(const NodeCoordinates& nodes, const Hex& hex);

// Exact volume of a trilinear hexahedron (2x2x2 Gauss integration of det J).
double hexVolume(const NodeCoordinates& nodes, const Hex& hex);

double meshVolume(const HexMesh& mesh);

// Signed volume enclosed by a closed face set, by the divergence theorem, positive when the
// normals point outwards from the enclosed region.
double enclosedVolume(const NodeCoordinates& nodes, std::span<const Quad> faces);

struct SurfaceClosure {
    std::size_t edges = 0;
    std::size_t edgesNotShared = 0;     // edges with a face count other than two
    std::size_t edgesSameDirection = 0; // edges traversed the same way by both faces: flipped normals
    bool closedAndConsistent() const { return edges > 0 && edgesNotShared == 0 && edgesSameDirection == 0; }
};
SurfaceClosure checkClosure(std::span<const Quad> faces);

// Makes every hex right-handed (positive Jacobian) and orients every face group's quads to point
// out of the material, by matching each quad to the hexahedron face it lies on. Throws
// std::runtime_error when a group quad is not a face of any hexahedron.
void orientMesh(HexMesh& mesh);

} // namespace softgrain::mesh
