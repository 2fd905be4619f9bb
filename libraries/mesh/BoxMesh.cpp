#include "mesh/BoxMesh.hpp"

#include <stdexcept>

namespace softgrain::mesh {

HexMesh boxMesh(const Eigen::Vector3d& origin, const Eigen::Vector3d& size, std::array<int, 3> cells)
{
    const int nx = cells[0], ny = cells[1], nz = cells[2];
    if (nx < 1 || ny < 1 || nz < 1) throw std::invalid_argument("boxMesh: every cell count must be at least 1");
    if ((size.array() <= 0.0).any()) throw std::invalid_argument("boxMesh: every size must be positive");

    HexMesh mesh;
    auto id = [&](int i, int j, int k) { return std::int32_t(i + (nx + 1) * (j + (ny + 1) * k)); };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i)
                mesh.nodes.push_back(origin + Eigen::Vector3d(size.x() * i / nx, size.y() * j / ny, size.z() * k / nz));

    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                      id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});

    auto& xmin = mesh.faceGroups["xmin"]; xmin.name = "xmin";
    auto& xmax = mesh.faceGroups["xmax"]; xmax.name = "xmax";
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j) {
            xmin.faces.push_back({id(0, j, k), id(0, j, k + 1), id(0, j + 1, k + 1), id(0, j + 1, k)});
            xmax.faces.push_back({id(nx, j, k), id(nx, j + 1, k), id(nx, j + 1, k + 1), id(nx, j, k + 1)});
        }
    auto& ymin = mesh.faceGroups["ymin"]; ymin.name = "ymin";
    auto& ymax = mesh.faceGroups["ymax"]; ymax.name = "ymax";
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            ymin.faces.push_back({id(i, 0, k), id(i + 1, 0, k), id(i + 1, 0, k + 1), id(i, 0, k + 1)});
            ymax.faces.push_back({id(i, ny, k), id(i, ny, k + 1), id(i + 1, ny, k + 1), id(i + 1, ny, k)});
        }
    auto& zmin = mesh.faceGroups["zmin"]; zmin.name = "zmin";
    auto& zmax = mesh.faceGroups["zmax"]; zmax.name = "zmax";
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            zmin.faces.push_back({id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)});
            zmax.faces.push_back({id(i, j, nz), id(i + 1, j, nz), id(i + 1, j + 1, nz), id(i, j + 1, nz)});
        }
    return mesh;
}

} // namespace softgrain::mesh
