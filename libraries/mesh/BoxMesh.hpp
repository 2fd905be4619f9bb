#pragma once
// A structured hexahedral box: the test mesh for FE validation cases (beams, patches, strips).
#include <array>

#include "mesh/HexMesh.hpp"

namespace softgrain::mesh {

// Cells nx*ny*nz over [origin, origin+size]. Face groups: xmin, xmax, ymin, ymax, zmin, zmax,
// each with outward normals. Node (i,j,k) has index i + (nx+1)*(j + (ny+1)*k).
HexMesh boxMesh(const Eigen::Vector3d& origin, const Eigen::Vector3d& size, std::array<int, 3> cells);

} // namespace softgrain::mesh
