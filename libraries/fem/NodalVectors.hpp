#pragma once
// Per-node vectors of the membrane, struct of arrays: positions, velocities, forces.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace softgrain::fem {

struct NodalVectors {
    std::vector<double> x, y, z;
    explicit NodalVectors(std::size_t n = 0) : x(n, 0.0), y(n, 0.0), z(n, 0.0) {}
    std::size_t size() const { return x.size(); }
    Eigen::Vector3d operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }
    void add(std::size_t i, const Eigen::Vector3d& f) { x[i] += f.x(); y[i] += f.y(); z[i] += f.z(); }
    void set(std::size_t i, const Eigen::Vector3d& f) { x[i] = f.x(); y[i] = f.y(); z[i] = f.z(); }
    void setZero()
    {
        std::fill(x.begin(), x.end(), 0.0);
        std::fill(y.begin(), y.end(), 0.0);
        std::fill(z.begin(), z.end(), 0.0);
    }
};

} // namespace softgrain::fem
