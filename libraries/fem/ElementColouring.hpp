#pragma once
// Element colouring: no two elements of one colour share a node, so each colour's elements can
// add their forces to the nodes in parallel without races, and every node receives its
// contributions in the same order (colour by colour) whatever the thread count: the assembled
// forces are bitwise independent of the number of threads.
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

// Element indices grouped by colour, ascending within a colour. Greedy colouring: a structured
// hexahedral mesh gets 8 colours.
std::vector<std::vector<std::int32_t>> colourElements(std::span<const mesh::Hex> hexes, std::size_t nodeCount);

} // namespace softgrain::fem
