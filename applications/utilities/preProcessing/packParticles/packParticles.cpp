// packParticles: fills the chambers of the finger with particles.
//
// Description
//     Reads system/packParticlesDict (per chamber: material, diameter or diameterDistribution,
//     count, `count sameAs chamber<N>` or solidFraction, seed; and how to settle), the particle materials of
//     constant/materialProperties, the contact model of constant/contactProperties and the
//     cavity surfaces (face groups chamber1, chamber2, ...) of constant/membrane.msh. Every
//     request is checked before any work: a solid fraction above random close packing, particles
//     wider than the cavity or a count that does not fit fail at once.
//     Then: 1. random insertion without overlap at a reduced size; 2. DEM inside the fixed cavity
//     walls while the particles grow back to full size and settle (under gravity or by
//     compression alone) until the mean kinetic energy falls below the threshold; 3. writes
//     0/particles (docs/formats.md) and VTK/particles_0.vtp (radius and chamber as point data),
//     and prints per chamber the count, solid fraction, largest overlap, stored contact
//     energy and the volume ratio J at which the bed would jam (0.64 / solid fraction). A bed settled with overlaps above 0.01 of a radius is still compressed (more
//     particles than fit at rest; it will push the membrane out when the run starts): a warning
//     naming the chamber and a fraction that fits, or a refusal above settling/maxOverlap.
//
// Usage
//     packParticles [-case DIR]
#include "CavitySurface.hpp"
#include "PackingRequest.hpp"
#include "ParticlePacker.hpp"

#include "core/Application.hpp"
#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "core/Provenance.hpp"
#include "coupling/ParticleInputs.hpp"
#include "io/StateFiles.hpp"
#include "io/VtkWriters.hpp"
#include "mesh/MeshParts.hpp"
#include "mesh/MshReader.hpp"

#include <cstdio>
#include <filesystem>
#include <map>

using namespace softgrain;

namespace {

std::string fillDescription(const packing::ChamberRequest& chamber)
{
    if (chamber.countSameAs)
        return "by count, as many as " + *chamber.countSameAs;
    return chamber.count ? "by count" : "by solid fraction";
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"packParticles", "Fills the chambers with settled particles from system/packParticlesDict.",
                             {}, false};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());

        // 1. Inputs, all checked before any work.
        const auto materialDict = core::Dictionary::readFile(theCase.constant("materialProperties"));
        const dem::MaterialTable materials = coupling::readParticleMaterials(materialDict.subDict("particles"));
        const auto contactDict = core::Dictionary::readFile(theCase.constant("contactProperties"));
        const coupling::ContactSettings contact = coupling::readContactSettings(contactDict);
        contactDict.checkAllRead();
        const auto dictFile = theCase.system("packParticlesDict");
        const auto dict = core::Dictionary::readFile(dictFile);
        const packing::PackingRequest asked = packing::readPackingRequest(dict, materials);
        dict.checkAllRead();

        const auto mshFile = theCase.constant("membrane.msh");
        const mesh::HexMesh membrane = mesh::readMsh(mshFile);
        std::vector<std::string> groups;
        for (const auto& c : asked.chambers)
            groups.push_back(c.name);
        mesh::requireFaceGroups(membrane, mshFile, groups);
        // A gripper's fingers (gripperMesh's gripper sub-dictionary) share each chamber's face
        // group, a closed surface per finger: every finger's cavity is packed as a chamber of its
        // own, to the same request, its seed moved on by the finger's number.
        const std::vector<int> parts = mesh::nodeParts(membrane);
        packing::PackingRequest request = asked;
        request.chambers.clear();
        std::vector<std::vector<mesh::Quad>> cavityFaces;
        std::vector<std::size_t> fingerOf;
        for (const auto& c : asked.chambers) {
            std::map<int, std::vector<mesh::Quad>> byFinger;
            for (const auto& q : membrane.faceGroups.at(c.name).faces) byFinger[parts[static_cast<std::size_t>(q[0])]].push_back(q);
            std::size_t finger = 0;
            for (auto& [part, faces] : byFinger) {
                request.chambers.push_back(c);
                request.chambers.back().seed += finger;
                cavityFaces.push_back(std::move(faces));
                fingerOf.push_back(++finger);
            }
        }
        const bool gripper = request.chambers.size() > asked.chambers.size();
        const auto label = [&](std::size_t c) {
            return gripper ? request.chambers[c].name + " of finger " + std::to_string(fingerOf[c]) : request.chambers[c].name;
        };
        core::recordProvenance(theCase.root(), "packParticles",
                               {theCase.constant("materialProperties"), theCase.constant("contactProperties"), dictFile, mshFile});
        std::vector<packing::CavitySurface> cavities;
        for (std::size_t c = 0; c < request.chambers.size(); ++c)
            cavities.emplace_back(request.chambers[c].name, membrane.nodes, cavityFaces[c]);
        const auto counts = packing::plannedCounts(request, cavities, dict.where());
        for (std::size_t c = 0; c < cavities.size(); ++c)
            std::printf("%s: cavity volume %.4e m^3, %zu particles of diameter %g to %g m (%s %s)\n",
                        label(c).c_str(), cavities[c].volume(), counts[c],
                        request.chambers[c].diameter.smallest, request.chambers[c].diameter.largest,
                        materials[static_cast<std::size_t>(request.chambers[c].material)].name.c_str(),
                        fillDescription(request.chambers[c]).c_str());

        // 2. Insert and settle.
        const auto result = packing::packParticles(request, cavities, counts, materials, contact.model);
        if (result.settled)
            std::printf("Settled after %.4f s: mean kinetic energy %.3e J per particle\n", result.settlingTime,
                        result.meanKineticEnergy);
        else
            std::printf("Not settled after maxTime %.4f s: mean kinetic energy %.3e J per particle is above the "
                        "threshold %.3e J\n",
                        result.settlingTime, result.meanKineticEnergy, request.settling.kineticEnergyPerParticle);
        for (std::size_t k = 0; k < result.chambers.size(); ++k) {
            const auto& c = result.chambers[k];
            std::printf("%s: %zu particles, solid fraction %.4f, largest overlap %.3e of a radius (walls %.3e), "
                        "stored contact energy %.3e J\n",
                        label(k).c_str(), c.count, c.solidFraction, c.largestOverlapRatio, c.largestWallOverlapRatio,
                        c.storedEnergy);
        }
        // How far each chamber can shrink before its bed jams: to random close packing, at the
        // volume ratio J = V0 / V = 0.64 / phi. A membrane shrinking freely by eps reaches
        // J = 1 / (1 + eps)^3 (2.92 at eps = -0.3): a bed that jams beyond it never stops its chamber.
        for (std::size_t k = 0; k < result.chambers.size(); ++k)
            std::printf("%s: solid fraction %.4f, the bed jams at J = %.3f (random close packing %.2f)\n", label(k).c_str(),
                        result.chambers[k].solidFraction, packing::jammingVolumeRatio(result.chambers[k].solidFraction), packing::randomClosePacking);

        // 3. A bed still compressed after settling was asked for more than its cavity holds at
        //    rest: refuse it rather than hand the solver a spring that fires at its first step.
        for (std::size_t c = 0; c < result.chambers.size(); ++c) {
            const auto finding = packing::checkOverfill(request.chambers[c], result.chambers[c], request.settling);
            if (!finding)
                continue;
            const auto& chamberDict = dict.subDict(request.chambers[c].name);
            const char* keyword = request.chambers[c].count ? "count" : "solidFraction";
            if (finding->refused)
                throw chamberDict.error(keyword, finding->message);
            std::printf("Warning: %s\n", chamberDict.error(keyword, finding->message).what());
        }

        // 4. Write 0/particles and VTK/particles_0.vtp; other files in 0/ are left alone.
        if (!result.settled)
            std::printf("Warning: not settled after maxTime: writing the state reached (raise maxTime to settle "
                        "further)\n");
        std::filesystem::create_directories(theCase.time("0"));
        io::writeParticles(theCase.time("0") / "particles", result.particles);
        std::filesystem::create_directories(theCase.root() / "VTK");
        const dem::ParticleData& p = result.particles;
        std::vector<io::DataArray> pointData{{"radius", 1, p.radius},
                                             {"chamber", 1, std::vector<double>(p.chamber.begin(), p.chamber.end())}};
        io::writeParticlesVtp(theCase.root() / "VTK" / "particles_0.vtp", p.x, p.y, p.z, pointData);
        std::printf("Wrote %s and %s\n", (theCase.time("0") / "particles").c_str(),
                    (theCase.root() / "VTK" / "particles_0.vtp").c_str());
        return 0;
    });
}
