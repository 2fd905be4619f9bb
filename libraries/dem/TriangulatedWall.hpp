#pragma once
// A wall made of triangles over shared nodes: a static mesh, a prescribed moving surface, or the
// deforming membrane of the DEM-FEM coupling. Node coordinates are struct-of-arrays and may be
// replaced every coupling step (setNodePositions); triangles never change.
//
// Contact is with the closest point of each nearby triangle (face, edge or vertex region). A
// sphere that touches two neighbouring triangles near their shared edge sees the same physical
// contact from both; only one is kept: face contacts first, then edge contacts whose edge does
// not bound a triangle already in face contact, then vertex contacts whose vertex is not on a
// face or edge already in contact, each feature once. Each kept contact reports its triangle and
// barycentric weights; accumulateNodeReactions() spreads the reaction (minus the particle's
// force) onto the nodes with those weights, which conserves linear momentum to round-off and,
// because the weights reproduce the contact point, the moment of the force as well.
#include "dem/CellGrid.hpp"
#include "dem/ParticleData.hpp"
#include "dem/Vec3.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace softgrain::dem {

struct WallFeature {
    enum class Kind : std::uint8_t { face, edge, vertex };
    Kind kind = Kind::face;
    int id = -1; // triangle, edge or node index
    friend bool operator==(const WallFeature&, const WallFeature&) = default;
};

// One contact of a particle with the wall.
struct WallContact {
    WallFeature feature;
    int triangle = -1;                       // a triangle that carries the contact point
    std::array<double, 3> weight{};          // barycentric weights of that triangle's nodes
    Vec3 point;                              // closest point on the wall surface
    Vec3 normal;                             // unit, from the wall towards the particle centre
    double overlap = 0.0;
    Vec3 shear;                              // tangential spring, carried from step to step
    Vec3 force;                              // force on the particle from the last evaluation
};

// A triangle's plane, refreshed whenever the nodes move (the membrane's once per FE step, read
// by every DEM sub-step in between): the contact search skips the closest-point test of a
// candidate whose plane is out of reach. Each candidate carries a copy of its triangle's plane,
// so that the sub-steps read the planes in order instead of gathering them from the whole wall
// (the gather is then once per move); the corners come from the node arrays only for the
// candidates that pass.
struct alignas(32) TrianglePlane {
    Vec3 normal;         // unit, (b - a) x (c - a); zero for a degenerate triangle
    double offset = 0.0; // dot(normal, a)
};

// Per-thread work space for TriangulatedWall::updateContacts (no allocation in steady state).
struct WallContactScratch {
    std::vector<WallContact> found;
    std::vector<WallContact> previous;
    std::vector<char> previousTaken; // previous contact already handed its spring on
    std::vector<char> keptMatched;   // kept contact already has a spring
};

class TriangulatedWall {
public:
    TriangulatedWall(std::vector<double> nodeX, std::vector<double> nodeY, std::vector<double> nodeZ,
                     std::vector<std::array<int, 3>> triangles, int material);

    [[nodiscard]] std::size_t nodeCount() const { return x_.size(); }
    [[nodiscard]] std::size_t triangleCount() const { return triangles_.size(); }
    [[nodiscard]] int material() const { return material_; }
    [[nodiscard]] std::span<const std::array<int, 3>> triangles() const { return triangles_; }
    [[nodiscard]] Vec3 node(std::size_t n) const { return {x_[n], y_[n], z_[n]}; }
    [[nodiscard]] Vec3 nodeVelocity(std::size_t n) const { return {vx_[n], vy_[n], vz_[n]}; }

    // The coupling moves the surface with these each FE step (sizes must equal nodeCount()).
    void setNodePositions(std::span<const double> x, std::span<const double> y, std::span<const double> z);
    void setNodeVelocities(std::span<const double> vx, std::span<const double> vy, std::span<const double> vz);
    // Node masses of a deformable wall (the membrane's lumped masses; size nodeCount(), each > 0).
    // Without them the wall is infinitely heavy, as a fixed or prescribed wall is.
    void setNodeMasses(std::span<const double> mass);
    // Prescribed motion: moves every node by its velocity times dt.
    void advance(double dt);

    // Reaction of the particles on each node from the last force evaluation, N.
    [[nodiscard]] std::span<const double> nodeForceX() const { return nodeFx_; }
    [[nodiscard]] std::span<const double> nodeForceY() const { return nodeFy_; }
    [[nodiscard]] std::span<const double> nodeForceZ() const { return nodeFz_; }
    [[nodiscard]] Vec3 totalNodeForce() const;

    // --- Used by the DEM force loop ---
    // Candidate triangles of each particle: those within radius + skin of it now.
    void rebuildCandidates(const ParticleData& particles, const CellGrid& grid, double skin);
    // Largest node displacement since the last candidate build.
    [[nodiscard]] double largestNodeDisplacementSinceBuild() const;
    // Finds the contacts of one particle, keeps one per physical contact, and gives each the
    // spring of the same feature in the previous step, or else of the nearest previous contact
    // within one radius (a particle sliding from a face over an edge keeps its spring).
    void updateContacts(std::size_t particle, const Vec3& centre, double radius, WallContactScratch& scratch);
    [[nodiscard]] std::span<WallContact> contactsOf(std::size_t particle) { return contacts_[particle]; }
    [[nodiscard]] std::span<const WallContact> contactsOf(std::size_t particle) const { return contacts_[particle]; }
    [[nodiscard]] Vec3 velocityAt(const WallContact& contact) const;
    // The wall's mobility at the contact point, sum(w_k^2 / m_k) over the triangle's nodes: one
    // over the mass the point feels, 0 without node masses. The contact's reduced mass is
    // m / (1 + m mobility), m for an infinitely heavy wall.
    [[nodiscard]] double mobilityAt(const WallContact& contact) const;
    // Spreads minus each contact force onto the nodes, in particle order (deterministic).
    void accumulateNodeReactions();
    // Restart: every particle's contacts with their springs (DemState.cpp).
    void restoreContacts(const std::vector<std::vector<WallContact>>& contacts);

private:
    [[nodiscard]] WallFeature featureOf(int triangle, int regionIndex) const;
    [[nodiscard]] bool edgeBoundsFaceContact(int edge, std::span<const WallContact> kept) const;
    [[nodiscard]] bool vertexOnKeptFeature(int node, std::span<const WallContact> kept) const;
    void refreshPlanes();
    void nodesMoved();   // the planes refreshed, the displacement since the build forgotten
    void copyCandidatePlanes();

    std::vector<double> x_, y_, z_;
    std::vector<double> vx_, vy_, vz_;
    std::vector<double> inverseMass_; // 1 / node mass; empty: infinitely heavy
    std::vector<double> builtX_, builtY_, builtZ_;
    mutable std::optional<double> displacementSinceBuild_;   // largestNodeDisplacementSinceBuild, until the nodes move
    std::vector<double> nodeFx_, nodeFy_, nodeFz_;
    std::vector<std::array<int, 3>> triangles_;
    std::vector<std::array<int, 3>> triangleEdges_; // edges AB, BC, CA of each triangle
    std::vector<std::array<int, 2>> edgeNodes_;
    std::vector<TrianglePlane> planes_; // of the current node positions
    int material_;
    std::vector<std::size_t> candidateStart_;
    std::vector<int> candidateTriangle_;
    std::vector<TrianglePlane> candidatePlane_; // planes_ of candidateTriangle_
    std::vector<std::vector<WallContact>> contacts_;
};

} // namespace softgrain::dem
