#include "mesh/MeshChecks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <Eigen/Dense>

namespace softgrain::mesh {
namespace {

// Corner c's three neighbours along the local xi, eta, zeta directions (right-handed order).
constexpr int cornerNeighbours[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

// The six faces with gmsh node order, counter-clockwise seen from outside a right-handed hex.
constexpr int hexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

constexpr double corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};

std::array<std::int32_t, 4> sortedKey(const Quad& q)
{
    std::array<std::int32_t, 4> key = q;
    std::sort(key.begin(), key.end());
    return key;
}

} // namespace

double scaledJacobian(const NodeCoordinates& nodes, const Hex& hex)
{
    double smallest = 1.0;
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d p = nodes[hex[c]];
        Eigen::Matrix3d edges;
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d e = nodes[hex[cornerNeighbours[c][k]]] - p;
            const double length = e.norm();
            if (length == 0.0) return -1.0;
            edges.col(k) = e / length;
        }
        smallest = std::min(smallest, edges.determinant());
    }
    return smallest;
}

double hexVolume(const NodeCoordinates& nodes, const Hex& hex)
{
    const double g = 1.0 / std::sqrt(3.0);
    double volume = 0.0;
    for (int gp = 0; gp < 8; ++gp) {
        const double xi = corner[gp][0] * g, eta = corner[gp][1] * g, zeta = corner[gp][2] * g;
        Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
        for (int a = 0; a < 8; ++a) {
            const Eigen::Vector3d dN(corner[a][0] * (1 + corner[a][1] * eta) * (1 + corner[a][2] * zeta) / 8,
                                     corner[a][1] * (1 + corner[a][0] * xi) * (1 + corner[a][2] * zeta) / 8,
                                     corner[a][2] * (1 + corner[a][0] * xi) * (1 + corner[a][1] * eta) / 8);
            jacobian += nodes[hex[a]] * dN.transpose();
        }
        volume += jacobian.determinant();
    }
    return volume;
}

double meshVolume(const HexMesh& mesh)
{
    double volume = 0.0;
    for (const auto& hex : mesh.hexes) volume += hexVolume(mesh.nodes, hex);
    return volume;
}

double enclosedVolume(const NodeCoordinates& nodes, std::span<const Quad> faces)
{
    // The flux of x/3 through a bilinear (possibly warped) quad is exactly the mean of its two
    // triangulations' fluxes, so the sum is exact for the faces of a trilinear mesh.
    double sixVolume = 0.0;
    for (const Quad& q : faces) {
        const Eigen::Vector3d a = nodes[q[0]], b = nodes[q[1]], c = nodes[q[2]], d = nodes[q[3]];
        sixVolume += 0.5 * (a.dot(b.cross(c)) + a.dot(c.cross(d)) + b.dot(c.cross(d)) + b.dot(d.cross(a)));
    }
    return sixVolume / 6.0;
}

SurfaceClosure checkClosure(std::span<const Quad> faces)
{
    std::map<std::pair<std::int32_t, std::int32_t>, std::pair<int, int>> edges;   // (forward, backward) counts
    for (const Quad& q : faces)
        for (int k = 0; k < 4; ++k) {
            const std::int32_t a = q[k], b = q[(k + 1) % 4];
            auto& count = edges[{std::min(a, b), std::max(a, b)}];
            (a < b ? count.first : count.second)++;
        }
    SurfaceClosure result;
    result.edges = edges.size();
    for (const auto& [edge, count] : edges) {
        if (count.first + count.second != 2) ++result.edgesNotShared;
        else if (count.first != 1) ++result.edgesSameDirection;
    }
    return result;
}

void orientMesh(HexMesh& mesh)
{
    for (auto& hex : mesh.hexes)
        if (hexVolume(mesh.nodes, hex) < 0.0) {
            std::swap_ranges(hex.begin(), hex.begin() + 4, hex.begin() + 4);
        }

    std::map<std::array<std::int32_t, 4>, Quad> outwardFaces;
    for (const auto& hex : mesh.hexes)
        for (const auto& f : hexFaces) {
            const Quad face{hex[f[0]], hex[f[1]], hex[f[2]], hex[f[3]]};
            outwardFaces[sortedKey(face)] = face;
        }
    for (auto& [name, group] : mesh.faceGroups)
        for (Quad& q : group.faces) {
            const auto it = outwardFaces.find(sortedKey(q));
            if (it == outwardFaces.end()) throw std::runtime_error("face group '" + name + "' has a quadrilateral that is not a face of any hexahedron");
            q = it->second;
        }
}

} // namespace softgrain::mesh
