#pragma once
// VTK XML files for ParaView: hexahedral meshes and face sets (.vtu), particles (.vtp) and time
// series (.pvd). Binary, zlib-compressed, and written atomically (temporary name, then rename).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "mesh/HexMesh.hpp"

namespace softgrain::io {

struct DataArray {
    std::string name;
    int components = 1;
    std::vector<double> values;   // size = components * number of points (or cells)
};

void writeHexMeshVtu(const std::filesystem::path& file, const mesh::NodeCoordinates& nodes, std::span<const mesh::Hex> hexes,
                     std::span<const DataArray> pointData = {}, std::span<const DataArray> cellData = {});

void writeQuadsVtu(const std::filesystem::path& file, const mesh::NodeCoordinates& nodes, std::span<const mesh::Quad> quads,
                   std::span<const DataArray> cellData = {});

void writeParticlesVtp(const std::filesystem::path& file, std::span<const double> x, std::span<const double> y,
                       std::span<const double> z, std::span<const DataArray> pointData = {});

// A rigid object's surface for ParaView, from its analytic shape (fem::ObjectGeometry) placed at
// its pose: VTK's own sphere, cylinder and cube sources, turned and moved.
struct ObjectSurface {
    enum class Shape { sphere, cylinder, box } shape = Shape::sphere;
    double radius = 0, length = 0;            // sphere, cylinder (its axis the object's z)
    double size[3] = {0, 0, 0};               // box edges along the object's axes
    double centre[3] = {0, 0, 0};
    double rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};   // object axes to world, row by row
};
void writeObjectVtp(const std::filesystem::path& file, const ObjectSurface& object);

struct SeriesEntry {
    double time;
    std::string file;   // relative to the .pvd
    int part = 0;
};
void writePvd(const std::filesystem::path& file, std::span<const SeriesEntry> entries);

} // namespace softgrain::io
