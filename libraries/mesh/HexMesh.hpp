#pragma once
// The membrane mesh as every library sees it: 8-node hexahedra and named node and face groups.
// Nodes are stored struct-of-arrays (one coordinate array per axis) because the hot loops of the
// FE solver and the contact search stream over one coordinate at a time.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace softgrain::mesh {

// gmsh's node order for an 8-node hexahedron: 0-3 the bottom face counter-clockwise seen from
// above (+zeta), 4-7 the top face in the same order.
using Hex = std::array<std::int32_t, 8>;
// A boundary quadrilateral, counter-clockwise seen from the side its normal points to.
using Quad = std::array<std::int32_t, 4>;

struct NodeCoordinates {
    std::vector<double> x, y, z;
    std::size_t size() const { return x.size(); }
    Eigen::Vector3d operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }
    void push_back(const Eigen::Vector3d& p) { x.push_back(p.x()); y.push_back(p.y()); z.push_back(p.z()); }
};

struct FaceGroup {
    std::string name;
    std::vector<Quad> faces;   // normals point out of the membrane material
};

struct HexMesh {
    NodeCoordinates nodes;
    std::vector<Hex> hexes;
    // Physical groups by name: "fixed", "tip", "chamber1", "chamber2", "outer".
    std::map<std::string, FaceGroup> faceGroups;

    // Nodes of a face group, sorted and unique.
    std::vector<std::int32_t> nodesOf(const std::string& faceGroup) const;
};

} // namespace softgrain::mesh
