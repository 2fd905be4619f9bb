#pragma once
// Selective mass scaling (Olovsson, Simonsson & Unosson 2005, IJNME 63; LS-DYNA's IMSCL): each
// element's mass matrix is its lumped one, D_e = diag(d_e), plus
//
//     A_e = beta_e (D_e - d_e d_e^T / m_e),        m_e = sum of d_e,
//
// which is zero on a rigid translation of the element and (1 + beta_e) D_e on every motion of its
// nodes relative to its centre of mass. A finger's bending modes move each small element almost
// rigidly (the relative motion within an element of size h is h / L of the motion), so they keep
// their frequency; the element's own modes, which set the stable step, slow down by
// sqrt(1 + beta_e). The price is a mass matrix that is no longer diagonal: every step solves
// M a = f by conjugate gradients (the matrix is well conditioned: its eigenvalues relative to its
// diagonal lie within [1 / (1 + beta), 1]).
//
// The added part acts only between free components: a component that is prescribed or tied to a
// rigid body keeps its lumped mass and takes no part in A (P A P, P the projection on the free
// components), so that M stays symmetric positive definite and a fixed clamp costs nothing. Near
// such nodes a rigid translation of the free nodes alone sees some added mass; the end board's
// layer of elements is one such place.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fem/ConjugateGradients.hpp"
#include "fem/NodalVectors.hpp"
#include "fem/NodeElementAdjacency.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

class SelectiveMass {
public:
    // elementShares: each element's eight lumped nodal masses (the rows the assembled lumped masses
    // were summed from); beta: per element (0: none); lumpedMass: the assembled nodal masses;
    // freeComponents: per node, bit c set when component c is free.
    SelectiveMass(std::span<const mesh::Hex> hexes, std::vector<std::array<double, 8>> elementShares, std::vector<double> beta,
                  std::span<const double> lumpedMass, std::vector<std::uint8_t> freeComponents);

    // y = M x.
    void multiply(const NodalVectors& x, NodalVectors& y, int threads) const;
    // Solves M a = r by Jacobi-preconditioned conjugate gradients to a relative residual
    // |r - M a| / |r| below tolerance (in the norm of M's diagonal inverse: an acceleration).
    // `a` comes in as the first guess and leaves as the solution. The sums are blocked as
    // deterministicSum's, so the result is bitwise the same for any thread count.
    // Returns the iterations taken; throws std::runtime_error when maxIterations do not suffice.
    int solve(const NodalVectors& r, NodalVectors& a, int threads, double tolerance = 1e-9, int maxIterations = 1000) const;

    // A lower bound on the mass a point force on the node moves, 1 / (M^-1)_ii, from the node's own
    // elements (a patch without its outer elements' stiffening of the neighbours, so its inverse
    // bounds M's from above): what a contact pressing on the node sees. Between the lumped mass and
    // M_ii; about 0.56 of M_ii for a surface node of a sheet at beta = 24.
    double pointLoadMass(std::size_t node) const { return pointLoadMass_[node]; }
    std::span<const double> pointLoadMasses() const { return pointLoadMass_; }
    std::span<const double> diagonal() const { return diagonal_; }
    double largestBeta() const { return largestBeta_; }

private:
    void elementMeans(const NodalVectors& x, NodalVectors& mean, int threads) const;

    std::vector<mesh::Hex> hexes_;
    std::vector<std::array<double, 8>> share_;   // d_e, per element
    std::vector<double> beta_, elementMass_;
    std::vector<double> lumped_, diagonal_, pointLoadMass_;
    std::vector<double> selfWeight_;                         // per node: sum_e beta_e d_ei
    std::vector<std::uint8_t> free_;
    NodeElementAdjacency adjacency_;
    double largestBeta_ = 0;
    mutable NodalVectors scratchMean_;
    mutable ConjugateGradientScratch scratch_;
};

} // namespace softgrain::fem
