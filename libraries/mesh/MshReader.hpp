#pragma once
// Reads gmsh's .msh format 4.1 (ASCII) without gmsh: the solver and the packer need the mesh but
// not a mesher (and gmsh::initialize() would reset OpenMP's thread count).
//
// Only 8-node hexahedra (type 5) in a 3-D physical group and 4-node quadrilaterals (type 3) in
// 2-D physical groups are kept; the quads' orientation is made to point out of the material.
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "mesh/HexMesh.hpp"

namespace softgrain::mesh {

// Throws core::InputError naming the file and line for a missing, truncated or malformed file.
HexMesh readMsh(const std::filesystem::path& file);
// The same from a stream; `name` is what errors call the file.
HexMesh readMsh(std::istream& in, const std::string& name);

// Throws core::InputError when any of the named face groups is missing, listing those present.
void requireFaceGroups(const HexMesh& mesh, const std::filesystem::path& file, const std::vector<std::string>& names);

} // namespace softgrain::mesh
