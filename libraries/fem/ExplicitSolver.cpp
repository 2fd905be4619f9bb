#include "fem/ExplicitSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <omp.h>

#include "fem/ElementColouring.hpp"
#include "fem/NodalAccess.hpp"

namespace softgrain::fem {

using namespace detail;

void ExplicitSolver::ElementResults::resize(std::size_t n)
{
    for (auto* v : {&strainEnergy, &hourglassEnergy, &hourglassPower, &eigenstrainSensitivity, &minJacobian}) v->assign(n, 0.0);
}

ExplicitSolver::ExplicitSolver(const mesh::HexMesh& mesh, const Material& material, const SolverOptions& options)
    : mesh_(mesh), material_(material), moduli_(smallStrainModuli(material)), options_(options)
{
    const std::size_t nNodes = mesh_.nodes.size();
    const std::size_t nElements = mesh_.hexes.size();
    if (nElements == 0) throw std::invalid_argument("ExplicitSolver: the mesh has no elements");
    if (!(options_.density > 0)) throw std::invalid_argument("ExplicitSolver: density must be positive");

    colours_ = colourElements(mesh_.hexes, nNodes);
    elementDensity_.assign(nElements, options_.density);
    referenceVolume_.assign(nElements, 0.0);
    mass_.assign(nNodes, 0.0);

    const double pWave = moduli_.pWave();
    double totalVolume = 0;
    const bool selective = options_.selectiveMassScaling > 1;
    if (!(options_.selectiveMassScaling >= 1)) throw std::invalid_argument("ExplicitSolver: selectiveMassScaling must be >= 1 (1: off)");
    std::vector<double> elementStep;   // each element's own stable-step estimate, for selective scaling
    for (std::size_t e = 0; e < nElements; ++e) {
        const Matrix38 X = gatherNodes(mesh_.nodes, mesh_.hexes[e]);
        const UniformGradient ug = uniformGradient(X);
        if (!(ug.volume > 0)) {
            std::ostringstream msg;
            msg << "ExplicitSolver: element " << e << " has non-positive volume " << ug.volume
                << " in the reference mesh (check the node order: gmsh's hexahedron order is expected)";
            throw std::invalid_argument(msg.str());
        }
        totalVolume += ug.volume;
        referenceVolume_[e] = ug.volume;
        // Mass scaling: raise the density of elements whose critical step is below the target.
        if (options_.massScalingTargetStep > 0) {
            // The per-element estimate (not the power-iteration limit: this runs before any step).
            const double criticalStep = ug.volume / largestFaceArea(X) / std::sqrt(pWave / options_.density);
            if (criticalStep < options_.massScalingTargetStep) {
                const double scale = std::pow(options_.massScalingTargetStep / criticalStep, 2);
                elementDensity_[e] = options_.density * scale;
                addedMass_ += (elementDensity_[e] - options_.density) * ug.volume;
            }
        }
        const Eigen::Matrix<double, 1, 8> m = lumpedMasses(X, elementDensity_[e]);
        for (int a = 0; a < 8; ++a) mass_[mesh_.hexes[e][a]] += m(a);
        if (selective) {
            elementShare_.push_back({m(0), m(1), m(2), m(3), m(4), m(5), m(6), m(7)});
            elementStep.push_back(ug.volume / largestFaceArea(X) / std::sqrt(pWave / elementDensity_[e]));
        }
        if (options_.formulation == Formulation::onePointHourglass)
            onePoint_.push_back(makeOnePointElement(X, moduli_, elementDensity_[e], options_.hourglass));
        else
            full_.push_back(makeFullElement(X));
    }
    if (selective) {
        // Every element's deformation modes slowed to the target step, factor x the smallest.
        const double target = options_.selectiveMassScaling * *std::min_element(elementStep.begin(), elementStep.end());
        selectiveBeta_.resize(nElements);
        for (std::size_t e = 0; e < nElements; ++e)
            selectiveBeta_[e] = options_.selectiveMassMethod == SolverOptions::SelectiveMassMethod::consistent
                                    ? std::max(0.0, std::pow(target / elementStep[e], 2) - 1.0)
                                    : std::pow(options_.selectiveMassScaling, 2) - 1.0;
        if (options_.reciprocalSmoothingPasses < 1) throw std::invalid_argument("ExplicitSolver: reciprocalSmoothingPasses must be >= 1");
    }
    energyFloor_ = options_.energyCheckFloor > 0 ? options_.energyCheckFloor : 1e-8 * moduli_.young * totalVolume;

    constrained_.assign(nNodes, 0);
    bodyOfNode_.assign(nNodes, -1);
    eigenstrainOfElement_.assign(nElements, -1);
    elementEigenstrain_.assign(nElements, 0.0);

    state_.position = fromCoordinates(mesh_.nodes);
    state_.velocity = NodalVectors(nNodes);
    state_.previousExternalForce = NodalVectors(nNodes);
    state_.previousInternalForce = NodalVectors(nNodes);
    state_.previousDampingForce = NodalVectors(nNodes);
    dampingForce_ = NodalVectors(nNodes);
    state_.elementRotation.assign(nElements, Eigen::Quaterniond::Identity());
    state_.eigenstrainSensitivity.assign(nElements, 0.0);
    state_.previousEigenstrain.assign(nElements, 0.0);
    internalForce_ = NodalVectors(nNodes);
    nextStepLoads_ = NodalVectors(nNodes);
    externalForce_ = NodalVectors(nNodes);
    results_.resize(nElements);
}

double ExplicitSolver::dampingCoefficient() const
{
    return options_.massDamping + (options_.adaptiveDamping ? state_.adaptiveDamping : 0.0);
}

ExplicitSolver::ResidualWindow ExplicitSolver::residualWindowHere() const
{
    ResidualWindow w;
    w.time = state_.time;
    w.position = state_.position;
    w.velocity = state_.velocity;
    if (massIsScaled()) {
        // The momenta the step carries (once, by a solve, before the first step of a run).
        if (state_.momentum.size() == mass_.size()) w.momentum = state_.momentum;
        else momentumOf(state_.velocity, w.momentum);
        w.momentumDisplacement = momentumDisplacement_.size() == mass_.size() ? momentumDisplacement_ : NodalVectors(mass_.size());
    }
    return w;
}

void ExplicitSolver::markResidualWindow()
{
    residualWindow_ = std::move(newerResidualWindow_);
    newerResidualWindow_ = residualWindowHere();
    if (residualWindow_.position.size() != mass_.size()) residualWindow_ = newerResidualWindow_;
}

std::vector<std::uint8_t> ExplicitSolver::freeComponents() const
{
    std::vector<std::uint8_t> free(mass_.size());
    for (std::size_t i = 0; i < mass_.size(); ++i) free[i] = bodyOfNode_[i] >= 0 ? 0 : static_cast<std::uint8_t>(~constrained_[i] & 7u);
    return free;
}

const SelectiveMass* ExplicitSolver::selectiveMass() const
{
    if (selectiveBeta_.empty() || options_.selectiveMassMethod != SolverOptions::SelectiveMassMethod::consistent) return nullptr;
    if (!selectiveMass_) selectiveMass_.emplace(mesh_.hexes, elementShare_, selectiveBeta_, mass_, freeComponents());
    return &*selectiveMass_;
}

const ReciprocalMass* ExplicitSolver::reciprocalMass() const
{
    if (selectiveBeta_.empty() || options_.selectiveMassMethod != SolverOptions::SelectiveMassMethod::reciprocal) return nullptr;
    if (!reciprocalMass_) {
        std::vector<ReciprocalMass::Body> bodies;
        if (options_.reciprocalMeans == ReciprocalMass::Means::withBoardMotion)
            for (const TiedBody& body : bodies_) {
                if (body.nodes.size() < 2) throw std::invalid_argument("reciprocal mass with the board's motion: a rigid body needs two tied nodes or more");
                bodies.push_back({body.nodes, body.offsets, body.mass, body.inertia});
            }
        reciprocalMass_.emplace(mesh_.hexes, elementShare_, selectiveBeta_.front(), options_.reciprocalSmoothingPasses, mass_, freeComponents(),
                                options_.reciprocalMeans, std::move(bodies));
    }
    return &*reciprocalMass_;
}

bool ExplicitSolver::bodiesInReciprocalMass() const
{
    const ReciprocalMass* reciprocal = reciprocalMass();
    return reciprocal && reciprocal->bodyCount() > 0;
}

std::vector<Eigen::Matrix3d> ExplicitSolver::bodyRotations() const
{
    std::vector<Eigen::Matrix3d> rotations;
    for (const RigidBodyState& s : state_.rigidBodies) rotations.push_back(s.rotation);
    return rotations;
}

std::array<std::int32_t, 2> ExplicitSolver::bodyMomentumNodes(std::size_t body) const
{
    return {bodies_[body].nodes[0], bodies_[body].nodes[1]};
}

std::array<Eigen::Vector3d, 2> ExplicitSolver::bodyLoad(std::size_t b) const
{
    const RigidBodyState& s = state_.rigidBodies[b];
    Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (auto n : bodies_[b].nodes) {
        const Eigen::Vector3d f = externalForce_[n] - internalForce_[n];
        total += f;
        moment += (state_.position[n] - s.centre).cross(f);
    }
    return {total, moment};
}

Eigen::Vector3d ExplicitSolver::gyroscopicMoment(std::size_t b) const
{
    const RigidBodyState& s = state_.rigidBodies[b];
    return s.angularVelocity.cross(s.rotation * bodies_[b].inertia * s.rotation.transpose() * s.angularVelocity);
}

std::span<const double> ExplicitSolver::pointLoadMasses() const
{
    if (const SelectiveMass* consistent = selectiveMass()) return consistent->pointLoadMasses();
    if (const ReciprocalMass* reciprocal = reciprocalMass()) return reciprocal->pointLoadMasses();
    return mass_;
}

void ExplicitSolver::momentumOf(const NodalVectors& velocity, NodalVectors& momentum) const
{
    if (const SelectiveMass* consistent = selectiveMass()) return consistent->multiply(velocity, momentum, threadCount());
    if (const ReciprocalMass* reciprocal = reciprocalMass()) {
        if (!bodiesInReciprocalMass()) return reciprocal->momentum(velocity, momentum, threadCount());
        // The bodies' velocities after the nodes'; their momenta back into their tied nodes' entries.
        NodalVectors generalized(reciprocal->size()), generalizedMomentum;
        for (std::size_t i = 0; i < mass_.size(); ++i) generalized.set(i, velocity[i]);
        for (std::size_t b = 0; b < bodies_.size(); ++b) {
            generalized.set(reciprocal->bodyEntry(b), state_.rigidBodies[b].velocity);
            generalized.set(reciprocal->bodyEntry(b) + 1, state_.rigidBodies[b].angularVelocity);
        }
        reciprocal->momentum(generalized, generalizedMomentum, threadCount(), bodyRotations());
        momentum = NodalVectors(mass_.size());
        for (std::size_t i = 0; i < mass_.size(); ++i) momentum.set(i, generalizedMomentum[i]);
        for (std::size_t b = 0; b < bodies_.size(); ++b) {
            const auto [linear, angular] = bodyMomentumNodes(b);
            momentum.set(linear, generalizedMomentum[reciprocal->bodyEntry(b)]);
            momentum.set(angular, generalizedMomentum[reciprocal->bodyEntry(b) + 1]);
        }
        return;
    }
    momentum = NodalVectors(mass_.size());
    for (std::size_t i = 0; i < mass_.size(); ++i) momentum.set(i, mass_[i] * velocity[i]);
}

double ExplicitSolver::relativeOutOfBalance() const
{
    const double scale = std::hypot(externalNorm_, reactionNorm_);
    if (!(scale > 0)) return 0.0;
    const auto& w = residualWindow_;
    const double span = state_.time - w.time;
    if (!(span > 0) || w.position.size() != mass_.size()) return outOfBalance_ / scale;
    const double alpha = dampingCoefficient();
    const NodalVectors& x = state_.position;
    const NodalVectors& v = state_.velocity;
    // With selective mass scaling M (dv + alpha dx) = (p - p_w) + alpha (q - q_w), M not diagonal:
    // the momenta the step carries and their sum times dt (momentumDisplacement_).
    const std::size_t n = mass_.size();
    const bool scaled = massIsScaled() && w.momentum.size() == n && state_.momentum.size() == n && momentumDisplacement_.size() == n;
    const NodalVectors& p = state_.momentum;
    const NodalVectors& q = momentumDisplacement_;
    double squared = 0;
    for (std::size_t i = 0; i < mass_.size(); ++i) {
        if (bodyOfNode_[i] >= 0) continue;
        const Eigen::Vector3d mean = scaled ? Eigen::Vector3d(((p[i] - w.momentum[i]) + alpha * (q[i] - w.momentumDisplacement[i])) / span)
                                         : Eigen::Vector3d(mass_[i] * ((v[i] - w.velocity[i]) + alpha * (x[i] - w.position[i])) / span);
        for (int c = 0; c < 3; ++c)
            if (!(constrained_[i] & (1u << c))) squared += mean(c) * mean(c);
    }
    return std::sqrt(squared) / scale;
}

int ExplicitSolver::threadCount() const { return options_.threads > 0 ? options_.threads : omp_get_max_threads(); }

double ExplicitSolver::totalMass() const
{
    double total = 0;
    for (double m : mass_) total += m;
    for (const auto& b : bodies_) total += b.properties.mass;
    return total;
}

// ---------------------------------------------------------------- set-up

void ExplicitSolver::fixNodes(std::span<const std::int32_t> nodes, std::array<bool, 3> components)
{
    calibratedCriticalStep_ = 0;
    selectiveMass_.reset();   // its free components change
    reciprocalMass_.reset();
    for (auto n : nodes)
        for (int c = 0; c < 3; ++c)
            if (components[c]) {
                if (bodyOfNode_.at(n) >= 0) throw std::invalid_argument("fixNodes: node is tied to a rigid body");
                if (!(constrained_[n] & (1u << c))) constraints_.push_back({n, c, nullptr});
                constrained_[n] |= std::uint8_t(1u << c);
            }
}

void ExplicitSolver::prescribeDisplacement(std::span<const std::int32_t> nodes, int component, TimeFunction displacement)
{
    calibratedCriticalStep_ = 0;
    selectiveMass_.reset();   // its free components change
    reciprocalMass_.reset();
    if (component < 0 || component > 2) throw std::invalid_argument("prescribeDisplacement: component must be 0, 1 or 2");
    displacementLaws_.push_back(std::make_unique<TimeFunction>(std::move(displacement)));
    for (auto n : nodes) {
        if (bodyOfNode_.at(n) >= 0) throw std::invalid_argument("prescribeDisplacement: node is tied to a rigid body");
        if (constrained_[n] & (1u << component))
            throw std::invalid_argument("prescribeDisplacement: node component already constrained");
        constrained_[n] |= std::uint8_t(1u << component);
        constraints_.push_back({n, component, displacementLaws_.back().get()});
    }
}

std::size_t ExplicitSolver::tieRigidBody(std::span<const std::int32_t> nodes, const RigidBodyProperties& body)
{
    calibratedCriticalStep_ = 0;
    selectiveMass_.reset();   // its free components change
    reciprocalMass_.reset();
    if (nodes.empty()) throw std::invalid_argument("tieRigidBody: empty node set");
    TiedBody tied;
    tied.properties = body;
    tied.nodes.assign(nodes.begin(), nodes.end());
    // Centre of mass of board plus tied nodes; inertia about it (parallel axes).
    double mass = body.mass;
    Eigen::Vector3d moment = body.mass * body.centre;
    for (auto n : nodes) {
        if (bodyOfNode_.at(n) >= 0 || constrained_.at(n)) throw std::invalid_argument("tieRigidBody: node already tied or constrained");
        mass += mass_[n];
        moment += mass_[n] * mesh_.nodes[n];
    }
    if (!(mass > 0)) throw std::invalid_argument("tieRigidBody: zero mass");
    const Eigen::Vector3d centre = moment / mass;
    auto parallelAxis = [&](double m, const Eigen::Vector3d& r) -> Eigen::Matrix3d {
        return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    };
    Eigen::Matrix3d inertia = body.inertia + parallelAxis(body.mass, body.centre - centre);
    for (auto n : nodes) {
        const Eigen::Vector3d r = mesh_.nodes[n] - centre;
        inertia += parallelAxis(mass_[n], r);
        tied.offsets.push_back(r);
        bodyOfNode_[n] = std::int32_t(bodies_.size());
    }
    tied.mass = mass;
    tied.inertia = inertia;
    bodies_.push_back(std::move(tied));
    RigidBodyState s;
    s.centre = centre;
    state_.rigidBodies.push_back(s);
    return bodies_.size() - 1;
}

void ExplicitSolver::addPointLoad(std::span<const std::int32_t> nodes, const Eigen::Vector3d& forcePerNode, TimeFunction factor)
{
    NodalLoad load;
    load.nodes.assign(nodes.begin(), nodes.end());
    load.forces.assign(nodes.size(), forcePerNode);
    load.factor = std::move(factor);
    loads_.push_back(std::move(load));
}

void ExplicitSolver::addGravity(const Eigen::Vector3d& g, double physicalDensity)
{
    if (!(physicalDensity > 0)) throw std::invalid_argument("addGravity: the physical density must be positive");
    std::vector<double> weightMass(mesh_.nodes.size(), 0.0);
    for (std::size_t e = 0; e < mesh_.hexes.size(); ++e) {
        const Eigen::Matrix<double, 1, 8> m = lumpedMasses(gatherNodes(mesh_.nodes, mesh_.hexes[e]), physicalDensity);
        for (int a = 0; a < 8; ++a) weightMass[mesh_.hexes[e][a]] += m(a);
    }
    // A rigid body's weight acts at its centre; shared equally by its tied nodes it has the same
    // resultant, and the same moment while the board's face stays symmetric about its centre.
    for (const auto& body : bodies_)
        for (auto n : body.nodes) weightMass[n] += body.properties.mass / static_cast<double>(body.nodes.size());
    NodalLoad load;
    for (std::size_t n = 0; n < weightMass.size(); ++n) {
        if (weightMass[n] == 0.0) continue;
        load.nodes.push_back(static_cast<std::int32_t>(n));
        load.forces.push_back(weightMass[n] * g);
    }
    loads_.push_back(std::move(load));
}

void ExplicitSolver::addSurfaceTraction(const std::string& faceGroup, const Eigen::Vector3d& traction, TimeFunction factor)
{
    const auto it = mesh_.faceGroups.find(faceGroup);
    if (it == mesh_.faceGroups.end()) throw std::invalid_argument("addSurfaceTraction: no face group '" + faceGroup + "'");
    // Consistent nodal forces of a bilinear quad: integral of N_a over the reference face (2x2 Gauss).
    std::map<std::int32_t, Eigen::Vector3d> forces;
    const double g = 1.0 / std::sqrt(3.0);
    for (const auto& quad : it->second.faces) {
        std::array<Eigen::Vector3d, 4> p;
        for (int a = 0; a < 4; ++a) p[a] = mesh_.nodes[quad[a]];
        for (double s : {-g, g})
            for (double t : {-g, g}) {
                const std::array<double, 4> N{(1 - s) * (1 - t) / 4, (1 + s) * (1 - t) / 4, (1 + s) * (1 + t) / 4, (1 - s) * (1 + t) / 4};
                const Eigen::Vector3d dS = ((1 - t) * (p[1] - p[0]) + (1 + t) * (p[2] - p[3])) / 4;
                const Eigen::Vector3d dT = ((1 - s) * (p[3] - p[0]) + (1 + s) * (p[2] - p[1])) / 4;
                const double area = dS.cross(dT).norm();
                for (int a = 0; a < 4; ++a) {
                    auto [pos, inserted] = forces.try_emplace(quad[a], Eigen::Vector3d::Zero());
                    pos->second += N[a] * area * traction;
                }
            }
    }
    NodalLoad load;
    for (const auto& [n, f] : forces) {
        load.nodes.push_back(n);
        load.forces.push_back(f);
    }
    load.factor = std::move(factor);
    loads_.push_back(std::move(load));
}

void ExplicitSolver::addFollowerPressure(const std::string& faceGroup, TimeFunction pressure)
{
    const auto it = mesh_.faceGroups.find(faceGroup);
    if (it == mesh_.faceGroups.end()) throw std::invalid_argument("addFollowerPressure: no face group '" + faceGroup + "'");
    pressures_.push_back({it->second.faces, std::move(pressure)});
}

void ExplicitSolver::addEigenstrain(std::span<const std::int32_t> elements, const EigenstrainHistory& history)
{
    if (!history.shape) throw std::invalid_argument("addEigenstrain: no ramp shape");
    if (!(history.duration > 0)) throw std::invalid_argument("addEigenstrain: duration must be positive");
    eigenstrainHistories_.push_back(history);
    for (auto e : elements) eigenstrainOfElement_.at(e) = std::int32_t(eigenstrainHistories_.size() - 1);
}

// ---------------------------------------------------------------- forces

template <class MaterialModel>
void ExplicitSolver::elementLoop(const MaterialModel& material, const NodalVectors& x, const NodalVectors& v,
                                 std::vector<Eigen::Quaterniond>& rotation, NodalVectors& force, ElementResults* results) const
{
    const int threads = threadCount();
    const bool onePoint = options_.formulation == Formulation::onePointHourglass;
    const bool useFBar = options_.formulation == Formulation::fBar;
    const HourglassType hourglassType = options_.hourglass.type;
    const int rotationIterations = options_.rotationIterations;
    for (const auto& colour : colours_) {
        const std::int64_t count = std::int64_t(colour.size());
        // Small colours run serially: a parallel region costs more than a few hundred elements.
#pragma omp parallel for schedule(static) num_threads(threads) if (count >= kParallelThreshold)
        for (std::int64_t k = 0; k < count; ++k) {
            const std::int32_t e = colour[k];
            const mesh::Hex& hex = mesh_.hexes[e];
            const Matrix38 xe = gather(x, hex);
            const double eps = elementEigenstrain_[e];
            ElementResponse r;
            if (onePoint) {
                const Matrix38 ve = hourglassType == HourglassType::viscous ? gather(v, hex) : Matrix38::Zero().eval();
                r = evaluateOnePoint(onePoint_[e], material, xe, ve, eps, hourglassType, rotation[e], rotationIterations);
            } else {
                r = evaluateFull(full_[e], material, xe, eps, useFBar);
            }
            scatterAdd(force, hex, r.force);
            if (results) {
                results->strainEnergy[e] = r.strainEnergy;
                results->hourglassEnergy[e] = r.hourglassEnergy;
                results->hourglassPower[e] = r.hourglassPower;
                results->eigenstrainSensitivity[e] = r.eigenstrainSensitivity;
                results->minJacobian[e] = r.minJacobian;
            }
        }
    }
}

void ExplicitSolver::computeInternalForces(const NodalVectors& x, const NodalVectors& v, std::vector<Eigen::Quaterniond>& rotation,
                                           NodalVectors& force, ElementResults* results) const
{
    force.setZero();
    std::visit([&](const auto& material) { elementLoop(material, x, v, rotation, force, results); }, material_);
}

void ExplicitSolver::assembleExternalForces(double time)
{
    externalForce_.x = nextStepLoads_.x;
    externalForce_.y = nextStepLoads_.y;
    externalForce_.z = nextStepLoads_.z;
    for (const auto& load : loads_) {
        const double factor = load.factor ? load.factor(time) : 1.0;
        for (std::size_t k = 0; k < load.nodes.size(); ++k) externalForce_.add(load.nodes[k], factor * load.forces[k]);
    }
    const NodalVectors& x = state_.position;
    for (const auto& pressure : pressures_) {
        const double p = pressure.pressure(time);
        if (p == 0.0) continue;
        for (const auto& q : pressure.faces) {
            // Area vector of the current bilinear quad; an equal quarter to each node.
            const Eigen::Vector3d d1 = x[q[2]] - x[q[0]];
            const Eigen::Vector3d d2 = x[q[3]] - x[q[1]];
            const Eigen::Vector3d nodal = -p * 0.125 * d1.cross(d2);
            for (auto n : q) externalForce_.add(n, nodal);
        }
    }
}

} // namespace softgrain::fem
