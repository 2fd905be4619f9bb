// membraneSolver: quasi-static runs of the membrane alone (no particles), for validation cases.
//
// Description
//     Reads system/membraneSolverDict: the mesh (a structured box, or constant/membrane.msh from
//     gripperMesh), the material and element formulation by name, fixed face groups, a dead
//     traction on a face group applied in load steps, an optional eigenstrain in a box region, and
//     the relaxation method. Each load step is relaxed to equilibrium by dynamic relaxation; the
//     mean displacement of the probe face group and the energy account are written to
//     postProcessing/membraneSolver/0/probe.dat after every step.
//
// Usage
//     membraneSolver [-case DIR]
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/Application.hpp"
#include "core/AtomicFile.hpp"
#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "core/InputError.hpp"
#include "core/Messages.hpp"
#include "core/Selection.hpp"
#include "fem/ExplicitSolver.hpp"
#include "fem/MaterialInput.hpp"
#include "mesh/BoxMesh.hpp"
#include "mesh/MshReader.hpp"

using namespace softgrain;

namespace {

mesh::HexMesh readMesh(const core::Dictionary& dict, const core::Case& theCase)
{
    const std::vector<std::string> kinds{"box", "msh"};
    if (dict.getChoice("mesh", kinds) == "msh") return mesh::readMsh(theCase.constant("membrane.msh"));
    const auto& box = dict.subDict("box");
    const std::vector<int> cells = box.get<std::vector<int>>("cells");
    if (cells.size() != 3) throw box.error("cells", "expected three cell counts (nx ny nz)");
    return mesh::boxMesh(box.get<Eigen::Vector3d>("origin"), box.get<Eigen::Vector3d>("size"), {cells[0], cells[1], cells[2]});
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"membraneSolver", "Quasi-static membrane-only runs (no particles) from system/membraneSolverDict.", {}, false};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto dict = core::Dictionary::readFile(theCase.system("membraneSolverDict"));
        dict.allowUnread("FoamFile");

        // 1. Mesh, material, formulation.
        const mesh::HexMesh mesh = readMesh(dict, theCase);
        std::printf("Mesh: %zu hexahedra, %zu nodes\n", mesh.hexes.size(), mesh.nodes.size());
        fem::SolverOptions options;
        options.density = dict.getPositive("density");
        const core::Messages messages = core::Messages::standard();
        options.formulation = core::selectByName(dict, "formulation", "element formulation", fem::kFormulations, messages, "onePointHourglass").formulation;
        const std::vector<std::string> relaxations{"adaptive", "kinetic", "none"};
        const std::string relaxation = dict.getChoiceOrDefault("relaxation", relaxations, "adaptive");
        options.adaptiveDamping = relaxation == "adaptive";
        options.kineticDamping = relaxation == "kinetic";
        fem::ExplicitSolver solver(mesh, fem::readMaterial(dict, "material", messages), options);

        // 2. Boundary conditions and loads.
        for (const auto& group : dict.get<std::vector<std::string>>("fixedFaces")) solver.fixNodes(mesh.nodesOf(group));
        double loadFactor = 0;
        if (dict.found("traction")) {
            const auto& traction = dict.subDict("traction");
            solver.addSurfaceTraction(traction.get<std::string>("faceGroup"), traction.get<Eigen::Vector3d>("value"),
                                      [&loadFactor](double) { return loadFactor; });
        }
        if (dict.found("eigenstrain")) {
            const auto& e = dict.subDict("eigenstrain");
            const Eigen::Vector3d low = e.get<Eigen::Vector3d>("regionMin"), high = e.get<Eigen::Vector3d>("regionMax");
            std::vector<std::int32_t> elements;
            for (std::size_t k = 0; k < mesh.hexes.size(); ++k) {
                Eigen::Vector3d centre = Eigen::Vector3d::Zero();
                for (auto n : mesh.hexes[k]) centre += mesh.nodes[n] / 8.0;
                if ((centre.array() >= low.array()).all() && (centre.array() <= high.array()).all()) elements.push_back(std::int32_t(k));
            }
            std::vector<std::string> laws;
            for (const auto& law : fem::rampLaws()) laws.emplace_back(law.name);
            solver.addEigenstrain(elements, {fem::rampLawByName(e.getChoice("law", laws)), e.get<double>("finalStrain"), 0.0,
                                             e.getPositive("duration")});
            std::printf("Eigenstrain %g on %zu elements\n", e.get<double>("finalStrain"), elements.size());
        }
        const auto loadSteps = dict.get<std::vector<double>>("loadSteps");
        const double tolerance = dict.getPositiveOrDefault("tolerance", 1e-6);
        const int maxSteps = dict.getOrDefault<int>("maxSteps", 1000000);
        const std::string probe = dict.get<std::string>("probe");
        const auto probeNodes = mesh.nodesOf(probe);
        dict.checkAllRead();

        // 3. Load steps, each relaxed to equilibrium.
        const auto out = theCase.root() / "postProcessing" / "membraneSolver" / "0";
        std::filesystem::create_directories(out);
        // The table is written once every load step is done, atomically: never half a table.
        std::string table = "# loadFactor time steps probe_ux probe_uy probe_uz internalEnergy hourglassEnergy relativeBalanceError\n";
        for (double factor : loadSteps) {
            loadFactor = factor;
            int steps = 0;
            double residual = 1;
            while (steps < maxSteps) {
                const double dt = solver.stableTimeStep();
                for (int n = 0; n < 200; ++n, ++steps) solver.step(dt);
                double internalNorm = 0;
                for (std::size_t i = 0; i < mesh.nodes.size(); ++i) internalNorm += solver.internalForces()[i].squaredNorm();
                residual = solver.outOfBalanceForce() / std::max(solver.externalForceNorm(), std::sqrt(internalNorm));
                if (residual < tolerance && steps >= 1000) break;
            }
            Eigen::Vector3d u = Eigen::Vector3d::Zero();
            for (auto n : probeNodes) u += (solver.positions()[n] - solver.referencePositions()[n]) / double(probeNodes.size());
            const auto& e = solver.energy();
            std::printf("load factor %g: %d steps, residual %.2e, probe displacement (%.6g %.6g %.6g) m\n", factor, steps, residual, u.x(),
                        u.y(), u.z());
            char line[512];
            std::snprintf(line, sizeof line, "%.10g %.10g %d %.10g %.10g %.10g %.10g %.10g %.3e\n", factor, solver.time(), steps, u.x(),
                          u.y(), u.z(), e.internal, e.hourglass, e.relativeBalanceError());
            table += line;
            if (residual >= tolerance) std::printf("Warning: load factor %g not converged in %d steps\n", factor, maxSteps);
        }
        core::writeFileAtomically(out / "probe.dat", table);
        std::printf("Wrote %s\n", (out / "probe.dat").string().c_str());
        return 0;
    });
}
