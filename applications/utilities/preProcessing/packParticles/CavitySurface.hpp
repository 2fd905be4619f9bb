#pragma once
// The closed surface of one chamber as triangles (each quad of the face group split in two),
// with what the packer asks of it: volume, bounding box, whether a point is inside and how far
// it is from the wall.
#include "dem/Vec3.hpp"
#include "mesh/HexMesh.hpp"

#include <array>
#include <string>
#include <vector>

namespace softgrain::packing {

class CavitySurface {
public:
    // The quads' normals point out of the membrane material, i.e. into the cavity.
    CavitySurface(std::string name, const mesh::NodeCoordinates& nodes, const std::vector<mesh::Quad>& quads);

    [[nodiscard]] const std::string& name() const { return name_; }
    [[nodiscard]] double volume() const { return volume_; }
    [[nodiscard]] dem::Vec3 lower() const { return lower_; }
    [[nodiscard]] dem::Vec3 upper() const { return upper_; }
    // Smallest extent of the bounding box: no particle wider than this can fit.
    [[nodiscard]] double smallestExtent() const;
    // Generalised winding number (van Oosterom & Strackee solid angles): 1 inside, 0 outside,
    // robust to the small gaps a mesh may have.
    [[nodiscard]] bool contains(const dem::Vec3& p) const;
    [[nodiscard]] double distanceToWall(const dem::Vec3& p) const;

    // Node arrays and triangles for a dem::TriangulatedWall (only this cavity's nodes).
    [[nodiscard]] const std::vector<double>& nodeX() const { return x_; }
    [[nodiscard]] const std::vector<double>& nodeY() const { return y_; }
    [[nodiscard]] const std::vector<double>& nodeZ() const { return z_; }
    [[nodiscard]] const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

private:
    [[nodiscard]] dem::Vec3 node(int n) const
    {
        const auto i = static_cast<std::size_t>(n);
        return {x_[i], y_[i], z_[i]};
    }

    std::string name_;
    std::vector<double> x_, y_, z_;
    std::vector<std::array<int, 3>> triangles_;
    double volume_ = 0.0;
    dem::Vec3 lower_, upper_;
};

} // namespace softgrain::packing
