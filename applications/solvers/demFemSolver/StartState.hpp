#pragma once
// The coupled solver as the run starts: built from the case's settings, the mesh and the start
// time directory's particles; checked (a fresh start: no particle inside another or outside its
// cavity) or, on a restart, given back its complete state so that it continues bit for bit.
#include <memory>

#include "core/Case.hpp"
#include "core/RunStart.hpp"
#include "coupling/CaseSettings.hpp"
#include "coupling/CoupledSolver.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::solvers {

// Records the run's inputs (provenance.log) too. Throws InputError for a packing that cannot
// start and for a fixed time step the membrane refuses (naming controlDict's timeStep/demTimeStep).
std::unique_ptr<coupling::CoupledSolver> startSolver(const core::Case& theCase, const coupling::CaseSettings& settings, const mesh::HexMesh& mesh,
                                                     const core::RunStart& run);

} // namespace softgrain::solvers
