#include "postProcessing/ChamberVolume.hpp"

#include "mesh/MeshChecks.hpp"

namespace softgrain::postProcessing {

double cavityVolume(const mesh::NodeCoordinates& positions, std::span<const mesh::Quad> cavityFaces)
{
    return -mesh::enclosedVolume(positions, cavityFaces);
}

std::vector<std::string> chamberGroups(const mesh::HexMesh& mesh)
{
    std::vector<std::string> names;
    for (int k = 1; mesh.faceGroups.count("chamber" + std::to_string(k)); ++k) names.push_back("chamber" + std::to_string(k));
    return names;
}

} // namespace softgrain::postProcessing
