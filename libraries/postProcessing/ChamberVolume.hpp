#pragma once
// Chamber volumes from the deformed cavity surfaces (paper's volume ratio J, Sec. 3.3.2).
//
// A cavity's face group is a closed surface whose normals point out of the membrane material,
// that is *into* the cavity; the divergence theorem with these normals gives minus the enclosed
// volume, hence the sign. The sum is exact for bilinear faces (mesh::enclosedVolume).
#include <span>
#include <string>
#include <vector>

#include "mesh/HexMesh.hpp"

namespace softgrain::postProcessing {

double cavityVolume(const mesh::NodeCoordinates& positions, std::span<const mesh::Quad> cavityFaces);

// "chamber1", "chamber2", ... as far as the mesh has them (a single-chamber finger has one).
std::vector<std::string> chamberGroups(const mesh::HexMesh& mesh);

} // namespace softgrain::postProcessing
