#pragma once
// Builds the finger's all-hexahedral mesh with gmsh's built-in CAD kernel and writes it as .msh 4.1.
#include <filesystem>

#include "mesh/GripperGeometry.hpp"

namespace softgrain::gripperMesh {

// A structured cross-section of rectangular patches (transfinite, recombined into quads), the
// cavity patches included, extruded in three segments: bottom cap, chamber length, top cap. The
// two cavity volumes of the middle segment are removed, leaving their faces as the chamber walls.
// Physical groups: volume "membrane"; surfaces "fixed" (z = 0), "tip" (z = -L), "chamber1",
// "chamber2" (each cavity's closed surface) and "outer" (the four sides).
// Restores OpenMP's thread count, which gmsh::initialize() resets to 1.
void writeGripperMesh(const mesh::GripperGeometry& geometry, const std::filesystem::path& mshFile);

} // namespace softgrain::gripperMesh
