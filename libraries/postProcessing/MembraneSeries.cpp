#include "postProcessing/MembraneSeries.hpp"

#include <filesystem>

#include "core/InputError.hpp"
#include "mesh/MshReader.hpp"

namespace softgrain::postProcessing {

mesh::HexMesh readCaseMesh(const core::Case& theCase, const std::vector<std::string>& requiredGroups)
{
    const auto file = theCase.constant("membrane.msh");
    if (!std::filesystem::exists(file))
        throw core::InputError({file.string(), 0}, "", "the reference mesh is missing: run gripperMesh first");
    auto mesh = mesh::readMsh(file);
    mesh::requireFaceGroups(mesh, file, requiredGroups);
    return mesh;
}

std::vector<core::TimeDirectory> membraneTimes(const core::Case& theCase, const std::vector<core::TimeDirectory>& selected, const core::Messages& messages)
{
    std::vector<core::TimeDirectory> withMembrane;
    for (const auto& t : selected) {
        if (std::filesystem::exists(theCase.time(t.name) / "membrane")) withMembrane.push_back(t);
        else messages.info("Skipping time %s: no membrane file\n", t.name.c_str());
    }
    if (withMembrane.empty())
        throw core::InputError({theCase.root().string(), 0}, "", "none of the selected time directories holds a membrane file");
    return withMembrane;
}

io::MembraneState readMembraneAt(const core::Case& theCase, const core::TimeDirectory& time, const mesh::HexMesh& mesh)
{
    return io::readMembrane(theCase.time(time.name) / "membrane", mesh.nodes.size());
}

} // namespace softgrain::postProcessing
