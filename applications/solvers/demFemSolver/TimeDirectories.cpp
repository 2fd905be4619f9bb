#include "TimeDirectories.hpp"

#include <cstdio>

#include "core/Dictionary.hpp"
#include "coupling/DemStateFile.hpp"
#include "coupling/FemStateFile.hpp"
#include "coupling/ObjectStateFile.hpp"
#include "io/StateFiles.hpp"

namespace softgrain::solvers {

void writeTimeDirectory(const core::Case& theCase, const coupling::CoupledSolver& solver)
{
    const std::string name = core::Case::timeName(solver.time());
    theCase.writeTime(name, [&](const std::filesystem::path& dir) {
        // Particles with their physical masses (density scaling undone) so that the file
        // describes the material, not the numerical trick.
        dem::ParticleData particles = solver.dem().particles();
        const double scaling = solver.particleDensityScaling();
        for (std::size_t i = 0; i < particles.size(); ++i) {
            particles.mass[i] /= scaling;
            particles.inertia[i] /= scaling;
        }
        io::writeParticles(dir / "particles", particles);
        const auto& fem = solver.fem();
        io::MembraneState membrane;
        membrane.position.x = fem.positions().x; membrane.position.y = fem.positions().y; membrane.position.z = fem.positions().z;
        membrane.velocity.x = fem.velocities().x; membrane.velocity.y = fem.velocities().y; membrane.velocity.z = fem.velocities().z;
        io::writeMembrane(dir / "membrane", membrane);
        coupling::writeFemState(dir / "fem.state", fem.saveState());
        coupling::writeDemState(dir / "dem.state", solver.dem().saveState());
        if (solver.object()) coupling::writeObjectState(dir / "object.state", solver.objectState());

        core::Dictionary state;
        char value[128];
        const auto put = [&](const char* key, double v) { std::snprintf(value, sizeof value, "%.17g", v); state.set(key, value); };
        put("time", solver.time());
        put("cycle", static_cast<double>(solver.cycles()));
        put("demTimeStep", solver.timeSteps().dem);
        put("femTimeStep", solver.timeSteps().fem);
        put("particleDensityScaling", scaling);
        if (solver.endBoard()) {
            const auto& board = fem.rigidBody(*solver.endBoard());
            std::snprintf(value, sizeof value, "(%.17g %.17g %.17g)", board.centre.x(), board.centre.y(), board.centre.z());
            state.set("endBoardCentre", value);
            const Eigen::AngleAxisd rotation(board.rotation);
            const Eigen::Vector3d axis = rotation.axis() * rotation.angle();
            std::snprintf(value, sizeof value, "(%.17g %.17g %.17g)", axis.x(), axis.y(), axis.z());
            state.set("endBoardRotationVector", value);
        }
        state.writeFile(dir / "solverState", "solverState");
    });
}

void completeStartDirectory(const core::Case& theCase, const mesh::HexMesh& mesh)
{
    if (std::filesystem::exists(theCase.time("0") / "membrane")) return;
    theCase.writeTime("0", [&](const std::filesystem::path& dir) {
        for (const auto& f : std::filesystem::directory_iterator(theCase.time("0"))) std::filesystem::copy(f.path(), dir / f.path().filename());
        io::MembraneState membrane{mesh.nodes, mesh::NodeCoordinates{}};
        membrane.velocity.x.assign(mesh.nodes.size(), 0.0); membrane.velocity.y = membrane.velocity.x; membrane.velocity.z = membrane.velocity.x;
        io::writeMembrane(dir / "membrane", membrane);
    });
}

} // namespace softgrain::solvers
