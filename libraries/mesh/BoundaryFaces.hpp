#pragma once
// The boundary of a hexahedral mesh as the elements define it: every hexahedron face that no
// other hexahedron shares. It needs no face groups, so that a check over the whole surface (the
// membrane's self-contact detection) sees every outer face, whichever groups a mesh names.
#include <vector>

#include "mesh/HexMesh.hpp"

namespace softgrain::mesh {

// The unshared faces, each counter-clockwise seen from outside the material (its normal, by the
// right-hand rule, points out of the material, as the face groups' do), in the order of their
// hexahedra.
std::vector<Quad> boundaryFaces(const HexMesh& mesh);

} // namespace softgrain::mesh
