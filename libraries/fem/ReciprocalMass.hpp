#pragma once
// A reciprocal mass matrix for selective mass scaling: the inverse mass H written down directly,
// so that a step needs no solve (the idea of Tkachuk & Bischoff's reciprocal mass matrices,
// IJNME 101, 2015; the construction here is this project's, docs/model.md "Selective mass scaling"):
//
//     H = D^-1 / (1 + beta)  +  beta / (1 + beta)  T^p D^-1,       T = D^-1 C,
//     C = sum_e d_e d_e^T / m_e,
//
// D the lumped masses, d_e an element's lumped nodal masses and m_e their sum. T maps nodal
// accelerations to the mass-weighted mean of the means of the elements around each node: it keeps
// a uniform field (T 1 = 1) and damps a rough one. So H moves a rigid translation with the lumped
// masses exactly (H D 1 = 1: the total momentum is the lumped one), keeps the smooth modes of the
// finger's bending (their inverse mass 1 - O(p h^2 / lambda^2)), and gives the roughest element
// modes, which set the stable step, 1 / (1 + beta) of their inverse mass. H is symmetric and at
// least D^-1 / (1 + beta) (C D^-1 is similar to a matrix with eigenvalues in [0, 1]). A step costs
// p products with T (element means, then a gather per node), where a consistent selectively scaled
// mass (SelectiveMass.hpp) costs a conjugate-gradient solve of 30 to 50 such products.
//
// As there, only free components take part: prescribed components and nodes tied to a rigid body
// keep their lumped inverse mass. By default they are left out of the element means, which are
// over an element's free mass, so that T 1 = 1 on the free nodes; but then a free layer moving
// against a clamp or a rigid board looks like a translation to T and keeps its lumped inverse
// mass, and a thinned cell between them sets the step. With Means::overWholeElement the
// means are over the element's whole mass (m_e as above), the held and tied nodes counting as
// still: a free layer moving against them is an element deformation and slowed. H stays symmetric
// and at least D^-1 / (1 + beta), but T 1 < 1 beside them: beside a clamp nothing translates,
// beside a board the free nodes carry more than their lumped mass when they move with it
// (docs/model.md). Means::withBoardMotion takes the rigid bodies' six motions as degrees of
// freedom of H: a tied node's value is its body's rigid motion at the node, it takes part in the
// element means over the whole mass, and a body's output is its lumped 6 x 6 mass's inverse
// applied to the forces and moments of its nodes' share of C, its own mass an element of its own.
// So C_q = B^T C B + M_body and D_q = B^T D B + M_body, B the map from (free components, body
// motions) to nodal values: H stays symmetric and at least D_q^-1 / (1 + beta), a translation of
// the nodes with their board is exact again (T_q 1 = 1), and the layer beside the board moving
// against it is slowed. Vectors then hold the nodes and after them two entries per body.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "fem/NodalVectors.hpp"
#include "fem/NodeElementAdjacency.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

class ReciprocalMass {
public:
    enum class Means { overFreeMass, overWholeElement, withBoardMotion };
    // A rigid body tied to nodes: its nodes, their offsets from its centre, and its mass and
    // inertia about that centre (body and tied nodes together), in the frame of the tie.
    struct Body {
        std::vector<std::int32_t> nodes;
        std::vector<Eigen::Vector3d> offsets;
        double mass = 0;
        Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    };

    ReciprocalMass(std::span<const mesh::Hex> hexes, std::vector<std::array<double, 8>> elementShares, double beta, int smoothingPasses,
                   std::span<const double> lumpedMass, std::vector<std::uint8_t> freeComponents, Means means = Means::overFreeMass,
                   std::vector<Body> bodies = {});

    // With Means::withBoardMotion every vector holds the nodes, then per body two entries: at
    // bodyEntry(b) its linear part (a force, an acceleration, a momentum), at the next its angular
    // part (the moment about its centre, the angular acceleration, the angular momentum). The
    // bodies' rotations from the tie's frame come with each call. Otherwise vectors hold the nodes.
    std::size_t size() const { return lumped_.size() + 2 * bodies_.size(); }
    std::size_t bodyEntry(std::size_t body) const { return lumped_.size() + 2 * body; }
    std::size_t bodyCount() const { return bodies_.size(); }

    // a = H f. With the bodies, a tied node's acceleration is its body's rigid motion at the node.
    void accelerations(const NodalVectors& force, NodalVectors& acceleration, int threads, std::span<const Eigen::Matrix3d> rotations = {}) const;
    // p = H^-1 v, the momenta of velocities v (conjugate gradients on H; for a start or a restart
    // with velocities but no momenta, not per step). With the bodies, the tied nodes' entries of v
    // are ignored and their momenta 0: theirs are their body's.
    void momentum(const NodalVectors& velocity, NodalVectors& momentum, int threads, std::span<const Eigen::Matrix3d> rotations = {}) const;
    // A lower bound on the mass a point force on the node moves, 1 / H_ii: what a contact pressing
    // on the node sees. S = D^-1/2 C D^-1/2 has eigenvalues in [0, 1], so (S^p)_ii falls with p:
    // exact for p = 1 and 2 (S_ii, |S e_i|^2), by (S^2)_ii for p = 3, by (S^4)_ii = |S^2 e_i|^2
    // for 4 <= p < 16 and by (S^8)_ii = |S^4 e_i|^2 for p >= 16, the largest over the node's free
    // components. Computed at the first call (a walk over the two rings of elements around each
    // node, or four: the loose bound of S^4 would keep a contact's step near that of 8 passes). With the bodies, the walk stops at their
    // nodes, as if they were held: the products through a body, whose mass is many nodes', are left out.
    std::span<const double> pointLoadMasses() const;
    double beta() const { return beta_; }
    int smoothingPasses() const { return passes_; }

private:
    void smooth(const NodalVectors& in, NodalVectors& out, int threads, std::span<const Eigen::Matrix3d> rotations) const;   // out = T in
    // Sets the tied nodes' entries of v to their bodies' rigid motion (v's body entries).
    void placeOnTiedNodes(NodalVectors& v, std::span<const Eigen::Matrix3d> rotations) const;
    Eigen::Matrix3d worldInertia(std::size_t body, std::span<const Eigen::Matrix3d> rotations) const;

    std::vector<mesh::Hex> hexes_;
    std::vector<std::array<double, 8>> share_;
    std::vector<std::array<double, 3>> meanWeight_;   // per element and component: 1 / the mass its mean is over (0: no free mass)
    double pointLoadInverseMass(std::size_t node, int component) const;   // the bound on H_ii
    std::vector<double> lumped_;
    mutable std::vector<double> pointLoadMass_;
    std::vector<std::uint8_t> free_;
    std::vector<std::uint8_t> inMeans_;   // per node: the components in the element means (free, or tied with the bodies)
    std::vector<Body> bodies_;            // with Means::withBoardMotion only
    NodeElementAdjacency adjacency_;
    double beta_;
    int passes_;
    std::vector<double> entryShare_;   // adjacency_'s entries' shares, in its order
    mutable std::vector<std::array<double, 3>> mean_;   // per element, the three components together (read by the gather)
    mutable NodalVectors scratchA_, scratchB_;
};

} // namespace softgrain::fem
