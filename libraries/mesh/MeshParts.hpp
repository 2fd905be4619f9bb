#pragma once
// The separate pieces of a mesh: a gripper's fingers share no node, so each is one part. Used to
// give every finger its own end board and to book an object's contact force finger by finger.
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/HexMesh.hpp"

namespace softgrain::mesh {

// For each node the part it belongs to (nodes joined through the hexahedra), numbered 0, 1, ...
// in the order of each part's lowest node; a node of no hexahedron is a part of its own.
std::vector<int> nodeParts(const HexMesh& mesh);

// The given nodes split by part, parts in increasing order, each list keeping the given order.
std::vector<std::vector<std::int32_t>> splitByPart(std::span<const std::int32_t> nodes, std::span<const int> part);

} // namespace softgrain::mesh
