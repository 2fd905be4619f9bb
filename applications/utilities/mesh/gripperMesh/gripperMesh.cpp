// gripperMesh: meshes the dual-chamber membrane of a soft gripper finger.
//
// Description
//     Reads system/gripperMeshDict (geometry a1, a2, t0, t1, t2, b, L; variant; elementSize,
//     wallCells, refinement; optionally gripper { fingers 2..4; palmRadius; } for a gripper of
//     several such fingers about the z axis, each with its chamber 1 facing the axis), builds an all-hexahedral conforming mesh with the gmsh C++ API and
//     writes constant/membrane.msh (gmsh 4.1) and VTK/mesh.vtu, VTK/meshSurfaces.vtu. It then reads
//     the mesh back as the solver will and checks it: element quality, the membrane and cavity
//     volumes against their exact values, and that each cavity surface is closed.
//
// Usage
//     gripperMesh [-case DIR]
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "GripperMesher.hpp"
#include "core/Application.hpp"
#include "core/Dictionary.hpp"
#include "core/Provenance.hpp"
#include "io/VtkWriters.hpp"
#include "mesh/MeshChecks.hpp"
#include "mesh/MshReader.hpp"

using namespace softgrain;

int main(int argc, char* argv[])
{
    const core::AppInfo info{"gripperMesh", "Meshes the dual-chamber membrane from system/gripperMeshDict with gmsh.", {}, false};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());

        // 1. Geometry and resolution.
        const auto dict = core::Dictionary::readFile(theCase.system("gripperMeshDict"));
        // Every entry has a default (the paper's finger), but an empty file is a mistake (a file
        // truncated or not yet written), not a request for the defaults.
        const auto keywords = dict.keywords();
        if (std::none_of(keywords.begin(), keywords.end(), [](const std::string& k) { return k != "FoamFile"; }))
            throw core::InputError({theCase.system("gripperMeshDict").string(), 0}, "",
                                   "the dictionary is empty; expected the geometry (variant, a1, a2, t0, t1, t2, b, L) and the resolution "
                                   "(elementSize, wallCells, refinement), as in tutorials/shrinkage/dualChamber/system/gripperMeshDict");
        const auto geometry = mesh::GripperGeometry::read(dict);
        dict.checkAllRead();
        core::recordProvenance(theCase.root(), "gripperMesh", {theCase.system("gripperMeshDict")});
        std::printf("Geometry (%s): a1 = %g, a2 = %g, t0 = %g, t1 = %g, t2 = %g, b = %g, L = %g m\n", toString(geometry.variant).c_str(),
                    geometry.a1, geometry.a2, geometry.t0, geometry.t1, geometry.t2, geometry.b, geometry.L);
        std::printf("Resolution: elementSize = %g m, wallCells = %d, refinement = %d\n", geometry.elementSize, geometry.wallCells,
                    geometry.refinement);
        if (geometry.fingers > 1)
            std::printf("Gripper: %d fingers about the z axis, inner faces (chamber 1's side) %g m from it\n", geometry.fingers, geometry.palmRadius);
        std::printf("\n");

        // 2. Mesh with gmsh and write constant/membrane.msh.
        const auto mshFile = theCase.constant("membrane.msh");
        gripperMesh::writeGripperMesh(geometry, mshFile);

        // 3. Read it back exactly as the solver will.
        const mesh::HexMesh m = mesh::readMsh(mshFile);
        std::vector<std::string> groups{"fixed", "tip", "outer"};
        for (std::size_t k = 1; k <= geometry.cavities().size(); ++k) groups.push_back("chamber" + std::to_string(k));
        mesh::requireFaceGroups(m, mshFile, groups);

        // 4. Quality and volumes against the exact values.
        std::vector<double> jacobians;
        double worst = 1.0;
        for (const auto& hex : m.hexes) {
            jacobians.push_back(mesh::scaledJacobian(m.nodes, hex));
            worst = std::min(worst, jacobians.back());
        }
        std::printf("Nodes: %zu, hexahedra: %zu, smallest scaled Jacobian: %.6f\n", m.nodes.size(), m.hexes.size(), worst);
        const double volume = mesh::meshVolume(m), exact = geometry.fingers * geometry.solidVolume();
        std::printf("Membrane volume: %.9e m^3 (exact %.9e, relative error %.1e)\n", volume, exact, std::abs(volume - exact) / exact);
        bool ok = worst > 0.0;
        const auto cavities = geometry.cavities();
        for (std::size_t k = 0; k < cavities.size(); ++k) {
            const auto& faces = m.faceGroups.at("chamber" + std::to_string(k + 1)).faces;
            // The faces point out of the material, into the cavity: its volume is minus the flux.
            const double v = -mesh::enclosedVolume(m.nodes, faces), e = geometry.fingers * cavities[k].volume();
            const auto closure = mesh::checkClosure(faces);
            std::printf("Cavity chamber%zu: volume %.9e m^3 (exact %.9e, relative error %.1e), %zu faces, %s\n", k + 1, v, e,
                        std::abs(v - e) / e, faces.size(), closure.closedAndConsistent() ? "closed, consistent normals" : "NOT CLOSED");
            ok = ok && closure.closedAndConsistent();
        }
        for (const auto& [name, group] : m.faceGroups) std::printf("Face group %-9s %zu faces\n", name.c_str(), group.faces.size());

        // 5. VTK files for ParaView.
        const io::DataArray quality{"scaledJacobian", 1, jacobians};
        io::writeHexMeshVtu(theCase.root() / "VTK" / "mesh.vtu", m.nodes, m.hexes, {}, std::span(&quality, 1));
        std::vector<mesh::Quad> allFaces;
        io::DataArray groupId{"group", 1, {}};
        int id = 0;
        std::printf("\nVTK/meshSurfaces.vtu group ids:");
        for (const auto& [name, group] : m.faceGroups) {
            allFaces.insert(allFaces.end(), group.faces.begin(), group.faces.end());
            groupId.values.insert(groupId.values.end(), group.faces.size(), id);
            std::printf(" %d = %s", id++, name.c_str());
        }
        io::writeQuadsVtu(theCase.root() / "VTK" / "meshSurfaces.vtu", m.nodes, allFaces, std::span(&groupId, 1));
        std::printf("\nWrote %s, VTK/mesh.vtu, VTK/meshSurfaces.vtu\n", mshFile.string().c_str());
        if (!ok) {
            std::cerr << "gripperMesh: the mesh failed its checks (inverted element or open cavity surface)\n";
            return 3;
        }
        return 0;
    });
}
