#include "mesh/HexMesh.hpp"

#include <algorithm>
#include <stdexcept>

namespace softgrain::mesh {

std::vector<std::int32_t> HexMesh::nodesOf(const std::string& faceGroup) const
{
    const auto it = faceGroups.find(faceGroup);
    if (it == faceGroups.end()) throw std::out_of_range("mesh has no face group '" + faceGroup + "'");
    std::vector<std::int32_t> nodes;
    for (const Quad& q : it->second.faces) nodes.insert(nodes.end(), q.begin(), q.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
}

} // namespace softgrain::mesh
