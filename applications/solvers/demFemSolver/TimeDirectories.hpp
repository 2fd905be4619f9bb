#pragma once
// The coupled solver's time directories: each holds the complete state (particles, membrane,
// fem.state, dem.state, solverState), written atomically (core::Case::writeTime).
#include "core/Case.hpp"
#include "coupling/CoupledSolver.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::solvers {

// The solver's state now, as the time directory of its time.
void writeTimeDirectory(const core::Case& theCase, const coupling::CoupledSolver& solver);

// Completes 0/ (packParticles writes only its particles) with the membrane at rest in the mesh,
// so that every time directory, the first included, holds the full state. Nothing if 0/membrane
// exists.
void completeStartDirectory(const core::Case& theCase, const mesh::HexMesh& mesh);

} // namespace softgrain::solvers
