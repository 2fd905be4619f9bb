#pragma once
// Detection, not modelling, of the membrane touching or passing through itself. Self-contact has
// no force in the model: a curling finger or a folding wrinkle on its concave side would pass
// through itself silently, and every result after that is meaningless. This finds it.
//
// It works on the mesh's boundary quads (mesh::boundaryFaces, each split into two triangles
// along its 0-2 diagonal) in the current configuration, and flags two kinds of event between a
// pair of faces that are not neighbours:
//   - crossing: an edge of one face passes through a triangle of the other (two surfaces that
//     intersect always have such an edge), or a node lies behind the other face, over it, within
//     depthFraction of the element size (the signed distance against its outward normal);
//   - touching: a node within gapFraction of the element size of the other face;
// the node tests skip a node that lay behind the face's plane in the mesh too (the far skin of a
// cap or wall thicker than the exclusion radius, squeezed thin: a thin layer, not a contact).
// Neighbours are faces that share a node or whose centres were closer than exclusionSizes
// element sizes in the reference mesh: the two skins of one thin wall (two cells through it) and
// the faces around a node are always close and never count. What is detected is two surface
// patches that were well apart in the mesh coming together; a fold tighter than the exclusion
// radius is not seen (with two or three elements across it the mesh cannot resolve it either,
// and it shows as element collapse instead).
//
// The element size is the median length of the boundary edges in the reference mesh. Candidate
// pairs come from a uniform grid over the faces' bounding boxes, rebuilt at each check: O(faces).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "fem/ExplicitSolver.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

struct SelfContactOptions {
    double gapFraction = 0.1;      // closer than this times the element size: touching (0: crossings only)
    double exclusionSizes = 3.0;   // faces closer than this many element sizes in the mesh are neighbours
    double depthFraction = 0.5;    // a node up to this times the element size behind a face has crossed it
};

// The worst event found: a crossing before any touching; of the crossings, the node deepest
// inside another part (a node's depth: the smallest behind the faces it has crossed); of the
// touchings, the smallest gap; ties to the lowest index (so that it does not depend on threads).
struct SelfContactEvent {
    bool crossing = false;    // the node (or an edge from it) has passed through the face
    double distance = 0;      // crossing: how far the node is behind the face; touching: the gap (m)
    std::int32_t node = 0;    // the mesh node on one part of the surface
    std::size_t face = 0;     // the face on the other part, an index into SurfaceSelfContact::faces()
    Eigen::Vector3d nodePosition = Eigen::Vector3d::Zero();         // now
    Eigen::Vector3d facePoint = Eigen::Vector3d::Zero();            // now: the closest or crossing point on the face
    Eigen::Vector3d faceCentre = Eigen::Vector3d::Zero();           // now
    Eigen::Vector3d nodeReference = Eigen::Vector3d::Zero();        // in the mesh
    Eigen::Vector3d faceReferenceCentre = Eigen::Vector3d::Zero();  // in the mesh
    std::size_t facePairs = 0;   // pairs of faces flagged in all, this one included
};

class SurfaceSelfContact {
public:
    explicit SurfaceSelfContact(const mesh::HexMesh& mesh, const SelfContactOptions& options = {});

    // The worst event at these node positions (the mesh's numbering), none if the surface is
    // clear. Non-finite positions are left to the solver's own checks: none is reported.
    // Parallel over the faces (OpenMP); the result does not depend on the thread count.
    std::optional<SelfContactEvent> check(const NodalVectors& positions) const;

    std::span<const mesh::Quad> faces() const { return faces_; }
    double elementSize() const { return elementSize_; }
    double gap() const { return options_.gapFraction * elementSize_; }
    double depth() const { return options_.depthFraction * elementSize_; }
    double exclusionRadius() const { return options_.exclusionSizes * elementSize_; }

private:
    SelfContactOptions options_;
    mesh::NodeCoordinates reference_;
    std::vector<mesh::Quad> faces_;
    std::vector<Eigen::Vector3d> referenceCentre_;   // per face
    std::vector<Eigen::Vector3d> referenceNormal_;   // per face, outward, unit
    double elementSize_ = 0;
};

} // namespace softgrain::fem
