#include "fem/SurfaceSelfContact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include <Eigen/Geometry>

#include "mesh/BoundaryFaces.hpp"

namespace softgrain::fem {
namespace {

using Vector = Eigen::Vector3d;

// A face's two triangles, (0, 1, 2) and (0, 2, 3), and its five edges: the four sides and the
// diagonal the triangles share (a crossing can run through either triangle's edges).
constexpr int kTriangles[2][3] = {{0, 1, 2}, {0, 2, 3}};
constexpr int kEdges[5][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}};

struct Triangle {
    Vector a, b, c;
    Vector normal;   // (b - a) x (c - a): outward, not unit
    double area2;    // |normal|^2
};

// Whether p's projection on the triangle's plane lies in the triangle (edges included): the
// three edge functions against the normal (the normal component of p - vertex drops out).
bool projectsInside(const Vector& p, const Triangle& t)
{
    return (t.b - t.a).cross(p - t.a).dot(t.normal) >= 0 && (t.c - t.b).cross(p - t.b).dot(t.normal) >= 0
        && (t.a - t.c).cross(p - t.c).dot(t.normal) >= 0;
}

// Closest point of the triangle to p (Ericson, Real-Time Collision Detection, 2005, 5.1.5).
Vector closestPoint(const Vector& p, const Triangle& t)
{
    const Vector ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return t.a;
    const Vector bp = p - t.b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return t.b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return t.a + d1 / (d1 - d3) * ab;
    const Vector cp = p - t.c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return t.c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return t.a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return t.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b);
    const double scale = 1.0 / (va + vb + vc);
    return t.a + vb * scale * ab + vc * scale * ac;
}

// What one thread finds: every crossing, for the per-node depth, and the smallest gap.
struct Findings {
    std::vector<SelfContactEvent> crossings;
    std::optional<SelfContactEvent> touching;
    std::size_t facePairs = 0;
};

// A total order of crossings by node, then depth (the node's own depth is its smallest), then
// face and point: sorted, they come out the same whatever thread found them.
bool crossingBefore(const SelfContactEvent& a, const SelfContactEvent& b)
{
    return std::make_tuple(a.node, a.distance, a.face, a.facePoint.x(), a.facePoint.y(), a.facePoint.z())
         < std::make_tuple(b.node, b.distance, b.face, b.facePoint.x(), b.facePoint.y(), b.facePoint.z());
}

// The smaller gap first, then the lower face and node.
bool touchingBefore(const SelfContactEvent& a, const SelfContactEvent& b)
{
    return std::make_tuple(a.distance, a.face, a.node) < std::make_tuple(b.distance, b.face, b.node);
}

// A face's corners now, and its two triangles.
struct FaceGeometry {
    std::array<Vector, 4> corners;
    std::array<Triangle, 2> triangles;

    FaceGeometry(const mesh::Quad& q, const NodalVectors& x)
    {
        for (int k = 0; k < 4; ++k) {
            const auto n = static_cast<std::size_t>(q[k]);
            corners[k] = {x.x[n], x.y[n], x.z[n]};
        }
        for (int t = 0; t < 2; ++t) {
            Triangle& tri = triangles[t];
            tri.a = corners[kTriangles[t][0]];
            tri.b = corners[kTriangles[t][1]];
            tri.c = corners[kTriangles[t][2]];
            tri.normal = (tri.b - tri.a).cross(tri.c - tri.a);
            tri.area2 = tri.normal.squaredNorm();
        }
    }
};

// The search: every face's bounding box now, grown by half the reach (two boxes then overlap
// whenever their faces are within the reach of each other), and a uniform grid over them, each
// face listed in every cell its box touches. Pairs are found cell by cell, among the few faces
// of one cell (a small, cache-resident set), each pair once: in the cell of the lower corner of
// the two boxes' overlap. Almost every pair found is a pair of neighbours, so a box is kept
// small (floats) beside the face's reference centre, which the neighbour test reads next; the
// faces' geometry is only computed for the rare pair that is not neighbours.
class Scene {
public:
    struct Box {
        std::array<float, 3> low, high, referenceCentre;
        std::array<int, 3> lowCell;   // the cell of `low`
    };

    Scene(std::span<const mesh::Quad> faces, std::span<const Vector> referenceCentres, const NodalVectors& x, double reach)
    {
        const std::size_t n = faces.size();
        boxes_.resize(n);
        // Float rounding (1e-8 m on a 0.1 m finger) is nothing against the reach's half element.
        for (std::size_t f = 0; f < n; ++f) {
            Vector low = Vector::Constant(std::numeric_limits<double>::infinity()), high = -low;
            for (const auto node : faces[f]) {
                const auto i = static_cast<std::size_t>(node);
                const Vector p(x.x[i], x.y[i], x.z[i]);
                if (!p.allFinite()) { finite_ = false; return; }
                low = low.cwiseMin(p);
                high = high.cwiseMax(p);
            }
            for (int d = 0; d < 3; ++d) {
                boxes_[f].low[d] = static_cast<float>(low[d] - 0.5 * reach);
                boxes_[f].high[d] = static_cast<float>(high[d] + 0.5 * reach);
                boxes_[f].referenceCentre[d] = static_cast<float>(referenceCentres[f][d]);
            }
        }
        buildGrid();
    }

    bool finite() const { return finite_; }
    const Box& box(std::size_t f) const { return boxes_[f]; }
    std::size_t cellCount() const { return cellStart_.size() - 1; }

    // Calls visit(a, b), a < b, for every pair of overlapping boxes whose overlap's lower corner
    // lies in this cell. The loop over the cells is the caller's (parallel).
    template <class Visit>
    void forEachPairIn(std::size_t cell, Visit&& visit) const
    {
        const std::size_t begin = cellStart_[cell], end = cellStart_[cell + 1];
        if (end - begin < 2) return;
        const auto nx = static_cast<std::size_t>(dims_[0]), ny = static_cast<std::size_t>(dims_[1]);
        const std::array<int, 3> here{static_cast<int>(cell % nx), static_cast<int>(cell / nx % ny), static_cast<int>(cell / (nx * ny))};
        for (std::size_t e = begin; e < end; ++e) {
            const auto a = static_cast<std::size_t>(cellFaces_[e]);
            const Box& A = boxes_[a];
            for (std::size_t g = e + 1; g < end; ++g) {
                const auto b = static_cast<std::size_t>(cellFaces_[g]);
                const Box& B = boxes_[b];
                if (A.low[0] > B.high[0] || B.low[0] > A.high[0] || A.low[1] > B.high[1] || B.low[1] > A.high[1] || A.low[2] > B.high[2]
                    || B.low[2] > A.high[2])
                    continue;
                // The cell of the overlap's lower corner: cellOf is monotone, so it is the larger
                // of the two boxes' lower cells, axis by axis.
                if (std::max(A.lowCell[0], B.lowCell[0]) != here[0] || std::max(A.lowCell[1], B.lowCell[1]) != here[1]
                    || std::max(A.lowCell[2], B.lowCell[2]) != here[2])
                    continue;
                visit(a, b);
            }
        }
    }

private:
    std::array<int, 3> cellOf(const std::array<float, 3>& p) const
    {
        std::array<int, 3> c{};
        for (int d = 0; d < 3; ++d) c[d] = std::clamp(static_cast<int>(std::floor((p[d] - origin_[d]) / cellSize_)), 0, dims_[d] - 1);
        return c;
    }
    std::size_t linear(int i, int j, int k) const
    {
        return (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(j)) * static_cast<std::size_t>(dims_[0])
             + static_cast<std::size_t>(i);
    }

    // Cells of the mean box size, so that a face covers a few cells and a cell holds a few faces;
    // enlarged when the surface's bounding box would need more than a few cells per face (a
    // far-flung node must not cost memory). Counting sort, CSR, each cell's faces ascending.
    void buildGrid()
    {
        const std::size_t n = boxes_.size();
        std::array<double, 3> lo{}, hi{};
        lo.fill(std::numeric_limits<double>::infinity());
        hi.fill(-std::numeric_limits<double>::infinity());
        double meanSize = 0;
        for (const Box& b : boxes_) {
            double size = 0;
            for (int d = 0; d < 3; ++d) {
                lo[d] = std::min(lo[d], double(b.low[d]));
                hi[d] = std::max(hi[d], double(b.high[d]));
                size = std::max(size, double(b.high[d]) - double(b.low[d]));
            }
            meanSize += size / static_cast<double>(n);
        }
        double largest = 0;
        for (int d = 0; d < 3; ++d) origin_[d] = lo[d], largest = std::max(largest, hi[d] - lo[d]);
        cellSize_ = std::max(meanSize, 1e-9 * std::max(1.0, largest));
        const double maxCells = 4.0 * static_cast<double>(n) + 64;
        for (;;) {
            double cells = 1;
            for (int d = 0; d < 3; ++d) cells *= std::floor((hi[d] - lo[d]) / cellSize_) + 1;
            if (cells <= maxCells) break;
            cellSize_ *= std::cbrt(cells / maxCells) * 1.01;
        }
        for (int d = 0; d < 3; ++d) dims_[d] = static_cast<int>(std::floor((hi[d] - lo[d]) / cellSize_)) + 1;
        const std::size_t cellCount = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(dims_[2]);
        std::vector<std::array<int, 3>> highCell(n);
        for (std::size_t f = 0; f < n; ++f) {
            boxes_[f].lowCell = cellOf(boxes_[f].low);
            highCell[f] = cellOf(boxes_[f].high);
        }
        cellStart_.assign(cellCount + 1, 0);
        const auto forEachCell = [&](std::size_t f, auto&& action) {
            const auto& a = boxes_[f].lowCell;
            const auto& b = highCell[f];
            for (int k = a[2]; k <= b[2]; ++k)
                for (int j = a[1]; j <= b[1]; ++j)
                    for (int i = a[0]; i <= b[0]; ++i) action(linear(i, j, k));
        };
        for (std::size_t f = 0; f < n; ++f) forEachCell(f, [&](std::size_t c) { ++cellStart_[c + 1]; });
        for (std::size_t c = 0; c < cellCount; ++c) cellStart_[c + 1] += cellStart_[c];
        cellFaces_.resize(cellStart_[cellCount]);
        std::vector<std::size_t> next(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t f = 0; f < n; ++f) forEachCell(f, [&](std::size_t c) { cellFaces_[next[c]++] = static_cast<std::int32_t>(f); });
    }

    std::vector<Box> boxes_;
    bool finite_ = true;
    std::array<double, 3> origin_{};
    double cellSize_ = 1;
    std::array<int, 3> dims_{1, 1, 1};
    std::vector<std::size_t> cellStart_{0};
    std::vector<std::int32_t> cellFaces_;
};

// The tests of one direction of a pair: the nodes and edges of face a against the triangles of
// face b. Adds what it finds to `out`; returns whether there was anything.
class PairTest {
public:
    PairTest(std::span<const mesh::Quad> faces, const mesh::NodeCoordinates& reference, std::span<const Vector> referenceCentres,
             std::span<const Vector> referenceNormals, double gap, double depth)
        : faces_(faces), reference_(reference), referenceCentres_(referenceCentres), referenceNormals_(referenceNormals), gap_(gap),
          depth_(depth)
    {
    }

    bool run(std::size_t a, const FaceGeometry& faceA, std::size_t b, const FaceGeometry& faceB, Findings& out) const
    {
        bool flagged = false;
        const auto& corners = faceA.corners;
        const auto& triangles = faceB.triangles;
        const auto offer = [&](bool crossing, double distance, std::int32_t node, const Vector& point, const Vector& facePoint) {
            SelfContactEvent e;
            e.crossing = crossing;
            e.distance = distance;
            e.node = node;
            e.face = b;
            e.nodePosition = point;
            e.facePoint = facePoint;
            if (crossing) out.crossings.push_back(e);
            else if (!out.touching || touchingBefore(e, *out.touching)) out.touching = e;
            flagged = true;
        };
        // A node near the face, or behind it over it. A node that lay behind the face's plane in
        // the mesh too is on the far skin of the body under that face (a cap or a wall thicker
        // than the exclusion radius): being near or behind it now is the layer's thickness,
        // however thin the load has made it (element collapse is the solver's check), not a
        // touching or a crossing. An edge through the face (below) still is one.
        for (int k = 0; k < 4; ++k) {
            const Vector& p = corners[k];
            if ((reference_[static_cast<std::size_t>(faces_[a][k])] - referenceCentres_[b]).dot(referenceNormals_[b]) < -depth_) continue;
            double gap = std::numeric_limits<double>::infinity();
            Vector nearest = p;
            bool crossed = false;
            for (const Triangle& t : triangles) {
                if (t.area2 <= 0) continue;
                const double behind = -(p - t.a).dot(t.normal) / std::sqrt(t.area2);
                if (behind > 0 && behind < depth_ && projectsInside(p, t)) {
                    offer(true, behind, faces_[a][k], p, p + behind * t.normal / std::sqrt(t.area2));
                    crossed = true;
                }
                const Vector q = closestPoint(p, t);
                if (const double d = (p - q).norm(); d < gap) gap = d, nearest = q;
            }
            if (!crossed && gap < gap_) offer(false, gap, faces_[a][k], p, nearest);
        }
        // An edge through the face: its ends on either side of a triangle's plane, and the
        // point where it meets the plane inside the triangle. The node reported is the end
        // behind the face, at its depth behind it.
        for (const auto& edge : kEdges) {
            const Vector& p = corners[edge[0]];
            const Vector& q = corners[edge[1]];
            for (const Triangle& t : triangles) {
                if (t.area2 <= 0) continue;
                const double sp = (p - t.a).dot(t.normal), sq = (q - t.a).dot(t.normal);
                if (!((sp < 0 && sq > 0) || (sp > 0 && sq < 0))) continue;
                const Vector through = p + sp / (sp - sq) * (q - p);
                if (!projectsInside(through, t)) continue;
                const bool pBehind = sp < 0;
                offer(true, -(pBehind ? sp : sq) / std::sqrt(t.area2), faces_[a][edge[pBehind ? 0 : 1]], pBehind ? p : q, through);
            }
        }
        return flagged;
    }

private:
    std::span<const mesh::Quad> faces_;
    const mesh::NodeCoordinates& reference_;
    std::span<const Vector> referenceCentres_, referenceNormals_;   // per face, the normal a unit vector
    double gap_, depth_;
};

} // namespace

SurfaceSelfContact::SurfaceSelfContact(const mesh::HexMesh& mesh, const SelfContactOptions& options)
    : options_(options), reference_(mesh.nodes), faces_(mesh::boundaryFaces(mesh))
{
    if (!(options_.gapFraction >= 0) || !(options_.exclusionSizes > 0) || !(options_.depthFraction >= 0))
        throw std::invalid_argument("SurfaceSelfContact: the gap and depth fractions must be >= 0 and the exclusion radius > 0");
    std::vector<double> edges;
    edges.reserve(4 * faces_.size());
    referenceCentre_.reserve(faces_.size());
    for (const auto& q : faces_) {
        Vector centre = Vector::Zero();
        for (int k = 0; k < 4; ++k) {
            centre += reference_[static_cast<std::size_t>(q[k])] / 4.0;
            edges.push_back((reference_[static_cast<std::size_t>(q[(k + 1) % 4])] - reference_[static_cast<std::size_t>(q[k])]).norm());
        }
        referenceCentre_.push_back(centre);
        // The quad's area vector, (x2 - x0) x (x3 - x1): the orientation of both its triangles.
        const Vector area = (reference_[static_cast<std::size_t>(q[2])] - reference_[static_cast<std::size_t>(q[0])])
                                .cross(reference_[static_cast<std::size_t>(q[3])] - reference_[static_cast<std::size_t>(q[1])]);
        referenceNormal_.push_back(area.norm() > 0 ? Vector(area.normalized()) : Vector::Zero());
    }
    // The median, not the mean or the largest: a few long cells (a coarse cap, a graded mesh)
    // must not widen the exclusion over the whole surface.
    if (!edges.empty()) {
        std::nth_element(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(edges.size() / 2), edges.end());
        elementSize_ = edges[edges.size() / 2];
    }
}

std::optional<SelfContactEvent> SurfaceSelfContact::check(const NodalVectors& positions) const
{
    if (faces_.empty() || !(elementSize_ > 0)) return std::nullopt;
    if (positions.size() != reference_.size()) throw std::invalid_argument("SurfaceSelfContact::check: positions of another mesh");
    const Scene scene(faces_, referenceCentre_, positions, std::max(gap(), depth()));
    if (!scene.finite()) return std::nullopt;
    const PairTest test(faces_, reference_, referenceCentre_, referenceNormal_, gap(), depth());
    const auto excluded = static_cast<float>(exclusionRadius() * exclusionRadius());
    const auto neighbours = [&](std::size_t a, std::size_t b) {
        const auto& p = scene.box(a).referenceCentre;
        const auto& q = scene.box(b).referenceCentre;
        const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        if (dx * dx + dy * dy + dz * dz < excluded) return true;
        for (const auto m : faces_[a])
            for (const auto n : faces_[b])
                if (m == n) return true;
        return false;
    };

    Findings all;
#pragma omp parallel
    {
        Findings mine;
#pragma omp for schedule(dynamic, 256) nowait
        for (std::size_t cell = 0; cell < scene.cellCount(); ++cell)
            scene.forEachPairIn(cell, [&](std::size_t p, std::size_t q) {
                if (neighbours(p, q)) return;
                const FaceGeometry faceP(faces_[p], positions), faceQ(faces_[q], positions);
                const bool one = test.run(p, faceP, q, faceQ, mine);
                const bool other = test.run(q, faceQ, p, faceP, mine);
                if (one || other) ++mine.facePairs;
            });
#pragma omp critical(softgrainSurfaceSelfContact)
        {
            all.facePairs += mine.facePairs;
            all.crossings.insert(all.crossings.end(), mine.crossings.begin(), mine.crossings.end());
            if (mine.touching && (!all.touching || touchingBefore(*mine.touching, *all.touching))) all.touching = mine.touching;
        }
    }
    if (all.crossings.empty() && !all.touching) return std::nullopt;
    // A crossing before any touching. A node's depth is its smallest behind the faces it has
    // crossed (how far it is inside the other part, not how far behind that part's far skin);
    // the node reported is the deepest.
    SelfContactEvent worst;
    if (!all.crossings.empty()) {
        std::sort(all.crossings.begin(), all.crossings.end(), crossingBefore);
        worst = all.crossings.front();
        for (std::size_t i = 1; i < all.crossings.size(); ++i)
            if (all.crossings[i].node != all.crossings[i - 1].node && all.crossings[i].distance > worst.distance) worst = all.crossings[i];
    } else {
        worst = *all.touching;
    }
    const std::size_t pairs = all.facePairs;
    worst.facePairs = pairs;
    worst.nodeReference = reference_[static_cast<std::size_t>(worst.node)];
    worst.faceReferenceCentre = referenceCentre_[worst.face];
    for (const auto n : faces_[worst.face]) worst.faceCentre += positions[static_cast<std::size_t>(n)] / 4.0;
    return worst;
}

} // namespace softgrain::fem
