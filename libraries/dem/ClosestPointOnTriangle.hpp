#pragma once
// Closest point on a triangle to a point, with the Voronoi region it lies in and its barycentric
// weights (Ericson, Real-Time Collision Detection, 2005, Sec. 5.1.5). The region tells a
// particle-wall contact whether it touches the face, an edge or a vertex, which is what removes
// double counting between neighbouring triangles.
#include "dem/Vec3.hpp"

#include <cstdint>

namespace softgrain::dem {

enum class TriangleRegion : std::uint8_t { face, edgeAB, edgeBC, edgeCA, vertexA, vertexB, vertexC };

struct TrianglePoint {
    Vec3 point;
    double weight[3] = {0.0, 0.0, 0.0}; // barycentric weights of a, b, c; they sum to 1
    TriangleRegion region = TriangleRegion::face;
};

[[nodiscard]] inline TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return {a, {1.0, 0.0, 0.0}, TriangleRegion::vertexA};

    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3)
        return {b, {0.0, 1.0, 0.0}, TriangleRegion::vertexB};

    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);
        return {a + v * ab, {1.0 - v, v, 0.0}, TriangleRegion::edgeAB};
    }

    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6)
        return {c, {0.0, 0.0, 1.0}, TriangleRegion::vertexC};

    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);
        return {a + w * ac, {1.0 - w, 0.0, w}, TriangleRegion::edgeCA};
    }

    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + w * (c - b), {0.0, 1.0 - w, w}, TriangleRegion::edgeBC};
    }

    const double denominator = 1.0 / (va + vb + vc);
    const double v = vb * denominator, w = vc * denominator;
    return {a + v * ab + w * ac, {1.0 - v - w, v, w}, TriangleRegion::face};
}

} // namespace softgrain::dem
