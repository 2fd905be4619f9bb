#include "StartState.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Provenance.hpp"
#include "coupling/DemStateFile.hpp"
#include "coupling/FemStateFile.hpp"
#include "coupling/ObjectStateFile.hpp"
#include "io/StateFiles.hpp"

namespace softgrain::solvers {

namespace {

// The particles as packed: none may start inside another or outside its cavity.
void checkFreshStart(const coupling::CoupledSolver& solver, const coupling::CaseSettings& settings, const std::filesystem::path& particleFile)
{
    const auto d = solver.diagnostics();
    if (d.largestOverlapFraction > settings.control.limits.maxOverlapFraction)
        throw core::InputError({particleFile.string(), 0}, "", "particle " + std::to_string(d.largestOverlapParticle) + " starts with an overlap of "
                                                                   + std::to_string(d.largestOverlapFraction) + " of its radius, above failure/maxOverlapFraction: "
                                                                     "repack the chambers (packParticles)");
    if (const std::size_t outside = solver.particlesOutside(); outside > 0)
        throw core::InputError({particleFile.string(), 0}, "", std::to_string(outside)
                                                                   + " particles lie outside their chamber's cavity (the chamber column names the cavity): repack the chambers (packParticles)");
}

// A restart continues bit for bit: the membrane's and the particles' complete states, every
// tangential spring, and the time steps in use.
void restoreRestart(coupling::CoupledSolver& solver, const std::filesystem::path& dir, const std::string& name)
{
    solver.fem().restoreState(coupling::readFemState(dir / "fem.state"));
    solver.dem().restoreState(coupling::readDemState(dir / "dem.state"));
    // An object added to a case after this time was written (bendingStiffness' probe object)
    // enters the run here at its dictionary's pose, at rest: only one that cannot have moved
    // before this time (free and held until now or later, or prescribed to start now or later).
    // Any other object without its state is a restart that lost it, and is refused.
    if (const fem::RigidObject* object = solver.object()) {
        const double t = solver.time() - 1e-9 * std::max(1.0, solver.time());   // the time directory's name, to rounding
        if (std::filesystem::exists(dir / "object.state") || !object->restsUntil(t)) solver.restoreObject(coupling::readObjectState(dir / "object.state"));
        else std::printf("Object: none in %s (no object.state), held until then: it enters the run here at constant/objectProperties' pose\n", name.c_str());
    }
    const auto state = core::Dictionary::readFile(dir / "solverState");
    solver.restoreTimeSteps(state.getPositive("demTimeStep"), state.getPositive("femTimeStep"));
    std::printf("Restarted from %s: membrane (fem.state), particles and their contact springs (dem.state), cycle %lld\n", name.c_str(),
                static_cast<long long>(solver.cycles()));
}

} // namespace

std::unique_ptr<coupling::CoupledSolver> startSolver(const core::Case& theCase, const coupling::CaseSettings& settings, const mesh::HexMesh& mesh,
                                                     const core::RunStart& run)
{
    const auto& start = run.start;
    const auto particleFile = theCase.time(start.name) / "particles";
    auto particles = io::readParticles(particleFile, settings.particleMaterials.size());
    std::printf("Starting from time %s: %zu particles\n", start.name.c_str(), particles.size());
    std::vector<std::filesystem::path> inputs{theCase.system("controlDict"), theCase.constant("materialProperties"), theCase.constant("contactProperties"),
                                              theCase.constant("actuationProperties"), theCase.constant("membrane.msh"), particleFile};
    if (start.value > 0) {
        // A restart builds the solver from the bed at time 0 and then restores the time's whole
        // state (dem.state holds every particle): what the solver takes from the particles it is
        // built with is then the uninterrupted run's, the expansion's reference radii r0 of
        // r = r0 (1 + eps(t)) above all. Built from this time's grown radii, the chamber would
        // grow again from them, and the restart fail within its first steps.
        const auto bedFile = theCase.time(core::Case::timeName(0.0)) / "particles";
        if (std::filesystem::exists(bedFile)) {
            auto bed = io::readParticles(bedFile, settings.particleMaterials.size());
            // The same particles: chamber, material and, where nothing grows them, radius.
            const bool expansion = settings.actuation.mode == coupling::ActuationMode::expansion;
            const auto differs = [&](std::size_t i) {
                return bed.chamber[i] != particles.chamber[i] || bed.material[i] != particles.material[i]
                       || ((!expansion || bed.chamber[i] != settings.actuation.chamber) && bed.radius[i] != particles.radius[i]);
            };
            std::size_t first = 0;
            while (first < bed.size() && first < particles.size() && !differs(first)) ++first;
            if (bed.size() != particles.size() || first < bed.size())
                throw core::InputError({bedFile.string(), 0}, "", bed.size() != particles.size()
                                           ? "the bed at time 0 has " + std::to_string(bed.size()) + " particles, " + particleFile.string() + " "
                                                 + std::to_string(particles.size()) + ": a restart continues the run that started from this bed"
                                           : "particle " + std::to_string(first) + " differs from " + particleFile.string()
                                                 + "'s in chamber, material or (not grown) radius: a restart continues the run that started from this bed");
            particles = std::move(bed);
            inputs.push_back(bedFile);
        } else if (settings.actuation.mode == coupling::ActuationMode::expansion) {
            throw core::InputError({bedFile.string(), 0}, "", "missing: a restart of an expansion run needs the bed at time 0, whose radii the "
                                                                  "particles grow from (constant/actuationProperties expansion)");
        }
    }
    if (settings.object) inputs.push_back(theCase.constant("objectProperties"));
    if (start.value > 0) {
        for (const char* f : {"fem.state", "dem.state", "solverState"}) inputs.push_back(theCase.time(start.name) / f);
        if (settings.object) inputs.push_back(theCase.time(start.name) / "object.state");
    }
    core::recordProvenance(theCase.root(), "demFemSolver", inputs);

    // A time step the case fixed is an input: its refusal names controlDict's entry (and only its
    // refusal: any other fault keeps its own message).
    std::unique_ptr<coupling::CoupledSolver> solver;
    try {
        solver = std::make_unique<coupling::CoupledSolver>(settings, mesh, std::move(particles));
    } catch (const coupling::FixedTimeStepRefused& e) {
        throw settings.controlDict.subDict("timeStep").error("demTimeStep", e.what());
    }
    if (start.value == 0) checkFreshStart(*solver, settings, particleFile);
    else restoreRestart(*solver, theCase.time(start.name), start.name);
    return solver;
}

} // namespace softgrain::solvers
