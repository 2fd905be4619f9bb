// The membrane's self-contact detection (fem/SurfaceSelfContact) on geometries set by formula:
// a hex strip folded through itself, the same strip bent to a U that stays open, and a hollow
// dual-chamber block (two cells through every wall) straight, shrunk and bent, which must never
// be flagged by its own two skins.
#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>
#include <omp.h>

#include "fem/SurfaceSelfContact.hpp"
#include "mesh/BoundaryFaces.hpp"
#include "mesh/BoxMesh.hpp"
#include "mesh/MeshChecks.hpp"

using namespace softgrain;

namespace {

using Vector = Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// Every node of the mesh moved by a formula of its reference position.
fem::NodalVectors placed(const mesh::HexMesh& mesh, const std::function<Vector(const Vector&)>& map)
{
    fem::NodalVectors x(mesh.nodes.size());
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
        const Vector p = map(mesh.nodes[n]);
        x.x[n] = p.x(), x.y[n] = p.y(), x.z[n] = p.z();
    }
    return x;
}

// The strip: 2 mm thick in 2 cells (its two skins 2 mm apart, as the finger's walls), 10 mm wide
// in 5 cells, of the given length in cells of about 2 mm. Reference: x along it, z through it,
// the middle surface at z = 0.
constexpr double kThickness = 0.002, kWidth = 0.010, kCell = 0.002;
mesh::HexMesh strip(double length)
{
    const int cells = static_cast<int>(std::round(length / kCell));
    return mesh::boxMesh({0, 0, -0.5 * kThickness}, {length, kWidth, kThickness}, {cells, 5, 2});
}

// A centre line in the x-z plane from straight pieces and arcs (turning towards +z when the
// radius is positive), and the strip laid along it: the reference point (s, y, n) goes to
// C(s) + y e_y + n N(s), N the centre line's normal (e_z where the line runs along +x).
class CentreLine {
public:
    CentreLine& straight(double length) { pieces_.push_back({length, 0}); return *this; }
    CentreLine& arc(double radius, double angle) { pieces_.push_back({radius * angle, 1 / radius}); return *this; }
    double length() const { double l = 0; for (const auto& p : pieces_) l += p.length; return l; }

    Vector operator()(const Vector& reference) const
    {
        double s = reference.x(), angle = 0;
        Vector c = Vector::Zero();
        for (std::size_t i = 0; i < pieces_.size(); ++i) {
            const auto& p = pieces_[i];
            const double ds = i + 1 == pieces_.size() ? s : std::min(s, p.length);
            if (p.curvature == 0) c += ds * Vector(std::cos(angle), 0, std::sin(angle));
            else {
                const double r = 1 / p.curvature, end = angle + ds * p.curvature;
                c += r * Vector(std::sin(end) - std::sin(angle), 0, std::cos(angle) - std::cos(end));
                angle = end;
            }
            s -= ds;
            if (s <= 0) break;
        }
        const Vector normal(-std::sin(angle), 0, std::cos(angle));
        return c + Vector(0, reference.y(), 0) + reference.z() * normal;
    }

private:
    struct Piece {
        double length, curvature;
    };
    std::vector<Piece> pieces_;
};

// The distance from a to the interval [low, high].
double outside(double a, double low, double high) { return std::max({low - a, a - high, 0.0}); }

// (1) A strip 20 mm straight, then three quarters of a turn of radius 6 mm, then 9 mm straight
// down: its end passes through its first 20 mm, the two middle surfaces crossing at x = 14 mm,
// z = 0, the first piece at s = 14 mm along the strip and the last at s = 20 + 9 pi + 6 mm. Where
// the two cross, each passes through the other's 2 mm: the crossing is the 2 x 2 mm square
// around that point (every y across the strip).
struct Fold {
    double a = 0.020, radius = 0.006, tail = 0.009;
    CentreLine line() const { return CentreLine().straight(a).arc(radius, 1.5 * kPi).straight(tail); }
    double firstCrossing() const { return a - radius; }                   // s on the first piece
    double secondCrossing() const { return a + 1.5 * kPi * radius + radius; } // s on the last
};

TEST(SurfaceSelfContact, StripFoldedThroughItselfIsFoundWhereItCrosses)
{
    const Fold fold;
    const auto mesh = strip(fold.line().length());
    const fem::SurfaceSelfContact detector(mesh);
    EXPECT_NEAR(detector.elementSize(), kCell, 0.05 * kCell);

    const auto x = placed(mesh, fold.line());
    const auto event = detector.check(x);
    ASSERT_TRUE(event) << "the fold through itself was not found";
    std::printf("folded strip: %s %.3g mm, node %d at (%.3g %.3g %.3g) mm (s = %.3g mm), face centre (%.3g %.3g %.3g) mm (s = %.3g mm), %zu face pairs\n",
                event->crossing ? "crossing, depth" : "touching, gap", 1e3 * event->distance, event->node, 1e3 * event->nodePosition.x(),
                1e3 * event->nodePosition.y(), 1e3 * event->nodePosition.z(), 1e3 * event->nodeReference.x(), 1e3 * event->faceCentre.x(),
                1e3 * event->faceCentre.y(), 1e3 * event->faceCentre.z(), 1e3 * event->faceReferenceCentre.x(), event->facePairs);
    EXPECT_TRUE(event->crossing);
    EXPECT_GT(event->distance, 0);
    EXPECT_LE(event->distance, kCell);

    // Both places, now, within an element of the crossing square (x 13-15 mm, z -1-1 mm).
    const double h = detector.elementSize(), half = 0.5 * kThickness, x0 = fold.firstCrossing();
    for (const Vector& p : {event->nodePosition, event->faceCentre, event->facePoint}) {
        EXPECT_LE(std::hypot(outside(p.x(), x0 - half, x0 + half), outside(p.z(), -half, half)), h) << p.transpose();
        EXPECT_LE(outside(p.y(), 0, kWidth), 0.0);
    }
    // In the mesh: one on the first piece, the other on the last, each within an element of
    // the stretch of it that crosses.
    const double s1 = event->nodeReference.x(), s2 = event->faceReferenceCentre.x();
    const double first = std::min(s1, s2), last = std::max(s1, s2);
    EXPECT_LE(outside(first, x0 - half, x0 + half), h) << first;
    EXPECT_LE(outside(last, fold.secondCrossing() - half, fold.secondCrossing() + half), h) << last;
    EXPECT_GE(event->facePairs, 1u);

    // The reference strip is clear: nothing is found before the fold.
    EXPECT_FALSE(detector.check(placed(mesh, [](const Vector& p) { return p; })));
}

TEST(SurfaceSelfContact, SameResultOnAnyThreadCount)
{
    const Fold fold;
    const auto mesh = strip(fold.line().length());
    const fem::SurfaceSelfContact detector(mesh);
    const auto x = placed(mesh, fold.line());
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const auto one = detector.check(x);
    omp_set_num_threads(3);
    const auto three = detector.check(x);
    omp_set_num_threads(threads);
    ASSERT_TRUE(one && three);
    EXPECT_EQ(one->node, three->node);
    EXPECT_EQ(one->face, three->face);
    EXPECT_EQ(one->distance, three->distance);
    EXPECT_EQ(one->facePairs, three->facePairs);
}

// (2) The strip bent to a U, 20 mm arms joined by a half turn: with its arms' inner skins 3
// element sizes apart nothing is flagged; pressed to a twentieth of an element apart (below the
// default tenth), the arms touch, and that is found as touching, not crossing.
TEST(SurfaceSelfContact, OpenUIsClearAndAClosedUTouches)
{
    const auto u = [](double innerGap) {
        const double radius = 0.5 * (innerGap + kThickness);
        return CentreLine().straight(0.020).arc(radius, kPi).straight(0.020);
    };
    const double h = kCell;
    const auto open = u(3 * h), closed = u(0.05 * h);
    const auto mesh = strip(open.length());
    const fem::SurfaceSelfContact detector(mesh);
    const auto clear = detector.check(placed(mesh, open));
    EXPECT_FALSE(clear) << "an open U flagged: " << (clear->crossing ? "crossing " : "gap ") << clear->distance;

    const auto closedMesh = strip(closed.length());
    const fem::SurfaceSelfContact closedDetector(closedMesh);
    const auto touch = closedDetector.check(placed(closedMesh, closed));
    ASSERT_TRUE(touch) << "arms a twentieth of an element apart were not found";
    EXPECT_FALSE(touch->crossing);
    EXPECT_NEAR(touch->distance, 0.05 * h, 0.01 * h);
    // Where the arms are apart in the mesh by more than the exclusion: along the arms, not in the bend.
    EXPECT_GT(std::abs(touch->nodeReference.x() - touch->faceReferenceCentre.x()), closedDetector.exclusionRadius() - h);

    // With the gap set to 0 only a crossing counts: the closed U passes.
    fem::SelfContactOptions crossingsOnly;
    crossingsOnly.gapFraction = 0;
    EXPECT_FALSE(fem::SurfaceSelfContact(closedMesh, crossingsOnly).check(placed(closedMesh, closed)));
}

// (3) A finger-like hollow block: two chambers side by side, 2 mm walls, septum and 4 mm caps,
// two cells through each wall (1 mm) and 2 mm cells along them, 18 x 12 x 48 mm. Built from a
// structured grid by removing the cavities' cells.
mesh::HexMesh hollowBlock()
{
    // (length, cells) of each interval of each axis.
    const std::vector<std::pair<double, int>> xs{{0.002, 2}, {0.006, 3}, {0.002, 2}, {0.006, 3}, {0.002, 2}};
    const std::vector<std::pair<double, int>> ys{{0.002, 2}, {0.008, 4}, {0.002, 2}};
    const std::vector<std::pair<double, int>> zs{{0.004, 2}, {0.040, 20}, {0.004, 2}};
    const auto lines = [](const std::vector<std::pair<double, int>>& intervals, std::vector<int>& interval) {
        std::vector<double> at{0};
        for (std::size_t i = 0; i < intervals.size(); ++i)
            for (int c = 0; c < intervals[i].second; ++c) {
                at.push_back(at.back() + intervals[i].first / intervals[i].second);
                interval.push_back(static_cast<int>(i));
            }
        return at;
    };
    std::vector<int> ix, iy, iz;
    const auto X = lines(xs, ix), Y = lines(ys, iy), Z = lines(zs, iz);
    const int nx = static_cast<int>(ix.size()), ny = static_cast<int>(iy.size()), nz = static_cast<int>(iz.size());
    auto grid = mesh::boxMesh({0, 0, 0}, {double(nx), double(ny), double(nz)}, {nx, ny, nz});
    mesh::HexMesh block;
    for (std::size_t n = 0; n < grid.nodes.size(); ++n) {
        const Vector p = grid.nodes[n];
        block.nodes.push_back({X[std::lround(p.x())], Y[std::lround(p.y())], Z[std::lround(p.z())]});
    }
    // Cell (i, j, k) is hexahedron i + nx (j + ny k) of the box.
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const bool cavity = (ix[i] == 1 || ix[i] == 3) && iy[j] == 1 && iz[k] == 1;
                if (!cavity) block.hexes.push_back(grid.hexes[static_cast<std::size_t>(i + nx * (j + ny * k))]);
            }
    return block;
}

TEST(SurfaceSelfContact, BoundaryOfAHollowBlockIsClosedAndOutward)
{
    const auto block = hollowBlock();
    const auto faces = mesh::boundaryFaces(block);
    // Outer 2 (18 x 12 + 18 x 48 + 12 x 48) mm^2, two cavities 2 (6 x 8 + 6 x 40 + 8 x 40) mm^2.
    const auto closure = mesh::checkClosure(faces);
    EXPECT_TRUE(closure.closedAndConsistent()) << closure.edgesNotShared << " open, " << closure.edgesSameDirection << " flipped";
    // Outward normals: the enclosed volume is the material's, the cavities counted negative.
    EXPECT_NEAR(mesh::enclosedVolume(block.nodes, faces), mesh::meshVolume(block), 1e-12);
    EXPECT_NEAR(mesh::meshVolume(block), 0.018 * 0.012 * 0.048 - 2 * 0.006 * 0.008 * 0.040, 1e-12);
}

TEST(SurfaceSelfContact, FingerLikeBlockStraightShrunkOrBentIsClear)
{
    const auto block = hollowBlock();
    const fem::SurfaceSelfContact detector(block);
    EXPECT_NEAR(detector.elementSize(), kCell, 0.05 * kCell);
    const Vector centre(0.009, 0.006, 0.024);
    const auto report = [](const std::optional<fem::SelfContactEvent>& e) {
        if (!e) return std::string();
        char text[200];
        std::snprintf(text, sizeof text, "%s %.3g mm, node %d (mesh z %.3g mm), face %zu (mesh z %.3g mm)", e->crossing ? "crossing" : "gap", 1e3 * e->distance,
                      e->node, 1e3 * e->nodeReference.z(), e->face, 1e3 * e->faceReferenceCentre.z());
        return std::string(text);
    };
    const auto straight = detector.check(placed(block, [](const Vector& p) { return p; }));
    EXPECT_FALSE(straight) << report(straight);
    // The shrinkage actuation's eigenstrain -0.3, and more: every wall and both skins shrink.
    for (const double scale : {0.7, 0.5}) {
        const auto shrunk = detector.check(placed(block, [&](const Vector& p) { return Vector(centre + scale * (p - centre)); }));
        EXPECT_FALSE(shrunk) << "scale " << scale << ": " << report(shrunk);
    }
    // Bent about the y axis by 180 deg, the septum's middle on the arc (the concave side's wall
    // compressed to a third of the convex side's length).
    const double length = 0.048, radius = length / kPi;
    const auto bent = detector.check(placed(block, [&](const Vector& p) {
        const double angle = p.z() / radius, r = radius - (p.x() - centre.x());
        return Vector(centre.x() + radius - r * std::cos(angle), p.y(), r * std::sin(angle));
    }));
    EXPECT_FALSE(bent) << report(bent);
}

} // namespace

// (5) A slab thicker than the exclusion radius (four 2 mm cells through 8 mm, as a cap four
// cells thick; the exclusion is 3 element sizes, 6 mm), squeezed to half and to 0.3 of an element
// size in thickness, flat and also bent: its two skins are one body's, never a crossing, though each
// lies behind the other's faces within the depth window. Catches the case the 1.5 mm default
// finger stopped on (its 4 mm cap over a jammed bed squeezed to 0.7 mm, 3 cells against the
// exclusion's 4.5 mm: "passed through itself"). A real crossing of the same slab (an edge of one
// skin pushed through the other) is still found.
TEST(SurfaceSelfContact, ASlabSqueezedThinIsNotACrossing)
{
    const mesh::HexMesh slab = mesh::boxMesh({0, 0, 0}, {0.04, 0.02, 0.008}, {20, 10, 4});
    const fem::SurfaceSelfContact check(slab);
    ASSERT_LT(check.exclusionRadius(), 0.008);
    // Of an element size: 1 mm and 0.6 mm thick. (Squeezed to 0.1, the side faces' cells are
    // slivers whose corners come within the touching gap of the next face round the edge.)
    for (const double squeezed : {0.5, 0.3}) {
        const double thickness = squeezed * check.elementSize();
        const auto flat = placed(slab, [&](const Vector& p) { return Vector(p.x(), p.y(), p.z() / 0.008 * thickness); });
        EXPECT_FALSE(check.check(flat)) << "flat, " << thickness << " m thick";
        // Bent about the y axis, radius 30 mm: the squeezed slab as a curved cap.
        const auto bent = placed(slab, [&](const Vector& p) {
            const double r = 0.03 + p.z() / 0.008 * thickness, angle = (p.x() - 0.02) / 0.03;
            return Vector(r * std::sin(angle), p.y(), r * std::cos(angle));
        });
        EXPECT_FALSE(check.check(bent)) << "bent, " << thickness << " m thick";
    }
    // The bottom skin's middle nodes pushed up through the top skin by half an element size.
    const auto pierced = placed(slab, [&](const Vector& p) {
        const bool middle = std::abs(p.x() - 0.02) < 0.003 && std::abs(p.y() - 0.01) < 0.003 && p.z() == 0;
        return Vector(p.x(), p.y(), middle ? 0.008 + 0.5 * check.elementSize() : p.z());
    });
    const auto event = check.check(pierced);
    ASSERT_TRUE(event);
    EXPECT_TRUE(event->crossing);
}
