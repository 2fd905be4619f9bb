#include "coupling/CoupledSolver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <utility>

#include "dem/TimeStep.hpp"
#include "fem/Eigenstrain.hpp"
#include "fem/HexGeometry.hpp"
#include "mesh/MeshParts.hpp"

namespace softgrain::coupling {
namespace {

// The membrane is the last DEM material: the particles' own come first, in file order.
dem::MaterialTable demMaterials(const CaseSettings& s)
{
    dem::MaterialTable table = s.particleMaterials;
    for (auto& m : table) {
        m.youngsModulus *= s.control.quasiStatic.particleStiffnessScaling;
        m.density *= s.control.quasiStatic.particleDensityScaling;
    }
    table.push_back({"membrane", s.membrane.density, s.membrane.contactYoungsModulus, s.membrane.contactPoissonRatio});
    return table;
}

double smallestRadius(const dem::ParticleData& p)
{
    double r = std::numeric_limits<double>::max();
    for (double x : p.radius) r = std::min(r, x);
    return p.size() ? r : 1e-3;
}

// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double solidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    return 2.0 * std::atan2(numerator, denominator);
}

} // namespace

CoupledSolver::CoupledSolver(const CaseSettings& settings, const mesh::HexMesh& mesh, dem::ParticleData particles)
    : settings_(settings), mesh_(mesh)
{
    const auto& q = settings_.control.quasiStatic;
    for (const auto& group : settings_.boundary.contactGroups)
        if (mesh_.faceGroups.count(group)) chamberGroups_.push_back(group);
    if (chamberGroups_.empty()) throw SimulationFailure("the mesh has none of the particles' contact face groups");

    // The membrane: fixed top face, rigid end board tied to the tip face.
    fem::SolverOptions options;
    options.formulation = settings_.membrane.formulation;
    options.hourglass = settings_.membrane.hourglass;
    options.density = settings_.membrane.density * q.membraneMassScaling;
    options.timeStepSafetyFactor = settings_.control.timeStep.femSafetyFactor;
    options.massDamping = q.membraneDamping;
    options.selectiveMassScaling = q.selectiveMassScaling;
    options.selectiveMassMethod = q.selectiveMassMethod == "consistent" ? fem::SolverOptions::SelectiveMassMethod::consistent
                                                                         : fem::SolverOptions::SelectiveMassMethod::reciprocal;
    options.reciprocalSmoothingPasses = q.reciprocalSmoothingPasses;
    options.reciprocalMeans = q.selectiveMassBesideConstraints == "scaled"      ? fem::ReciprocalMass::Means::overWholeElement
                              : q.selectiveMassBesideConstraints == "boardMotion" ? fem::ReciprocalMass::Means::withBoardMotion
                                                                                  : fem::ReciprocalMass::Means::overFreeMass;
    options.kineticDamping = q.kineticDamping;
    options.adaptiveDamping = q.adaptiveDamping;
    options.energyBalanceTolerance = settings_.control.limits.energyBalanceTolerance;
    options.threads = 0;
    fem_ = std::make_unique<fem::ExplicitSolver>(mesh_, settings_.membrane.material, options);
    if (!settings_.boundary.fixedGroup.empty()) fem_->fixNodes(mesh_.nodesOf(settings_.boundary.fixedGroup));
    nodeParts_ = mesh::nodeParts(mesh_);
    partCount_ = nodeParts_.empty() ? 0 : static_cast<std::size_t>(*std::max_element(nodeParts_.begin(), nodeParts_.end())) + 1;
    // One end board per finger: a gripper's fingers share no node, and one board over all their
    // tips would tie them together.
    if (!settings_.boundary.endBoardGroup.empty())
        for (const auto& tipNodes : mesh::splitByPart(mesh_.nodesOf(settings_.boundary.endBoardGroup), nodeParts_)) {
            // The board's box in the finger's own frame. A gripper turns its fingers about the z
            // axis, each finger's own x radial through its tip's centre (mesh::GripperGeometry):
            // the box is measured and its inertia built in that frame, then turned into the world.
            Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
            if (partCount_ > 1) {
                Eigen::Vector3d mean = Eigen::Vector3d::Zero();
                for (auto n : tipNodes) mean += mesh_.nodes[n];
                const double angle = std::atan2(mean.y(), mean.x());
                // Quarter turns exact (cos pi = -1, not sin pi = 1.2e-16): a finger along a world
                // axis keeps the board it had before boards were turned.
                const auto exact = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : std::abs(std::abs(v) - 1) < 1e-12 ? std::copysign(1.0, v) : v; };
                const double c = exact(std::cos(angle)), sn = exact(std::sin(angle));
                turn << c, -sn, 0, sn, c, 0, 0, 0, 1;
            }
            Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
            for (auto n : tipNodes) {
                const Eigen::Vector3d own = turn.transpose() * mesh_.nodes[n];
                low = low.cwiseMin(own);
                high = high.cwiseMax(own);
            }
            const double t = settings_.endBoard.thickness;
            const Eigen::Vector3d size(high.x() - low.x(), high.y() - low.y(), t);
            const Eigen::Vector3d centre(0.5 * (low.x() + high.x()), 0.5 * (low.y() + high.y()), low.z() - 0.5 * t);
            fem::RigidBodyProperties board = fem::RigidBodyProperties::box(settings_.endBoard.density, size, turn * centre);
            board.inertia = turn * board.inertia * turn.transpose();
            endBoards_.push_back(fem_->tieRigidBody(tipNodes, board));
        }
    if (!endBoards_.empty()) endBoard_ = endBoards_.front();
    const Eigen::Vector3d g(settings_.control.gravity.x, settings_.control.gravity.y, settings_.control.gravity.z);
    if (g.squaredNorm() > 0) fem_->addGravity(g, settings_.membrane.density);

    // The particles, with density and stiffness scaling, and the membrane as their wall.
    for (std::size_t i = 0; i < particles.size(); ++i) {
        particles.mass[i] *= q.particleDensityScaling;
        particles.inertia[i] *= q.particleDensityScaling;
    }
    dem::MaterialTable materials = demMaterials(settings_);
    const int membraneMaterial = static_cast<int>(materials.size()) - 1;
    dem::DemSettings demSettings;
    demSettings.skin = 0.2 * smallestRadius(particles);
    // Weight from the physical masses: density scaling adds inertia, not weight.
    demSettings.gravity = settings_.control.gravity * (1.0 / q.particleDensityScaling);
    demSettings.accumulation = settings_.control.deterministic ? dem::ForceAccumulation::deterministic : dem::ForceAccumulation::direct;
    dem_ = std::make_unique<dem::DemSimulation>(std::move(particles), materials, settings_.contact, demSettings);
    dem_->setVelocityDrag(settings_.control.quasiStatic.particleDamping);
    membraneWall_ = std::make_unique<MembraneWall>(mesh_, chamberGroups_, membraneMaterial);
    wallIndex_ = dem_->addTriangulatedWall(membraneWall_->makeWall(*fem_));
    contactReaction_ = std::make_unique<ContactReaction>(membraneWall_->meshNodes());
    // Over the membrane's whole boundary, not only the particles' walls: a curl or a fold can
    // bring any two parts of it together.
    fem::SelfContactOptions selfContact;
    selfContact.gapFraction = settings_.control.limits.minSelfContactGapFraction;
    selfContact_ = std::make_unique<fem::SurfaceSelfContact>(mesh_, selfContact);

    for (const auto& hex : mesh_.hexes) membraneVolume_ += fem::uniformGradient(fem::gatherNodes(mesh_.nodes, hex)).volume;
    setUpActuation();
    setUpObject();
    chooseTimeSteps();
    // Forces of the initial state: the first sub-step's kick uses them, and stage 2 passes on
    // the reaction of exactly the force each kick used.
    dem_->computeForces();
    markEquilibriumWindow();
}

void CoupledSolver::setUpActuation()
{
    const auto& a = settings_.actuation;
    if (a.tipLoad) {
        const std::string group = settings_.boundary.endBoardGroup.empty() ? "tip" : settings_.boundary.endBoardGroup;
        const auto nodes = mesh_.nodesOf(group);
        const TipLoad load = *a.tipLoad;
        fem_->addPointLoad(nodes, load.force / static_cast<double>(nodes.size()),
                           [load](double t) { return std::clamp((t - load.startTime) / load.rampTime, 0.0, 1.0); });
        settings_.messages.info("Tip load: (%g %g %g) N on the end board, ramped from t = %g s over %g s\n", load.force.x(), load.force.y(), load.force.z(),
                    load.startTime, load.rampTime);
    }
    const fem::RampShape shape = fem::rampLawByName(a.law);
    switch (a.mode) {
    case ActuationMode::shrinkage: {
        std::vector<std::int32_t> all(mesh_.hexes.size());
        std::iota(all.begin(), all.end(), 0);
        fem_->addEigenstrain(all, fem::EigenstrainHistory{shape, a.finalStrain, 0.0, a.actuationTime});
        settings_.messages.info("Actuation: membrane eigenstrain %s to %g over %g s\n", a.law.c_str(), a.finalStrain, a.actuationTime);
        break;
    }
    case ActuationMode::expansion: {
        dem::RadiusGrowthSettings g;
        g.law = a.law;
        g.expansionCoefficient = a.gamma;
        g.initialTemperature = 0.0;
        g.finalTemperature = a.temperatureRise;
        g.startTime = 0.0;
        g.endTime = a.actuationTime;
        g.chamber = a.chamber;
        dem_->setRadiusGrowth(dem::RadiusGrowth(g, std::as_const(*dem_).particles()));
        settings_.messages.info("Actuation: chamber %d particles grow %s by %g over %g s (mass constant)\n", a.chamber, a.law.c_str(), a.finalStrain, a.actuationTime);
        break;
    }
    case ActuationMode::pneumatic:
    case ActuationMode::vacuum: {
        const std::string group = "chamber" + std::to_string(a.chamber);
        if (!mesh_.faceGroups.count(group)) throw SimulationFailure("actuation chamber " + group + " is not in the mesh");
        const double p = a.pressure, duration = a.actuationTime;
        fem_->addFollowerPressure(group, [shape, p, duration](double t) { return p * shape(std::clamp(t / duration, 0.0, 1.0)); });
        settings_.messages.info("Actuation: %s pressure %g Pa on %s, %s over %g s\n", toString(a.mode).c_str(), p, group.c_str(), a.law.c_str(), duration);
        break;
    }
    }
}

void CoupledSolver::setUpObject()
{
    if (!settings_.object) return;
    object_ = settings_.object->object;
    objectContact_ = std::make_unique<fem::ObjectContact>(mesh_, fem_->nodalMasses(), settings_.object->contact, nodeParts_);
    objectLoad_.parts.resize(objectContact_->partCount());
    settings_.messages.info("Object contact: %zu boundary nodes of %zu membrane part%s, stable step %.3g s\n", objectContact_->nodeCount(), partCount_,
                            partCount_ == 1 ? "" : "s", objectContact_->stepLimit());
}

double CoupledSolver::objectStepLimit() const
{
    return objectContact_ ? settings_.control.timeStep.femSafetyFactor * objectContact_->stepLimit() : std::numeric_limits<double>::infinity();
}

ObjectState CoupledSolver::objectState() const
{
    if (!object_) return {};
    return {object_->state, objectContact_->springs()};
}

void CoupledSolver::restoreObject(const ObjectState& state)
{
    if (!object_) throw SimulationFailure("restart: the state has an object, the case none (constant/objectProperties)");
    object_->state = state.body;
    objectContact_->restoreSprings(state.springs);
}

void CoupledSolver::chooseTimeSteps()
{
    const auto& t = settings_.control.timeStep;
    steps_.subCycles = t.subCycles;
    const dem::ParticleData& particles = std::as_const(*dem_).particles(); // a read: no repack at the next step
    steps_.rayleigh = particles.size() ? dem::rayleighTimeStep(particles, dem_->materials()) : 1.0;
    steps_.femCritical = fem_->criticalTimeStep();
    const double femStable = std::min(fem_->stableTimeStep(), objectStepLimit());
    if (t.automatic && t.autoSubCycles) {
        // The membrane's step, and as many DEM sub-steps in it as keep the DEM step at its factor
        // of the Rayleigh step (a scaled membrane mass allows several times the 10 of the paper).
        steps_.fem = femStable;   // (the wall contacts' limit is applied at the first check: no contact lists yet)
        steps_.subCycles = autoSubCycles(steps_.fem);
        steps_.dem = steps_.fem / steps_.subCycles;
    } else if (t.automatic) {
        steps_.dem = t.demSafetyFactor * steps_.rayleigh;
        steps_.fem = steps_.dem * steps_.subCycles;
        if (steps_.fem > femStable) {   // the membrane limits: shorten both
            steps_.fem = femStable;
            steps_.dem = femStable / steps_.subCycles;
        }
    } else {
        steps_.dem = t.fixedDemStep;
        steps_.fem = steps_.dem * steps_.subCycles;
        if (steps_.fem > steps_.femCritical)
            throw FixedTimeStepRefused("the fixed FEM step " + std::to_string(steps_.fem) + " s (demTimeStep x subCycles) is above the membrane's critical step "
                                    + std::to_string(steps_.femCritical) + " s: the run would blow up. Reduce system/controlDict timeStep/demTimeStep or subCycles, "
                                    "raise quasiStatic/membraneMassScaling, or use timeStep { mode automatic; }");
        if (particles.size()) {
            const auto assessment = dem::checkTimeStep(steps_.dem, particles, dem_->materials(), 1.0);
            if (assessment.warning) settings_.messages.warning(*assessment.warning);
        }
    }
    // Whole FEM steps per write interval, so that time directories fall on round times.
    const double interval = settings_.control.writeInterval;
    const double stepsPerWrite = std::ceil(interval / steps_.fem - 1e-9);
    steps_.fem = interval / stepsPerWrite;
    steps_.dem = steps_.fem / steps_.subCycles;
    dem_->setTimeStep(steps_.dem);
}

std::string CoupledSolver::describeWorstElement() const
{
    const auto worst = fem_->mostCompressedElement();
    char text[320];
    std::snprintf(text, sizeof text, "element %zu, in the mesh at (%.4g, %.4g, %.4g) m, at %.3g of its volume", worst.element,
                  worst.meshCentre.x(), worst.meshCentre.y(), worst.meshCentre.z(), worst.volumeRatio);
    std::string out = text;
    // The particle whose surface is nearest one of the element's nodes: a large or fast one there
    // points at a particle load rather than the actuation.
    const dem::ParticleData& p = dem().particles();
    std::size_t nearest = p.size();
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (const auto& node : worst.nodes) {
            const double d = (Eigen::Vector3d(p.x[i], p.y[i], p.z[i]) - node).norm() - p.radius[i];
            if (d < gap) gap = d, nearest = i;
        }
    if (nearest < p.size()) {
        std::snprintf(text, sizeof text, "; nearest particle %zu (chamber %d, diameter %.3g m, speed %.3g m/s), its surface %.3g m from the nearest node",
                      nearest, p.chamber[nearest], 2 * p.radius[nearest],
                      Eigen::Vector3d(p.vx[nearest], p.vy[nearest], p.vz[nearest]).norm(), gap);
        out += text;
    }
    return out;
}

bool CoupledSolver::updateTimeSteps()
{
    const double membraneStable = fem_->stableTimeStep();
    if (!(membraneStable > 0) || !std::isfinite(membraneStable))
        throw SimulationFailure("the membrane's stable time step is " + std::to_string(membraneStable) + " s at t = " + std::to_string(time())
                                + " s: an element has collapsed or inverted (" + describeWorstElement() + "). The load is too large for the "
                                  "membrane (actuation pressure or strain, or a particle pressing on it), or the run is not quasi-static (a "
                                  "longer actuationTime, more membraneDamping)");
    // The membrane's nodes against the particles' contacts: a stiff wall contact law
    // (materialProperties membrane/contact) limits the coupling step as the elements do. Half
    // the limit: it is taken per contact (a node may carry several), and a contact may stiffen
    // fourfold before the next check (a particle pushed in; at 0.9 of it the 1.5 mm finger
    // inverted an element right after its overlap had doubled within 140 cycles).
    const double contactStable = std::min(0.5 * dem_->wallContactStepLimit(wallIndex_), objectStepLimit());
    stepLimitedByContact_ = contactStable < membraneStable;
    const double stable = std::min(membraneStable, contactStable);
    // (A contact that stiffens without end is a particle pressed ever deeper: the overlap check's.)
    if (membraneStable < settings_.control.limits.minTimeStepFraction * steps_.femCritical) {
        std::ostringstream msg;
        msg << "the membrane's stable time step collapsed to " << membraneStable << " s at t = " << time() << " s, " << membraneStable / steps_.femCritical
            << " of its " << steps_.femCritical << " s at the start (failure/minTimeStepFraction " << settings_.control.limits.minTimeStepFraction
            << "): an element is collapsing (" << describeWorstElement() << "). Likely causes: a St Venant-Kirchhoff membrane compressed beyond its limit (use neoHookean), "
               "an actuation strain or pressure too large for the membrane, or a run that is not quasi-static";
        throw SimulationFailure(msg.str());
    }
    if (steps_.fem <= stable) return false;
    // A margin, so that the step is not cut again at every check while the mesh keeps shrinking.
    steps_.fem = 0.9 * stable;
    // With subCycles auto the DEM keeps its own step: fewer sub-steps in the shorter FEM step.
    if (settings_.control.timeStep.autoSubCycles) steps_.subCycles = autoSubCycles(steps_.fem);
    steps_.dem = steps_.fem / steps_.subCycles;
    return true;
}

int CoupledSolver::autoSubCycles(double femStep) const
{
    return std::max(1, static_cast<int>(std::ceil(femStep / (settings_.control.timeStep.demSafetyFactor * steps_.rayleigh) - 1e-9)));
}

void CoupledSolver::restoreTimeSteps(double demStep, double femStep)
{
    if (!(demStep > 0) || !(femStep > 0)) throw SimulationFailure("restart: time steps must be positive");
    steps_.dem = demStep;
    steps_.fem = femStep;
    // With subCycles auto the count is the run's own, not what the restart state would choose now.
    if (settings_.control.timeStep.autoSubCycles) steps_.subCycles = std::max(1, static_cast<int>(std::lround(femStep / demStep)));
    dem_->setTimeStep(demStep);
    markEquilibriumWindow();   // from the restored state on
}

void CoupledSolver::advanceCycle(double femStep)
{
    if (femStep <= 0 || femStep > steps_.fem) femStep = steps_.fem;
    const double demStep = femStep / steps_.subCycles;
    dem_->setTimeStep(demStep);
    auto& wall = dem_->triangulatedWall(wallIndex_);
    // 1. The wall takes the membrane's current surface.
    membraneWall_->updateWall(wall, *fem_);
    // 2. DEM sub-steps against it, each adding the reaction of the forces it starts from
    //    (ContactReaction: the impulse the particles lose is the one the membrane receives).
    for (int s = 0; s < steps_.subCycles; ++s) {
        contactReaction_->addSubStep(wall);
        dem_->step(); // with the quasi-static drag on the particles (setVelocityDrag)
    }
    demStepsTaken_ += steps_.subCycles;
    // 3. Their mean reaction loads the membrane.
    contactReaction_->loadMembrane(*fem_);
    // 4. The object's contact forces at x_n join them.
    if (object_) {
        try {
            objectLoad_ = objectContact_->apply(*object_, fem_->positions(), fem_->velocities(), femStep, fem_->nextStepLoads());
        } catch (const std::runtime_error& e) {
            throw SimulationFailure("the object's contact failed at t = " + std::to_string(time()) + " s: " + e.what());
        }
    }
    // 5. One FEM step; the object takes the opposite forces for the same averaged step, so that
    //    the momentum the membrane gains is the one the object loses.
    const double startTime = time();
    objectLoadTime_ = startTime;
    const double dtAverage = cycles() == 0 ? 0.5 * femStep : 0.5 * (fem_->previousStep() + femStep);
    fem_->step(femStep);
    if (object_) object_->advance(objectLoad_.force + object_->appliedLoad(startTime), objectLoad_.torque, dtAverage, femStep, startTime);
    // Every cycle, not with the other health checks: a collapsing cell inverts within a few
    // cycles, and the check reads only the step's own element results.
    checkCollapse();
}

Diagnostics CoupledSolver::diagnostics() const
{
    Diagnostics d;
    const auto& p = dem().particles();
    d.demKinetic = p.kineticEnergy();
    d.contactElastic = dem_->contactElasticEnergy();
    d.particleContacts = dem_->particleContactCount();
    const auto& e = fem_->energy();
    d.femKinetic = e.kinetic;
    d.femInternal = e.internal + e.hourglass;
    d.femStrain = e.internal;
    d.femHourglassPhysical = fem_->physicalHourglassEnergy();
    d.femExternalWork = e.externalWork;
    d.eigenstrainWork = e.eigenstrainWork;
    d.femBalanceError = e.relativeBalanceError();
    d.membraneResidual = fem_->relativeOutOfBalance();
    d.particleResidual = dem_->forceBalance().relative();
    const auto& list = dem_->neighbourList();
    const auto rowStart = list.rowStart();
    const auto partner = list.partner();
    for (std::size_t i = 0; i + 1 < rowStart.size(); ++i)
        for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
            const auto j = static_cast<std::size_t>(partner[k]);
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
            const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
            const double fraction = overlap / std::min(p.radius[i], p.radius[j]);
            if (fraction > d.largestOverlapFraction) {
                d.largestOverlapFraction = fraction;
                d.largestOverlapParticle = i;
                d.largestOverlapPartner = j;
            }
        }
    const auto& wall = dem_->triangulatedWall(wallIndex_);
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (const auto& c : wall.contactsOf(i)) {
            d.largestWallOverlap = std::max(d.largestWallOverlap, c.overlap);
            if (c.overlap / p.radius[i] > d.largestOverlapFraction) {
                d.largestOverlapFraction = c.overlap / p.radius[i];
                d.largestOverlapParticle = i;
                d.largestOverlapPartner.reset();
                d.largestOverlapPoint = {c.point.x, c.point.y, c.point.z};
            }
        }
        d.largestParticleSpeed = std::max(d.largestParticleSpeed, std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]));
    }
    return d;
}

std::size_t CoupledSolver::particlesOutside() const
{
    // Winding number of each cavity's deformed surface around each particle centre: 1 inside.
    const auto& p = dem().particles();
    const auto& x = fem_->positions();
    // Each chamber's faces, looked up once, not per particle.
    std::map<int, const std::vector<mesh::Quad>*> cavityFaces;
    for (int chamber : p.chamber)
        if (!cavityFaces.count(chamber)) {
            const auto it = mesh_.faceGroups.find("chamber" + std::to_string(chamber));
            cavityFaces[chamber] = it == mesh_.faceGroups.end() ? nullptr : &it->second.faces;
        }
    std::vector<std::size_t> outside(p.size(), 0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto* faces = cavityFaces.at(p.chamber[i]);
        if (!faces) continue;
        const Eigen::Vector3d c(p.x[i], p.y[i], p.z[i]);
        double angle = 0;
        for (const auto& q : *faces) {
            const Eigen::Vector3d a = x[q[0]] - c, b = x[q[1]] - c, cc = x[q[2]] - c, d = x[q[3]] - c;
            angle += solidAngle(a, b, cc) + solidAngle(a, cc, d);
        }
        // The faces point into the cavity, so an inside point sees -4 pi.
        if (std::abs(angle / (4 * M_PI) + 1.0) > 0.5) outside[i] = 1;
    }
    return std::accumulate(outside.begin(), outside.end(), std::size_t{0});
}

void CoupledSolver::checkHealth(const Diagnostics& d) const
{
    checkFinite();
    checkOverlap(d);
    checkHourglass(d);
    checkQuasiStatic(d);
    checkSelfContact();
}

void CoupledSolver::checkFinite() const
{
    const auto& p = dem().particles();
    char where[256];
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!std::isfinite(p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i])) {
            std::snprintf(where, sizeof where, "particle %zu has a NaN or infinite position or velocity at t = %.6g s (cycle %lld)", i, time(),
                          static_cast<long long>(cycles()));
            throw SimulationFailure(std::string(where) + ": the DEM step is above its stable limit; lower timeStep/demSafetyFactor or the particle stiffness");
        }
}

void CoupledSolver::checkOverlap(const Diagnostics& d) const
{
    if (d.largestOverlapFraction <= settings_.control.limits.maxOverlapFraction) return;
    const auto& p = dem().particles();
    const auto i = d.largestOverlapParticle;
    char where[256];
    std::snprintf(where, sizeof where, "particle %zu (chamber %d, radius %.4g m) at (%.4g, %.4g, %.4g) m overlaps by %.3g of its radius at t = %.6g s, above failure/maxOverlapFraction = %.3g",
                  i, p.chamber[i], p.radius[i], p.x[i], p.y[i], p.z[i], d.largestOverlapFraction, time(), settings_.control.limits.maxOverlapFraction);
    // Against what: a pair pressed together, or a particle pressed into (or through) the membrane.
    char with[192];
    if (d.largestOverlapPartner) {
        const auto j = *d.largestOverlapPartner;
        std::snprintf(with, sizeof with, ", pressed against particle %zu (chamber %d, radius %.4g m) at (%.4g, %.4g, %.4g) m",
                      j, p.chamber[j], p.radius[j], p.x[j], p.y[j], p.z[j]);
    } else {
        const auto& q = d.largestOverlapPoint;
        std::snprintf(with, sizeof with, ", pressed into the membrane at (%.4g, %.4g, %.4g) m", q.x(), q.y(), q.z());
    }
    throw SimulationFailure(std::string(where) + with + ": contacts too soft for the load (particleStiffnessScaling too small?) or particles tunnelling");
}

void CoupledSolver::checkCollapse() const
{
    const double limit = settings_.control.limits.minVolumeFraction;
    const double left = fem_->smallestStressFreeVolumeRatio();
    if (left >= limit) return;
    std::ostringstream msg;
    msg << "the membrane collapsed at t = " << time() << " s: an element is compressed to " << left << " of its stress-free volume, below failure/minVolumeFraction "
        << limit << " (" << describeWorstElement() << "). Likely causes: a St Venant-Kirchhoff membrane compressed beyond its limit (use neoHookean), "
           "an actuation strain or pressure too large for the membrane, or a run that is not quasi-static";
    throw SimulationFailure(msg.str());
}

void CoupledSolver::checkHourglass(const Diagnostics& d) const
{
    const double limit = settings_.control.limits.maxHourglassFraction;
    // Below the FEM's own energy floor the fraction is noise (the first cycles of a run).
    const double floor = 1e-8 * fem::smallStrainModuli(settings_.membrane.material).young * membraneVolume_;
    if (limit >= 1 || d.femStrain + d.femHourglassPhysical < floor || d.hourglassFraction() <= limit) return;
    char what[512];
    std::snprintf(what, sizeof what,
                  "the membrane's hourglass modes hold %.3g of its strain energy at t = %.6g s (%.3g J at physical stabilisation against %.3g J of strain energy), "
                  "above failure/maxHourglassFraction = %.3g: the one-point element's zero-energy modes have grown. Switch hourglass control on "
                  "(constant/materialProperties membrane/hourglass { type stiffness; coefficient 1; }) or use formulation fBar",
                  d.hourglassFraction(), time(), d.femHourglassPhysical, d.femStrain, limit);
    throw SimulationFailure(what);
}

void CoupledSolver::checkQuasiStatic(const Diagnostics& d) const
{
    const double limit = settings_.control.limits.maxKineticToInternal;
    if (limit <= 0 || time() < settings_.actuation.actuationTime || d.kineticToInternal() <= limit) return;
    char what[512];
    std::snprintf(what, sizeof what,
                  "the run is not quasi-static: kinetic energy %.3g times the stored energy at t = %.6g s, after the actuation (%g s), above "
                  "failure/maxKineticToInternal = %.3g. Less membraneMassScaling or particleDensityScaling, a longer actuationTime, or more damping",
                  d.kineticToInternal(), time(), settings_.actuation.actuationTime, limit);
    throw SimulationFailure(what);
}

std::string CoupledSolver::describeSurfacePlace(const Eigen::Vector3d& now, const Eigen::Vector3d& inMesh, const std::vector<std::int32_t>& nodes) const
{
    // The face groups that hold all of these nodes (one node: the groups it lies on; a face: its own).
    std::string groups;
    for (const auto& [name, group] : mesh_.faceGroups) {
        bool holds = false;
        for (const auto& q : group.faces) {
            std::size_t shared = 0;
            for (const auto n : nodes) shared += std::count(q.begin(), q.end(), n) > 0;
            if (shared == nodes.size()) { holds = true; break; }
        }
        if (holds) groups += (groups.empty() ? "" : ", ") + name;
    }
    char text[256];
    std::snprintf(text, sizeof text, "now at (%.4g, %.4g, %.4g) mm, in the mesh at (%.4g, %.4g, %.4g) mm: z = %.4g mm along the finger%s%s",
                  1e3 * now.x(), 1e3 * now.y(), 1e3 * now.z(), 1e3 * inMesh.x(), 1e3 * inMesh.y(), 1e3 * inMesh.z(), 1e3 * inMesh.z(),
                  groups.empty() ? "" : ", on face group ", groups.c_str());
    return text;
}

void CoupledSolver::checkSelfContact() const
{
    const auto found = selfContact_->check(fem_->positions());
    if (!found) return;
    const auto& e = *found;
    const double limit = settings_.control.limits.minSelfContactGapFraction;
    double zLow = 0, zHigh = 0;
    if (mesh_.nodes.size()) {
        const auto [low, high] = std::minmax_element(mesh_.nodes.z.begin(), mesh_.nodes.z.end());
        zLow = *low, zHigh = *high;
    }
    const auto& faceNodes = selfContact_->faces()[e.face];
    char what[512];
    if (e.crossing)
        std::snprintf(what, sizeof what, "the membrane has passed through itself at t = %.6g s: node %d is %.3g mm deep behind a face of another part of the membrane's surface, %.3g mm from it in the mesh",
                      time(), e.node, 1e3 * e.distance, 1e3 * (e.nodeReference - e.faceReferenceCentre).norm());
    else
        std::snprintf(what, sizeof what, "the membrane touches itself at t = %.6g s: node %d is %.3g mm from a face of another part of the membrane's surface, %.3g mm from it in the mesh: "
                      "below failure/minSelfContactGapFraction = %.3g of the %.3g mm element size",
                      time(), e.node, 1e3 * e.distance, 1e3 * (e.nodeReference - e.faceReferenceCentre).norm(), limit, 1e3 * selfContact_->elementSize());
    std::ostringstream msg;
    msg << what << ". The node: " << describeSurfacePlace(e.nodePosition, e.nodeReference, {e.node})
        << ". The face (its centre): " << describeSurfacePlace(e.faceCentre, e.faceReferenceCentre, {faceNodes.begin(), faceNodes.end()});
    char span[160];
    std::snprintf(span, sizeof span, " (z runs along the finger from %.4g mm to %.4g mm)", 1e3 * zHigh, 1e3 * zLow);
    msg << span << "; " << e.facePairs << (e.facePairs == 1 ? " pair of faces" : " pairs of faces") << " flagged in all. "
        << "Self-contact is not modelled: this is the finger curling onto itself (places far apart along it) or a wrinkle on its concave side "
           "folding over (places close along it), and the membrane would pass through itself from here on. End the run before this time "
           "(endTime) or actuate less (a smaller strain or pressure); wrinkles a few elements long may be the mesh's own (hourglass "
           "modes): a finer mesh (gripperMeshDict elementSize) or formulation fBar";
    throw SimulationFailure(msg.str());
}

} // namespace softgrain::coupling
