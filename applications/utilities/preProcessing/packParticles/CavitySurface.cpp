#include "CavitySurface.hpp"

#include "dem/ClosestPointOnTriangle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

namespace softgrain::packing {

using dem::Vec3;

CavitySurface::CavitySurface(std::string name, const mesh::NodeCoordinates& nodes, const std::vector<mesh::Quad>& quads)
    : name_(std::move(name))
{
    if (quads.empty())
        throw std::invalid_argument("cavity '" + name_ + "' has no faces");
    std::map<int, int> local; // mesh node -> cavity node
    const auto localNode = [&](int meshNode) {
        const auto [it, inserted] = local.try_emplace(meshNode, static_cast<int>(x_.size()));
        if (inserted) {
            const auto i = static_cast<std::size_t>(meshNode);
            x_.push_back(nodes.x[i]);
            y_.push_back(nodes.y[i]);
            z_.push_back(nodes.z[i]);
        }
        return it->second;
    };
    for (const auto& q : quads) {
        const int a = localNode(q[0]), b = localNode(q[1]), c = localNode(q[2]), d = localNode(q[3]);
        triangles_.push_back({a, b, c});
        triangles_.push_back({a, c, d});
    }
    // Divergence theorem; the normals point into the cavity, hence the minus sign.
    double sixVolume = 0.0;
    for (const auto& t : triangles_)
        sixVolume += dot(node(t[0]), cross(node(t[1]), node(t[2])));
    volume_ = -sixVolume / 6.0;
    if (!(volume_ > 0.0))
        throw std::invalid_argument("cavity '" + name_ + "': surface encloses no volume (orientation?)");
    lower_ = {*std::min_element(x_.begin(), x_.end()), *std::min_element(y_.begin(), y_.end()),
              *std::min_element(z_.begin(), z_.end())};
    upper_ = {*std::max_element(x_.begin(), x_.end()), *std::max_element(y_.begin(), y_.end()),
              *std::max_element(z_.begin(), z_.end())};
}

double CavitySurface::smallestExtent() const
{
    return std::min({upper_.x - lower_.x, upper_.y - lower_.y, upper_.z - lower_.z});
}

bool CavitySurface::contains(const Vec3& p) const
{
    double solidAngle = 0.0;
    for (const auto& t : triangles_) {
        const Vec3 a = node(t[0]) - p, b = node(t[1]) - p, c = node(t[2]) - p;
        const double la = norm(a), lb = norm(b), lc = norm(c);
        const double numerator = dot(a, cross(b, c));
        const double denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
        solidAngle += 2.0 * std::atan2(numerator, denominator);
    }
    // Inward normals make the enclosed solid angle -4 pi.
    return -solidAngle / (4.0 * std::numbers::pi) > 0.5;
}

double CavitySurface::distanceToWall(const Vec3& p) const
{
    double nearest2 = std::numeric_limits<double>::max();
    for (const auto& t : triangles_)
        nearest2 = std::min(nearest2, squaredNorm(p - dem::closestPointOnTriangle(p, node(t[0]), node(t[1]), node(t[2])).point));
    return std::sqrt(nearest2);
}

} // namespace softgrain::packing
