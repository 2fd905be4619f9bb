#include "fem/ElementColouring.hpp"

#include <bit>
#include <stdexcept>

namespace softgrain::fem {

std::vector<std::vector<std::int32_t>> colourElements(std::span<const mesh::Hex> hexes, std::size_t nodeCount)
{
    std::vector<std::uint64_t> coloursAtNode(nodeCount, 0);
    std::vector<std::vector<std::int32_t>> colours;
    for (std::size_t e = 0; e < hexes.size(); ++e) {
        std::uint64_t used = 0;
        for (auto n : hexes[e]) used |= coloursAtNode[n];
        if (~used == 0) throw std::runtime_error("colourElements: more than 64 elements share one node");
        const int colour = std::countr_one(used);
        for (auto n : hexes[e]) coloursAtNode[n] |= std::uint64_t{1} << colour;
        if (colour >= int(colours.size())) colours.resize(colour + 1);
        colours[colour].push_back(std::int32_t(e));
    }
    return colours;
}

} // namespace softgrain::fem
