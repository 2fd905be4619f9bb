#pragma once
// The elements around each node, with the node's place in each (compressed rows): what a gather
// over a node's elements walks, so that per-node sums need no atomics and come out in one order.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fem/NodalVectors.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

struct NodeElementAdjacency {
    std::vector<std::int32_t> start;     // node i's entries are [start[i], start[i + 1])
    std::vector<std::int32_t> element;
    std::vector<std::int8_t> local;      // the node's index 0..7 in that element

    NodeElementAdjacency(std::span<const mesh::Hex> hexes, std::size_t nodeCount) : start(nodeCount + 1, 0)
    {
        for (const auto& hex : hexes)
            for (auto n : hex) ++start[n + 1];
        for (std::size_t i = 0; i < nodeCount; ++i) start[i + 1] += start[i];
        element.resize(start.back());
        local.resize(start.back());
        std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t e = 0; e < hexes.size(); ++e)
            for (int a = 0; a < 8; ++a) {
                const auto n = hexes[e][a];
                element[fill[n]] = static_cast<std::int32_t>(e);
                local[fill[n]] = static_cast<std::int8_t>(a);
                ++fill[n];
            }
    }

    // Per entry, in the order of the entries: share_e(node) of each of the node's elements, for
    // gathers that walk the entries in order instead of looking each share up in its element.
    std::vector<double> entryShares(std::span<const std::array<double, 8>> share) const
    {
        std::vector<double> shares(element.size());
        for (std::size_t k = 0; k < element.size(); ++k) shares[k] = share[element[k]][local[k]];
        return shares;
    }

    // sum over the node's elements e of share_e(node) * perElement[e], the shares from entryShares:
    // the same sum in the same order as the gather below, with one element's three values together.
    Eigen::Vector3d gather(std::size_t node, std::span<const double> entryShare, std::span<const std::array<double, 3>> perElement) const
    {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (auto k = start[node]; k < start[node + 1]; ++k) {
            const auto& value = perElement[element[k]];
            sum += entryShare[k] * Eigen::Vector3d(value[0], value[1], value[2]);
        }
        return sum;
    }

    // sum over the node's elements e of share_e(node) * perElement[e]
    Eigen::Vector3d gather(std::size_t node, std::span<const std::array<double, 8>> share, const NodalVectors& perElement) const
    {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (auto k = start[node]; k < start[node + 1]; ++k) sum += share[element[k]][local[k]] * perElement[element[k]];
        return sum;
    }
};

} // namespace softgrain::fem
