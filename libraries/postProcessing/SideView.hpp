#pragma once
// Data for a side view of the finger (looking along y at the x-z plane, the bending plane), for
// plotCase's picture of the deformed finger with its particles.
#include <string>

#include "dem/ParticleData.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::postProcessing {

// The edges of the faces of `group` whose reference normal is along +-y (|n_y| > 0.9), at the
// given positions, projected on x-z: gnuplot data blocks "x z" per edge, separated by blank lines.
// For "outer" this is the side walls' grid; for a chamber group its outline in the side view.
std::string sideViewEdges(const mesh::HexMesh& mesh, const mesh::NodeCoordinates& positions, const std::string& group);

// One line "x z radius chamber" per particle.
std::string sideViewParticles(const dem::ParticleData& particles);

} // namespace softgrain::postProcessing
