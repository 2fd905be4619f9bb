#include "mesh/MeshParts.hpp"

#include <algorithm>
#include <numeric>

namespace softgrain::mesh {

std::vector<int> nodeParts(const HexMesh& mesh)
{
    // Union-find over the hexahedra's nodes, each root the lowest node of its set.
    std::vector<std::int32_t> parent(mesh.nodes.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](std::int32_t n) {
        while (parent[n] != n) n = parent[n] = parent[parent[n]];
        return n;
    };
    for (const Hex& h : mesh.hexes)
        for (std::size_t k = 1; k < h.size(); ++k) {
            const std::int32_t a = root(h[0]), b = root(h[k]);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    std::vector<int> part(mesh.nodes.size(), -1);
    int parts = 0;
    for (std::size_t n = 0; n < part.size(); ++n) {
        const auto r = static_cast<std::size_t>(root(static_cast<std::int32_t>(n)));
        if (part[r] < 0) part[r] = parts++;   // r <= n: a root is its set's lowest node
        part[n] = part[r];
    }
    return part;
}

std::vector<std::vector<std::int32_t>> splitByPart(std::span<const std::int32_t> nodes, std::span<const int> part)
{
    int highest = -1;
    for (const auto n : nodes) highest = std::max(highest, part[static_cast<std::size_t>(n)]);
    std::vector<std::vector<std::int32_t>> split(static_cast<std::size_t>(highest + 1));
    for (const auto n : nodes) split[static_cast<std::size_t>(part[static_cast<std::size_t>(n)])].push_back(n);
    std::erase_if(split, [](const auto& s) { return s.empty(); });
    return split;
}

} // namespace softgrain::mesh
