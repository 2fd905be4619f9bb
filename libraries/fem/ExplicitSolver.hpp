#pragma once
// Total-Lagrangian explicit dynamics of the membrane: lumped mass, central differences, element
// forces from the selected formulation and material, boundary conditions, rigid bodies, loads,
// eigenstrain, damping, energy account. The coupled DEM-FEM solver drives it step by step:
//
//   ExplicitSolver fem(mesh, material, options);
//   fem.fixNodes(mesh.nodesOf("fixed"));
//   fem.tieRigidBody(mesh.nodesOf("tip"), RigidBodyProperties::box(7800, size, centre));
//   fem.addEigenstrain(membraneElements, paperShrinkage(1.0));
//   for (...) { add particle reactions into fem.nextStepLoads(); fem.step(dt); read fem.positions(); }
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fem/ElementKernels.hpp"
#include "fem/Eigenstrain.hpp"
#include "fem/EnergyAccount.hpp"
#include "fem/Errors.hpp"
#include "fem/Formulation.hpp"
#include "fem/Material.hpp"
#include "fem/NodalVectors.hpp"
#include "fem/ReciprocalMass.hpp"
#include "fem/SelectiveMass.hpp"
#include "fem/RigidBody.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

using TimeFunction = std::function<double(double time)>;

struct SolverOptions {
    Formulation formulation = Formulation::onePointHourglass;
    HourglassControl hourglass{};
    double density = 1000.0;                 // kg/m^3
    double timeStepSafetyFactor = 0.9;       // stableTimeStep() = factor * critical estimate
    double massScalingTargetStep = 0.0;      // > 0: add mass to elements whose critical step is below it
    // > 1: selective mass scaling to this multiple of the smallest element's stable step, the
    // elements' rough modes slowed, their translation and the structure's smooth modes kept. 1: off.
    //   reciprocal: an inverse mass written down directly (ReciprocalMass.hpp), beta = factor^2 - 1,
    //               reciprocalSmoothingPasses products per step, no solve;
    //   consistent: Olovsson's mass matrix (SelectiveMass.hpp), beta_e = (factor * smallest / own)^2 - 1,
    //               a conjugate-gradient solve per step.
    double selectiveMassScaling = 1.0;
    enum class SelectiveMassMethod { reciprocal, consistent } selectiveMassMethod = SelectiveMassMethod::reciprocal;
    int reciprocalSmoothingPasses = 4;
    // The reciprocal mass's element means beside held and rigid-body-tied nodes (ReciprocalMass::Means).
    //   overFreeMass: over the element's free mass, so that the free nodes beside them translate
    //     with their lumped mass (a rigid translation with a tied body is exact); a thinned cell
    //     between a free layer and a clamp or a rigid board then sets the step.
    //   overWholeElement: over the whole element's mass, the held and tied nodes counting as still,
    //     so that the free nodes' motion against them is slowed as the element deformation it is.
    //     Its cost: the free nodes within the smoothing passes' reach of a tied body carry more than
    //     their lumped mass when they move with it.
    //   withBoardMotion: as overWholeElement, the tied nodes moving with their body, whose six
    //     motions are degrees of freedom of the mass: its accelerations and momenta then come from
    //     the reciprocal mass, and a translation with it is exact again.
    ReciprocalMass::Means reciprocalMeans = ReciprocalMass::Means::overFreeMass;
    double massDamping = 0.0;                // alpha [1/s]: damping force -alpha m v
    bool kineticDamping = false;             // dynamic relaxation: zero velocities at kinetic-energy peaks
    // Dynamic relaxation by adaptive critical damping (Underwood 1983): mass damping 2 omega with
    // omega^2 the Rayleigh quotient of the last displacement increment; added to massDamping.
    bool adaptiveDamping = false;
    double energyBalanceTolerance = 0.05;    // relative balance error that stops the run
    double energyCheckFloor = 0.0;           // energies below this (J) are not checked; 0: automatic
    int threads = 0;                         // 0: OpenMP's default
    int rotationIterations = 2;              // per step, co-rotational hourglass frame
};

// Everything that evolves, for restart.
struct SolverState {
    double time = 0, previousStep = 0;
    std::int64_t stepCount = 0;
    NodalVectors position, velocity, previousExternalForce, previousInternalForce, previousDampingForce;
    double adaptiveDamping = 0;   // current coefficient of adaptive dynamic relaxation, 1/s
    std::vector<Eigen::Quaterniond> elementRotation;
    std::vector<double> eigenstrainSensitivity, previousEigenstrain;   // per element, at t_(n-1)
    std::vector<RigidBodyState> rigidBodies;
    EnergyAccount energy;
    double previousKinetic = 0;
    double pendingDissipation = 0;   // kinetic damping: stopped at t_n, booked at t_(n+1)
    // Selective mass scaling: the momenta M v_(n-1/2) of the scaled mass (empty: none yet, or no
    // scaling), and for the consistent mass the accelerations M^-1 f of the last step, the first
    // guess of the next step's solve. With the bodies' motions in the reciprocal mass
    // (withBoardMotion) a body's momenta, linear and angular, are the momentum entries of its first
    // and second tied node, which have none of their own (bodyMomentumNodes).
    NodalVectors momentum, acceleration;
    // criticalTimeStep()'s last power-iteration limit and the element estimate it was made with
    // (0: none yet), and a fingerprint of the model it was made for (masses, constraints, ties,
    // material, formulation). Part of the state so that a restarted run takes the uninterrupted
    // run's steps; a restart whose model differs calibrates again.
    double calibratedCriticalStep = 0, calibrationElementEstimate = 0;
    std::uint64_t calibrationModel = 0;
};

class ExplicitSolver {
public:
    ExplicitSolver(const mesh::HexMesh& mesh, const Material& material, const SolverOptions& options);

    // --- boundary conditions and loads (set up before the first step) ---
    // Fix the chosen components of a node set (default: all three).
    void fixNodes(std::span<const std::int32_t> nodes, std::array<bool, 3> components = {true, true, true});
    // Prescribe displacement u_component(t) of a node set from the reference position.
    void prescribeDisplacement(std::span<const std::int32_t> nodes, int component, TimeFunction displacement);
    // Tie a node set to a rigid body; its own mass and inertia are added to the nodes' lumped mass.
    // Returns the body's index.
    std::size_t tieRigidBody(std::span<const std::int32_t> nodes, const RigidBodyProperties& body);
    // Dead force on each node of a set, times factor(t) (1 if empty).
    void addPointLoad(std::span<const std::int32_t> nodes, const Eigen::Vector3d& forcePerNode, TimeFunction factor = {});
    // Weight of the membrane and of the rigid bodies tied so far (tie them first): a dead load of
    // the lumped mass of `physicalDensity` times g on every node. The physical density, not the
    // mass-scaled one: mass scaling buys a larger step by adding inertia, never weight.
    void addGravity(const Eigen::Vector3d& g, double physicalDensity);
    // Dead traction (force per reference area) on a face group, times factor(t).
    void addSurfaceTraction(const std::string& faceGroup, const Eigen::Vector3d& traction, TimeFunction factor = {});
    // Follower pressure p(t) on a face group, acting on the current area against the face normal
    // (the normal points out of the material, into the chamber: p > 0 inflates the chamber).
    void addFollowerPressure(const std::string& faceGroup, TimeFunction pressure);
    // Isotropic eigenstrain history on an element set (an element takes the last one given).
    void addEigenstrain(std::span<const std::int32_t> elements, const EigenstrainHistory& history);

    // --- the step ---
    // Loads a caller adds for the next step only (the coupling: the particles' mean contact
    // reactions over its DEM sub-steps); step() adds its own loads and pressures to them, then
    // clears them.
    NodalVectors& nextStepLoads() { return nextStepLoads_; }
    // Advance from t_n to t_n + dt. Throws InvertedElementError or InstabilityError.
    void step(double dt);

    // --- state ---
    const NodalVectors& positions() const { return state_.position; }
    // Velocities at the last half step t_n - dt/2 (central differences).
    const NodalVectors& velocities() const { return state_.velocity; }
    // Internal (resisting) nodal forces at the last step's start configuration.
    const NodalVectors& internalForces() const { return internalForce_; }
    const mesh::NodeCoordinates& referencePositions() const { return mesh_.nodes; }
    const mesh::HexMesh& mesh() const { return mesh_; }
    double time() const { return state_.time; }
    std::int64_t stepCount() const { return state_.stepCount; }
    // Energy account at the start of the last step (t_n).
    const EnergyAccount& energy() const { return state_.energy; }
    // Norm of the out-of-balance force (external - internal) over the free components at t_n, and
    // of the external force there: their ratio is the convergence measure of a quasi-static run.
    double outOfBalanceForce() const { return outOfBalance_; }
    double externalForceNorm() const { return externalNorm_; }
    double reactionForceNorm() const { return reactionNorm_; }   // of the prescribed components
    // The equilibrium measure of a quasi-static run: the out-of-balance force over the forces the
    // membrane carries (the external loads and the reactions of its prescribed components), as a
    // mean over the steps since the mark before the last markResidualWindow() (one to two
    // intervals between marks). Why a mean: the instantaneous out-of-balance force of an explicit
    // run is dominated by vibrations near the step limit, which carry force m omega^2 x with
    // almost no energy; a creep, alpha M v, persists in the mean. Over the free nodes it is the
    // momentum balance M (dv + alpha dx) / dt of the window (the mass damping alpha of now; the
    // end board's nodes are left out): with the lumped mass no per-step work; with selective mass
    // scaling, whose M is not diagonal, M dv is the change of the momenta the step carries and
    // M dx the change of their running sum times dt (three multiply-adds per node and step, where M dx
    // by a solve of H cost some 40 mass products at every progress line: on the 448 mm finger
    // more than the steps themselves). Falls back to the instantaneous value before any step of
    // the window; 0 when nothing loads the membrane.
    void markResidualWindow();
    double relativeOutOfBalance() const;
    const RigidBodyState& rigidBody(std::size_t index) const { return state_.rigidBodies.at(index); }
    std::span<const double> nodalMasses() const { return mass_; }
    // t_n - t_(n-1): the last step taken (0 before the first).
    double previousStep() const { return state_.previousStep; }
    // The mass a point force on each node moves: the lumped mass, or with selective mass scaling
    // a lower bound on 1 / (M^-1)_ii (SelectiveMass::pointLoadMass), what a contact sees.
    std::span<const double> pointLoadMasses() const;
    // The selectively scaled mass (consistent or reciprocal), or null without it or with the other
    // method. Built from the constraints and ties at its first use (after the set-up; each of them
    // resets it).
    const SelectiveMass* selectiveMass() const;
    const ReciprocalMass* reciprocalMass() const;
    bool massIsScaled() const { return !selectiveBeta_.empty(); }
    // M v with the scaled mass (a product, or for the reciprocal mass a solve); the lumped m v without.
    // With the bodies' motions in the reciprocal mass the bodies move at their state's velocities,
    // and their momenta come back in the entries of their first two tied nodes.
    void momentumOf(const NodalVectors& velocity, NodalVectors& momentum) const;
    // Mean conjugate-gradient iterations per step of the consistent mass's solve (0 otherwise).
    double meanMassSolveIterations() const { return massSolves_ ? double(massSolveIterations_) / double(massSolves_) : 0.0; }
    double addedMass() const { return addedMass_; }   // by mass scaling, kg
    double totalMass() const;

    // Per-element estimate min_e L_e / c_d on the current configuration, L_e = V / A_max and c_d the
    // dilatational wave speed of the (mass-scaled) element at its current density (its mass over
    // its current volume). Cheap, but not a bound: on a test beam
    // the exact limit is 5% below it at nu = 0.3 and 17% below at nu = 0.49 (docs/validation-fem.md).
    double elementTimeStepEstimate() const;
    // The element whose volume has shrunk most against its volume in the mesh (negative once it
    // has inverted), and where it is: what a collapse or inversion message points at.
    struct ElementHealth {
        std::size_t element = 0;
        double volumeRatio = 1.0;
        Eigen::Vector3d meshCentre = Eigen::Vector3d::Zero(); // where it is in the mesh
        std::array<Eigen::Vector3d, 8> nodes{};               // where its nodes are now
    };
    ElementHealth mostCompressedElement() const;
    // The smallest det Fe = det F / (1 + eps)^3 over the elements at the last step: the volume an
    // element has left against its stress-free (eigenstrain-shrunk) volume, read from the step's
    // own element results (no extra pass). A membrane that carries its load keeps it near 1 (0.88
    // to 1.18 in the default case at eps = -0.3); one that collapses drives it towards 0.
    double smallestStressFreeVolumeRatio() const;
    // The exact limit 2/omega_max of the linearised system at the current configuration, by power
    // iteration on M^-1 K (each iteration two force evaluations; converges from above, within 1%
    // in 30 iterations on the test meshes).
    double criticalTimeStepByPowerIteration(int iterations = 50) const;
    // The estimated critical step: the power-iteration limit, computed at the first call after the
    // boundary conditions are set and again whenever the per-element estimate has moved by more than
    // a tenth since, scaled by how that estimate has changed in between, so that it follows the
    // deformation at the cost of one element sweep per call and a power iteration per 10 % change.
    double criticalTimeStep() const;
    double stableTimeStep() const { return options_.timeStepSafetyFactor * criticalTimeStep(); }
    // How many times criticalTimeStep() has calibrated in this solver (each a power iteration of
    // 50 iterations of two force evaluations): the cost of following the deformation.
    int calibrationCount() const { return calibrationCount_; }

    // The energy the one-point element's hourglass modes would store under the physical
    // stabilisation (stiffness, coefficient 1), whatever control the run uses: with physical
    // control it is the stored hourglass energy; with weak or no control it measures how far the
    // zero-energy modes have grown unresisted. 0 for the 2x2x2 formulations. At t_n, the
    // configuration of energy() (the last force evaluation), not at the positions of t_(n+1)
    // that a step leaves. One element sweep (none with physical control).
    double physicalHourglassEnergy() const;

    SolverState saveState() const;
    // Also restores the eigenstrain of the last force evaluation (which the power iteration
    // linearises at) and the critical-step calibration if it was made for this model (the same
    // masses, constraints, ties, material and formulation; modelFingerprint()); otherwise, or for
    // a state without one (0), the step is calibrated again at the first criticalTimeStep().
    void restoreState(const SolverState& state);
    std::uint64_t modelFingerprint() const;

    const SolverOptions& options() const { return options_; }
    double currentDampingCoefficient() const { return dampingCoefficient(); }

private:
    struct Constraint {
        std::int32_t node;
        int component;
        const TimeFunction* displacement;   // null: fixed
    };
    struct TiedBody {
        RigidBodyProperties properties;
        std::vector<std::int32_t> nodes;
        std::vector<Eigen::Vector3d> offsets;   // node - centre at tie time, body axes
        double mass;
        Eigen::Matrix3d inertia;                // body axes, nodes' lumped masses included
    };
    struct NodalLoad {
        std::vector<std::int32_t> nodes;
        std::vector<Eigen::Vector3d> forces;
        TimeFunction factor;
    };
    struct Pressure {
        std::vector<mesh::Quad> faces;
        TimeFunction pressure;
    };

    // Per-element results of one force evaluation, for the energy account and the health check.
    struct ElementResults {
        std::vector<double> strainEnergy, hourglassEnergy, hourglassPower, eigenstrainSensitivity, minJacobian;
        void resize(std::size_t n);
    };
    void computeInternalForces(const NodalVectors& x, const NodalVectors& v, std::vector<Eigen::Quaterniond>& rotation,
                               NodalVectors& force, ElementResults* results) const;
    template <class MaterialModel>
    void elementLoop(const MaterialModel& material, const NodalVectors& x, const NodalVectors& v,
                     std::vector<Eigen::Quaterniond>& rotation, NodalVectors& force, ElementResults* results) const;
    void assembleExternalForces(double time);
    void setElementEigenstrain(double time);   // each element's eigenstrain from its history
    // The stages of step() (ExplicitSolverStep.cpp), in their order.
    struct StepTimes {
        double dt = 0, dtAverage = 0, dtPrevious = 0;   // t_(n+1) - t_n, (t_(n+1) - t_(n-1)) / 2, t_n - t_(n-1)
        bool first = false;
    };
    struct NodeSums;   // the velocity update's sums over the nodes
    // Velocities of the prescribed components (returned, set after the update); their reactions
    // replace those components' external forces.
    std::vector<double> prescribeComponents(const StepTimes& times, double alpha);
    // Selective mass scaling: the accelerations M^-1 (fext - fint) of the free nodes.
    void scaledMassAccelerations(int threads);
    // v_(n+1/2) (and M v_(n+1/2)) of the free nodes, the damping forces, and the sums.
    NodeSums advanceVelocities(const StepTimes& times, double alpha, int threads);
    // Adaptive dynamic relaxation: critical damping of the mode the structure now moves in.
    void adaptDamping(double stiffnessQuotient, double massQuotient, double dt);
    double halfStepKineticEnergy(int threads) const;   // of the free nodes, 1/2 v_(n+1/2) M v_(n+1/2)
    void stopFreeMotion(const std::vector<RigidBodyState>& bodiesAtStart);   // kinetic damping's stop
    void advancePositions(double dt, int threads);   // x_(n+1), the rigid bodies' nodes with them
    void bookEnergy(const NodeSums& sums, double dissipated, double bodyKineticAtStep, const StepTimes& times, int threads);
    void keepForNextStep(double dt, double kineticHalf);   // the forces and energies the next step starts from
    // Returns the kinetic energy at the half step; kineticAtStep gets it at t_n.
    double advanceRigidBodies(double dtAverage, double dt, bool first, double& kineticAtStep);
    double bodyKineticStoppable(const std::vector<RigidBodyState>& atStart) const;
    void checkElements(double dt) const;
    void checkEnergy(double dt) const;
    int threadCount() const;
    double dampingCoefficient() const;   // mass damping now in force, 1/s

    mesh::HexMesh mesh_;
    Material material_;
    SmallStrainModuli moduli_;
    SolverOptions options_;
    std::vector<std::vector<std::int32_t>> colours_;
    std::vector<OnePointElement> onePoint_;
    std::vector<FullElement> full_;
    std::vector<double> elementDensity_;   // after mass scaling, in the reference configuration
    std::vector<double> referenceVolume_;  // per element, for its current density
    std::vector<double> mass_;             // lumped nodal mass (rigid-body nodes: their share)
    double addedMass_ = 0;
    std::vector<double> selectiveBeta_;                   // per element, when selectively scaled
    std::vector<std::array<double, 8>> elementShare_;     // per element, its lumped nodal masses
    mutable std::optional<SelectiveMass> selectiveMass_;
    mutable std::optional<ReciprocalMass> reciprocalMass_;
    std::vector<std::uint8_t> freeComponents() const;     // per node: bits of the components neither prescribed nor tied
    NodalVectors residualForce_;                          // per-step scratch of the scaled mass
    NodalVectors generalizedAcceleration_;                // with the bodies in the reciprocal mass: H f, the nodes' and the bodies'
    bool bodiesInReciprocalMass() const;                  // withBoardMotion, with rigid bodies tied
    std::vector<Eigen::Matrix3d> bodyRotations() const;
    std::array<std::int32_t, 2> bodyMomentumNodes(std::size_t body) const;   // where a body's momenta are kept
    // A rigid body's generalized force: the force fext - fint on its nodes and its moment about its
    // centre; and w x J w of its lumped inertia J, by which the angular acceleration lags the
    // moment (the angular momentum J w changes by the moment alone).
    std::array<Eigen::Vector3d, 2> bodyLoad(std::size_t body) const;
    Eigen::Vector3d gyroscopicMoment(std::size_t body) const;
    std::int64_t massSolveIterations_ = 0, massSolves_ = 0;

    std::vector<Constraint> constraints_;
    std::vector<std::unique_ptr<TimeFunction>> displacementLaws_;
    std::vector<std::uint8_t> constrained_;   // per node, bit c set: component c is prescribed
    std::vector<std::int32_t> bodyOfNode_;     // -1: free
    std::vector<TiedBody> bodies_;
    std::vector<NodalLoad> loads_;
    std::vector<Pressure> pressures_;
    std::vector<EigenstrainHistory> eigenstrainHistories_;
    std::vector<std::int32_t> eigenstrainOfElement_;   // -1: none
    std::vector<double> elementEigenstrain_;

    SolverState state_;
    NodalVectors internalForce_, nextStepLoads_, externalForce_, dampingForce_;
    double bodyDissipation_ = 0, bodyOutOfBalance_ = 0, bodyExternal_ = 0, bodyStiffnessQuotient_ = 0, bodyMassQuotient_ = 0;   // per-step scratch of advanceRigidBodies
    ElementResults results_;
    double energyFloor_ = 0;
    double outOfBalance_ = 0, externalNorm_ = 0, reactionNorm_ = 0, kineticGrowth_ = 0;
    // The last two marks: the mean runs from the older one, so that it always spans at least one
    // interval between marks, however soon after a mark it is asked for.
    // With selective mass scaling also the momenta and momentumDisplacement_ at the mark.
    struct ResidualWindow {
        double time = 0;
        NodalVectors position, velocity, momentum, momentumDisplacement;
    } residualWindow_, newerResidualWindow_;
    // With selective mass scaling: sum dt p over the steps since the start or a restore (M x up to
    // a constant), beside the positions; not part of the state (only its changes over a window count).
    NodalVectors momentumDisplacement_;
    ResidualWindow residualWindowHere() const;   // a window marked now
    // Cache of the power-iteration limit and the element estimate it was computed with; reset
    // when boundary conditions change, saved with the state (SolverState).
    mutable double calibratedCriticalStep_ = 0, calibrationElementEstimate_ = 0;
    mutable int calibrationCount_ = 0;
};

} // namespace softgrain::fem
