#pragma once
// The membrane of a case over its selected times: the reference mesh (constant/membrane.msh) and,
// for each selected time directory that holds a `membrane` file, the node positions.
//
// A selected time without a `membrane` file (typically 0/, where packParticles writes only the
// particles) is skipped with a note on standard output; when no selected time has one, that is
// an error. A membrane file with another node count is an error naming the file (io::readMembrane).
#include <string>
#include <vector>

#include "core/Case.hpp"
#include "core/Messages.hpp"
#include "io/StateFiles.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::postProcessing {

// Reads constant/membrane.msh; throws core::InputError naming it when missing or when it lacks a
// required face group.
mesh::HexMesh readCaseMesh(const core::Case& theCase, const std::vector<std::string>& requiredGroups);

// The selected times that have a membrane file, in time order; throws core::InputError when none.
std::vector<core::TimeDirectory> membraneTimes(const core::Case& theCase, const std::vector<core::TimeDirectory>& selected,
                                               const core::Messages& messages = core::Messages::standard());

io::MembraneState readMembraneAt(const core::Case& theCase, const core::TimeDirectory& time, const mesh::HexMesh& mesh);

} // namespace softgrain::postProcessing
