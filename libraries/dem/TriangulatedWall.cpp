#include "dem/TriangulatedWall.hpp"

#include "dem/ClosestPointOnTriangle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace softgrain::dem {

TriangulatedWall::TriangulatedWall(std::vector<double> nodeX, std::vector<double> nodeY, std::vector<double> nodeZ,
                                   std::vector<std::array<int, 3>> triangles, int material)
    : x_(std::move(nodeX)), y_(std::move(nodeY)), z_(std::move(nodeZ)), triangles_(std::move(triangles)),
      material_(material)
{
    const std::size_t n = x_.size();
    if (y_.size() != n || z_.size() != n)
        throw std::invalid_argument("triangulated wall: node coordinate arrays differ in length");
    for (std::size_t t = 0; t < triangles_.size(); ++t)
        for (const int node : triangles_[t])
            if (node < 0 || static_cast<std::size_t>(node) >= n)
                throw std::out_of_range("triangulated wall: triangle " + std::to_string(t) + " refers to node " +
                                        std::to_string(node) + " of " + std::to_string(n));
    vx_.assign(n, 0.0);
    vy_.assign(n, 0.0);
    vz_.assign(n, 0.0);
    nodeFx_.assign(n, 0.0);
    nodeFy_.assign(n, 0.0);
    nodeFz_.assign(n, 0.0);
    builtX_ = x_;
    builtY_ = y_;
    builtZ_ = z_;
    nodesMoved();

    // Unique edges: sort (lower node, upper node, triangle, local edge) and number the runs.
    struct EdgeUse {
        int lower, upper, triangle, local;
    };
    std::vector<EdgeUse> uses;
    uses.reserve(3 * triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t)
        for (int local = 0; local < 3; ++local) {
            const int a = triangles_[t][static_cast<std::size_t>(local)];
            const int b = triangles_[t][static_cast<std::size_t>((local + 1) % 3)];
            uses.push_back({std::min(a, b), std::max(a, b), static_cast<int>(t), local});
        }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& l, const EdgeUse& r) {
        return l.lower != r.lower ? l.lower < r.lower : l.upper < r.upper;
    });
    triangleEdges_.assign(triangles_.size(), {-1, -1, -1});
    for (std::size_t u = 0; u < uses.size(); ++u) {
        if (u == 0 || uses[u].lower != uses[u - 1].lower || uses[u].upper != uses[u - 1].upper)
            edgeNodes_.push_back({uses[u].lower, uses[u].upper});
        triangleEdges_[static_cast<std::size_t>(uses[u].triangle)][static_cast<std::size_t>(uses[u].local)] =
            static_cast<int>(edgeNodes_.size()) - 1;
    }
}

void TriangulatedWall::setNodePositions(std::span<const double> x, std::span<const double> y, std::span<const double> z)
{
    if (x.size() != nodeCount() || y.size() != nodeCount() || z.size() != nodeCount())
        throw std::invalid_argument("triangulated wall: setNodePositions expects " + std::to_string(nodeCount()) +
                                    " nodes");
    std::copy(x.begin(), x.end(), x_.begin());
    std::copy(y.begin(), y.end(), y_.begin());
    std::copy(z.begin(), z.end(), z_.begin());
    nodesMoved();
}

void TriangulatedWall::refreshPlanes()
{
    planes_.resize(triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        const auto& tri = triangles_[t];
        const Vec3 a = node(static_cast<std::size_t>(tri[0])), b = node(static_cast<std::size_t>(tri[1])),
                   c = node(static_cast<std::size_t>(tri[2]));
        const Vec3 faceNormal = cross(b - a, c - a);
        const double twiceArea = norm(faceNormal);
        TrianglePlane& plane = planes_[t];
        plane.normal = twiceArea > 0.0 ? (1.0 / twiceArea) * faceNormal : Vec3{};
        plane.offset = dot(plane.normal, a);
    }
    copyCandidatePlanes();
}

void TriangulatedWall::copyCandidatePlanes()
{
    candidatePlane_.resize(candidateTriangle_.size());
    for (std::size_t k = 0; k < candidateTriangle_.size(); ++k)
        candidatePlane_[k] = planes_[static_cast<std::size_t>(candidateTriangle_[k])];
}

void TriangulatedWall::setNodeVelocities(std::span<const double> vx, std::span<const double> vy,
                                         std::span<const double> vz)
{
    if (vx.size() != nodeCount() || vy.size() != nodeCount() || vz.size() != nodeCount())
        throw std::invalid_argument("triangulated wall: setNodeVelocities expects " + std::to_string(nodeCount()) +
                                    " nodes");
    std::copy(vx.begin(), vx.end(), vx_.begin());
    std::copy(vy.begin(), vy.end(), vy_.begin());
    std::copy(vz.begin(), vz.end(), vz_.begin());
}

void TriangulatedWall::advance(double dt)
{
    for (std::size_t n = 0; n < nodeCount(); ++n) {
        x_[n] += dt * vx_[n];
        y_[n] += dt * vy_[n];
        z_[n] += dt * vz_[n];
    }
    nodesMoved();
}

Vec3 TriangulatedWall::totalNodeForce() const
{
    Vec3 total;
    for (std::size_t n = 0; n < nodeCount(); ++n)
        total += Vec3{nodeFx_[n], nodeFy_[n], nodeFz_[n]};
    return total;
}

void TriangulatedWall::nodesMoved()
{
    refreshPlanes();
    displacementSinceBuild_.reset();
}

double TriangulatedWall::largestNodeDisplacementSinceBuild() const
{
    // Asked at every DEM step; a wall the coupling moves changes once per FE step.
    if (displacementSinceBuild_) return *displacementSinceBuild_;
    double largest2 = 0.0;
    for (std::size_t n = 0; n < nodeCount(); ++n) {
        const double dx = x_[n] - builtX_[n], dy = y_[n] - builtY_[n], dz = z_[n] - builtZ_[n];
        largest2 = std::max(largest2, dx * dx + dy * dy + dz * dz);
    }
    displacementSinceBuild_ = std::sqrt(largest2);
    return *displacementSinceBuild_;
}

void TriangulatedWall::rebuildCandidates(const ParticleData& particles, const CellGrid& grid, double skin)
{
    const std::size_t n = particles.size();
    contacts_.resize(n);
    const double reachAll = particles.largestRadius() + skin;
    const auto dims = grid.dimensions();

    std::vector<std::array<int, 2>> pairs; // (particle, triangle)
    for (std::size_t t = 0; t < triangleCount(); ++t) {
        const auto& tri = triangles_[t];
        const Vec3 a = node(static_cast<std::size_t>(tri[0])), b = node(static_cast<std::size_t>(tri[1])),
                   c = node(static_cast<std::size_t>(tri[2]));
        const auto low = grid.cellOf(std::min({a.x, b.x, c.x}) - reachAll, std::min({a.y, b.y, c.y}) - reachAll,
                                     std::min({a.z, b.z, c.z}) - reachAll);
        const auto high = grid.cellOf(std::max({a.x, b.x, c.x}) + reachAll, std::max({a.y, b.y, c.y}) + reachAll,
                                      std::max({a.z, b.z, c.z}) + reachAll);
        for (int k = low[2]; k <= std::min(high[2], dims[2] - 1); ++k)
            for (int j = low[1]; j <= std::min(high[1], dims[1] - 1); ++j)
                for (int i = low[0]; i <= std::min(high[0], dims[0] - 1); ++i)
                    for (const int p : grid.pointsInCell(grid.linearIndex(i, j, k))) {
                        const auto ps = static_cast<std::size_t>(p);
                        const Vec3 centre = particles.position(ps);
                        const double reach = particles.radius[ps] + skin;
                        if (squaredNorm(centre - closestPointOnTriangle(centre, a, b, c).point) < reach * reach)
                            pairs.push_back({p, static_cast<int>(t)});
                    }
    }
    // Rows per particle, triangles in increasing order (the triangle loop above is ordered).
    candidateStart_.assign(n + 1, 0);
    for (const auto& pair : pairs)
        ++candidateStart_[static_cast<std::size_t>(pair[0]) + 1];
    for (std::size_t p = 0; p < n; ++p)
        candidateStart_[p + 1] += candidateStart_[p];
    candidateTriangle_.resize(pairs.size());
    std::vector<std::size_t> fill(candidateStart_.begin(), candidateStart_.end() - 1);
    for (const auto& pair : pairs)
        candidateTriangle_[fill[static_cast<std::size_t>(pair[0])]++] = pair[1];
    copyCandidatePlanes();

    builtX_ = x_;
    builtY_ = y_;
    builtZ_ = z_;
    displacementSinceBuild_ = 0.0;
}

WallFeature TriangulatedWall::featureOf(int triangle, int regionIndex) const
{
    const auto t = static_cast<std::size_t>(triangle);
    switch (static_cast<TriangleRegion>(regionIndex)) {
    case TriangleRegion::face: return {WallFeature::Kind::face, triangle};
    case TriangleRegion::edgeAB: return {WallFeature::Kind::edge, triangleEdges_[t][0]};
    case TriangleRegion::edgeBC: return {WallFeature::Kind::edge, triangleEdges_[t][1]};
    case TriangleRegion::edgeCA: return {WallFeature::Kind::edge, triangleEdges_[t][2]};
    case TriangleRegion::vertexA: return {WallFeature::Kind::vertex, triangles_[t][0]};
    case TriangleRegion::vertexB: return {WallFeature::Kind::vertex, triangles_[t][1]};
    case TriangleRegion::vertexC: return {WallFeature::Kind::vertex, triangles_[t][2]};
    }
    return {};
}

bool TriangulatedWall::edgeBoundsFaceContact(int edge, std::span<const WallContact> kept) const
{
    for (const auto& c : kept)
        if (c.feature.kind == WallFeature::Kind::face) {
            const auto& edges = triangleEdges_[static_cast<std::size_t>(c.triangle)];
            if (edges[0] == edge || edges[1] == edge || edges[2] == edge)
                return true;
        }
    return false;
}

bool TriangulatedWall::vertexOnKeptFeature(int node, std::span<const WallContact> kept) const
{
    for (const auto& c : kept) {
        if (c.feature.kind == WallFeature::Kind::face) {
            const auto& tri = triangles_[static_cast<std::size_t>(c.triangle)];
            if (tri[0] == node || tri[1] == node || tri[2] == node)
                return true;
        } else if (c.feature.kind == WallFeature::Kind::edge) {
            const auto& ends = edgeNodes_[static_cast<std::size_t>(c.feature.id)];
            if (ends[0] == node || ends[1] == node)
                return true;
        }
    }
    return false;
}

void TriangulatedWall::updateContacts(std::size_t particle, const Vec3& centre, double radius,
                                      WallContactScratch& scratch)
{
    auto& kept = contacts_[particle];
    const std::size_t firstCandidate = candidateStart_[particle], endCandidate = candidateStart_[particle + 1];
    // Most particles are away from the wall: nothing to find and no spring to hand on.
    if (firstCandidate == endCandidate && kept.empty())
        return;
    // A candidate whose plane is farther than the radius cannot touch (the distance to a triangle
    // is at least that to its plane). The margin, 1e-9 of the radius, is far above the round-off
    // of either distance, so that exactly the contacts of the closest-point test are found.
    const double planeReach = radius * (1.0 + 1e-9);
    auto& found = scratch.found;
    found.clear();
    for (std::size_t k = firstCandidate; k < endCandidate; ++k) {
        const int t = candidateTriangle_[k];
        const TrianglePlane& plane = candidatePlane_[k];
        if (std::abs(dot(plane.normal, centre) - plane.offset) >= planeReach)
            continue;
        const auto& tri = triangles_[static_cast<std::size_t>(t)];
        const Vec3 a = node(static_cast<std::size_t>(tri[0])), b = node(static_cast<std::size_t>(tri[1])),
                   c = node(static_cast<std::size_t>(tri[2]));
        const TrianglePoint closest = closestPointOnTriangle(centre, a, b, c);
        const Vec3 gap = centre - closest.point;
        const double distance2 = squaredNorm(gap);
        if (distance2 >= radius * radius)
            continue;
        const double distance = std::sqrt(distance2);
        Vec3 normal;
        if (distance > 0.0) {
            normal = (1.0 / distance) * gap;
        } else { // centre exactly on the surface: fall back to the face normal
            normal = plane.normal;
        }
        WallContact contact;
        contact.feature = featureOf(t, static_cast<int>(closest.region));
        contact.triangle = t;
        contact.weight = {closest.weight[0], closest.weight[1], closest.weight[2]};
        contact.point = closest.point;
        contact.normal = normal;
        contact.overlap = radius - distance;
        found.push_back(contact);
    }

    // Copied, not swapped: each particle keeps its own buffer, so that a particle in contact does
    // not inherit the empty buffer of one that had none and allocate again.
    auto& previous = scratch.previous;
    previous.assign(kept.begin(), kept.end());
    kept.clear();
    for (const auto kind : {WallFeature::Kind::face, WallFeature::Kind::edge, WallFeature::Kind::vertex})
        for (const auto& c : found) {
            if (c.feature.kind != kind)
                continue;
            const bool duplicate = std::any_of(kept.begin(), kept.end(),
                                               [&](const WallContact& k) { return k.feature == c.feature; });
            if (duplicate)
                continue;
            if (kind == WallFeature::Kind::edge && edgeBoundsFaceContact(c.feature.id, kept))
                continue;
            if (kind == WallFeature::Kind::vertex && vertexOnKeptFeature(c.feature.id, kept))
                continue;
            kept.push_back(c);
        }

    // Hand the springs on: same feature first, then the nearest previous contact within a radius.
    scratch.previousTaken.assign(previous.size(), 0);
    scratch.keptMatched.assign(kept.size(), 0);
    for (std::size_t k = 0; k < kept.size(); ++k)
        for (std::size_t p = 0; p < previous.size(); ++p)
            if (!scratch.previousTaken[p] && previous[p].feature == kept[k].feature) {
                kept[k].shear = previous[p].shear;
                scratch.previousTaken[p] = 1;
                scratch.keptMatched[k] = 1;
                break;
            }
    for (std::size_t k = 0; k < kept.size(); ++k) {
        if (scratch.keptMatched[k])
            continue;
        std::size_t nearest = previous.size();
        double nearest2 = radius * radius;
        for (std::size_t p = 0; p < previous.size(); ++p) {
            const double d2 = squaredNorm(previous[p].point - kept[k].point);
            if (!scratch.previousTaken[p] && d2 < nearest2) {
                nearest = p;
                nearest2 = d2;
            }
        }
        if (nearest < previous.size()) {
            kept[k].shear = previous[nearest].shear;
            scratch.previousTaken[nearest] = 1;
        }
    }
}

void TriangulatedWall::setNodeMasses(std::span<const double> mass)
{
    if (mass.size() != x_.size()) throw std::invalid_argument("TriangulatedWall::setNodeMasses: one mass per node expected");
    if (!std::all_of(mass.begin(), mass.end(), [](double m) { return m > 0.0; }))
        throw std::invalid_argument("TriangulatedWall::setNodeMasses: node masses must be positive");
    inverseMass_.resize(mass.size());
    std::transform(mass.begin(), mass.end(), inverseMass_.begin(), [](double m) { return 1.0 / m; });
}

double TriangulatedWall::mobilityAt(const WallContact& contact) const
{
    if (inverseMass_.empty()) return 0.0;
    const auto& tri = triangles_[static_cast<std::size_t>(contact.triangle)];
    double mobility = 0.0;
    for (std::size_t k = 0; k < 3; ++k)
        mobility += contact.weight[k] * contact.weight[k] * inverseMass_[static_cast<std::size_t>(tri[k])];
    return mobility;
}

Vec3 TriangulatedWall::velocityAt(const WallContact& contact) const
{
    const auto& tri = triangles_[static_cast<std::size_t>(contact.triangle)];
    Vec3 v;
    for (std::size_t k = 0; k < 3; ++k)
        v += contact.weight[k] * nodeVelocity(static_cast<std::size_t>(tri[k]));
    return v;
}

void TriangulatedWall::accumulateNodeReactions()
{
    std::fill(nodeFx_.begin(), nodeFx_.end(), 0.0);
    std::fill(nodeFy_.begin(), nodeFy_.end(), 0.0);
    std::fill(nodeFz_.begin(), nodeFz_.end(), 0.0);
    for (const auto& particleContacts : contacts_)
        for (const auto& c : particleContacts) {
            const auto& tri = triangles_[static_cast<std::size_t>(c.triangle)];
            for (std::size_t k = 0; k < 3; ++k) {
                const auto n = static_cast<std::size_t>(tri[k]);
                nodeFx_[n] -= c.weight[k] * c.force.x;
                nodeFy_[n] -= c.weight[k] * c.force.y;
                nodeFz_[n] -= c.weight[k] * c.force.z;
            }
        }
}

} // namespace softgrain::dem
