#pragma once
// Small helpers the ExplicitSolver source files share: component access, gather/scatter of an
// element's nodes. Internal to libraries/fem (not part of the API).
#include <cstdint>

#include "fem/ExplicitSolver.hpp"
#include "fem/HexGeometry.hpp"

namespace softgrain::fem::detail {


// Loops shorter than this run serially: a parallel region costs more than a few hundred elements.
inline constexpr std::int64_t kParallelThreshold = 256;

inline double& component(NodalVectors& v, std::size_t i, int c) { return c == 0 ? v.x[i] : (c == 1 ? v.y[i] : v.z[i]); }
inline double component(const NodalVectors& v, std::size_t i, int c) { return c == 0 ? v.x[i] : (c == 1 ? v.y[i] : v.z[i]); }

inline Matrix38 gather(const NodalVectors& v, const mesh::Hex& hex)
{
    Matrix38 m;
    for (int a = 0; a < 8; ++a) m.col(a) << v.x[hex[a]], v.y[hex[a]], v.z[hex[a]];
    return m;
}

inline void scatterAdd(NodalVectors& f, const mesh::Hex& hex, const Matrix38& m)
{
    for (int a = 0; a < 8; ++a) {
        f.x[hex[a]] += m(0, a);
        f.y[hex[a]] += m(1, a);
        f.z[hex[a]] += m(2, a);
    }
}

inline NodalVectors fromCoordinates(const mesh::NodeCoordinates& c)
{
    NodalVectors v;
    v.x = c.x;
    v.y = c.y;
    v.z = c.z;
    return v;
}


} // namespace softgrain::fem::detail
