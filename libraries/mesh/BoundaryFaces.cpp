#include "mesh/BoundaryFaces.hpp"

#include <algorithm>
#include <tuple>

#include <Eigen/Geometry>

namespace softgrain::mesh {
namespace {

// The six faces of a hexahedron in gmsh's node order, counter-clockwise seen from outside when
// the hexahedron is right-handed (as in MeshChecks).
constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

} // namespace

std::vector<Quad> boundaryFaces(const HexMesh& mesh)
{
    // Sorting the faces by their sorted node ids puts the two copies of an interior face side by
    // side: O(n log n) and no hash map of 6n entries.
    struct Entry {
        std::array<std::int32_t, 4> key;
        std::int32_t hex;
        std::int8_t face;
    };
    std::vector<Entry> entries;
    entries.reserve(6 * mesh.hexes.size());
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
        for (int f = 0; f < 6; ++f) {
            Entry e{{}, static_cast<std::int32_t>(h), static_cast<std::int8_t>(f)};
            for (int k = 0; k < 4; ++k) e.key[k] = mesh.hexes[h][kHexFaces[f][k]];
            std::sort(e.key.begin(), e.key.end());
            entries.push_back(e);
        }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return std::tie(a.key, a.hex, a.face) < std::tie(b.key, b.hex, b.face); });

    std::vector<std::pair<std::int32_t, std::int8_t>> unshared;
    for (std::size_t i = 0; i < entries.size();) {
        std::size_t j = i + 1;
        while (j < entries.size() && entries[j].key == entries[i].key) ++j;
        if (j == i + 1) unshared.emplace_back(entries[i].hex, entries[i].face);
        i = j;
    }
    std::sort(unshared.begin(), unshared.end());

    std::vector<Quad> faces;
    faces.reserve(unshared.size());
    for (const auto& [h, f] : unshared) {
        const Hex& hex = mesh.hexes[static_cast<std::size_t>(h)];
        Quad q{};
        for (int k = 0; k < 4; ++k) q[k] = hex[kHexFaces[f][k]];
        // The table's order is outward for a right-handed hexahedron; check against the element's
        // own centre rather than trust every mesh to be right-handed.
        Eigen::Vector3d centre = Eigen::Vector3d::Zero(), faceCentre = Eigen::Vector3d::Zero();
        for (const auto n : hex) centre += mesh.nodes[static_cast<std::size_t>(n)] / 8.0;
        for (const auto n : q) faceCentre += mesh.nodes[static_cast<std::size_t>(n)] / 4.0;
        const Eigen::Vector3d normal = (mesh.nodes[q[2]] - mesh.nodes[q[0]]).cross(mesh.nodes[q[3]] - mesh.nodes[q[1]]);
        if (normal.dot(faceCentre - centre) < 0) std::swap(q[1], q[3]);
        faces.push_back(q);
    }
    return faces;
}

} // namespace softgrain::mesh
