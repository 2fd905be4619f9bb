#pragma once
// The coupled DEM-FEM solver. One coupling cycle is four plain stages (as in Chrono's DEM-FEA
// co-simulation), and a fifth when the case has an object to grasp:
//   1. the DEM wall takes the membrane's current surface (positions and velocities);
//   2. N DEM sub-steps of the particles against that surface, summing the wall's node reactions;
//   3. the mean reaction goes to the membrane's nodes as external loads;
//   4. the object's contact forces on the membrane's boundary nodes join them (fem::ObjectContact);
//   5. one FEM step of N times the DEM step, and the object's step under the opposite forces.
// Between cycles the actuation (eigenstrain, particle growth, pressure) follows its ramp in time.
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "coupling/CaseSettings.hpp"
#include "coupling/ContactReaction.hpp"
#include "coupling/MembraneWall.hpp"
#include "dem/DemSimulation.hpp"
#include "coupling/ObjectStateFile.hpp"
#include "fem/ExplicitSolver.hpp"
#include "fem/ObjectContact.hpp"
#include "fem/RigidObject.hpp"
#include "fem/SurfaceSelfContact.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::coupling {

// Why a run stopped: what failed, where and when. The solver keeps the last good time directory.
struct SimulationFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The case's fixed time step refused (above the membrane's critical step): a fault of the input
// controlDict timeStep/demTimeStep, which the application names; other failures keep their own
// message.
struct FixedTimeStepRefused : SimulationFailure {
    using SimulationFailure::SimulationFailure;
};

struct TimeSteps {
    double dem = 0, fem = 0;
    int subCycles = 1;
    double rayleigh = 0;       // of the (scaled) particles
    double femCritical = 0;    // estimate, after mass scaling
};

struct Diagnostics {
    double demKinetic = 0, contactElastic = 0;
    double femKinetic = 0, femInternal = 0, femExternalWork = 0, femBalanceError = 0, eigenstrainWork = 0;
    double femStrain = 0;                // the membrane's strain energy, hourglass part excluded
    double femHourglassPhysical = 0;     // its hourglass modes' energy at physical stabilisation
    double hourglassFraction() const
    {
        const double total = femStrain + femHourglassPhysical;
        return total > 0 ? femHourglassPhysical / total : 0.0;
    }
    double largestOverlapFraction = 0;   // overlap / radius, particle pairs and membrane contacts
    std::size_t largestOverlapParticle = 0;
    std::optional<std::size_t> largestOverlapPartner; // the other particle; none: the membrane
    Eigen::Vector3d largestOverlapPoint = Eigen::Vector3d::Zero(); // on the membrane, if there
    // The deepest a particle reaches into the membrane (its wall contact's overlap), m: the
    // membrane's compliance is in its elements; this much more is the contact law's own.
    double largestWallOverlap = 0;
    double largestParticleSpeed = 0;
    // Equilibrium by force residual (EquilibriumSettings): the membrane's out-of-balance force over
    // its loads and reactions, the particles' net force over their contact forces and weight, both
    // as means from the mark before the last markEquilibriumWindow() (fem relativeOutOfBalance,
    // dem forceBalance).
    double membraneResidual = 0, particleResidual = 0;
    bool inEquilibrium(double tolerance) const { return membraneResidual < tolerance && particleResidual < tolerance; }
    std::size_t particleContacts = 0;
    double kineticToInternal() const
    {
        const double stored = femInternal + contactElastic;
        return stored > 0 ? (demKinetic + femKinetic) / stored : 0.0;
    }
};

class CoupledSolver {
public:
    CoupledSolver(const CaseSettings& settings, const mesh::HexMesh& mesh, dem::ParticleData particles);

    // One coupling cycle (stages 1-4) of femStep (0: the current step; shorter ones land a cycle
    // on a write time). Throws SimulationFailure or fem::SimulationError.
    void advanceCycle(double femStep = 0);
    // The membrane's stable step falls as its elements shrink and distort: re-estimate it and
    // shorten both steps when needed (never lengthen them). Returns true when they changed.
    bool updateTimeSteps();
    // Whether the last updateTimeSteps found the particles' wall contacts, not the elements, the
    // tighter limit (DemSimulation::wallContactStepLimit).
    bool stepLimitedByContact() const { return stepLimitedByContact_; }
    // Whether updateTimeSteps is due after this cycle: every 10 cycles (the estimate is a pass
    // over every element), every cycle once the step has fallen below a tenth of its first
    // value, where a collapsing element thins within a few cycles. (The collapse itself is
    // caught by the cells' volume, checkCollapse, after every cycle.)
    bool timeStepCheckDue() const { return cycles() % (steps_.fem < 0.1 * steps_.femCritical ? 1 : 10) == 0; }
    // Restart: the steps in use when the state was written (they may have been shortened).
    void restoreTimeSteps(double demStep, double femStep);

    double time() const { return fem_->time(); }
    std::int64_t cycles() const { return fem_->stepCount(); }
    // DEM steps since the start of this solver (with subCycles auto their count per cycle changes).
    std::int64_t demStepsTaken() const { return demStepsTaken_; }
    const TimeSteps& timeSteps() const { return steps_; }
    Diagnostics diagnostics() const;
    // Marks a window end for the force residuals of diagnostics(), which average from the mark
    // before the last one (the caller marks at regular intervals; the constructor and
    // restoreTimeSteps mark too).
    void markEquilibriumWindow()
    {
        fem_->markResidualWindow();
        dem_->markForceWindow();
    }
    // Throws SimulationFailure naming what failed and what to change: the checks below, in order.
    void checkHealth(const Diagnostics& d) const;
    // A particle position or velocity is NaN or infinite (the DEM step above its stable limit).
    void checkFinite() const;
    // The largest overlap above failure/maxOverlapFraction (contacts too soft, or tunnelling).
    void checkOverlap(const Diagnostics& d) const;
    // A membrane element compressed below failure/minVolumeFraction of its stress-free volume
    // (run by advanceCycle after every FEM step).
    void checkCollapse() const;
    // The membrane's hourglass modes above failure/maxHourglassFraction of its strain energy.
    void checkHourglass(const Diagnostics& d) const;
    // Kinetic over stored energy above failure/maxKineticToInternal after the actuation.
    void checkQuasiStatic(const Diagnostics& d) const;
    // The membrane's boundary surface passing through, or within failure/minSelfContactGapFraction
    // of the element size of, a part of itself that was well apart in the mesh (fem
    // SurfaceSelfContact): self-contact is not modelled. A pass over the boundary faces: on the
    // default finger about a third of one FEM step, run with the health checks (every 200 cycles).
    void checkSelfContact() const;
    // Particles whose centre is not inside its own chamber's deformed cavity.
    std::size_t particlesOutside() const;

    const fem::ExplicitSolver& fem() const { return *fem_; }
    fem::ExplicitSolver& fem() { return *fem_; }
    const dem::DemSimulation& dem() const { return *dem_; }
    dem::DemSimulation& dem() { return *dem_; }
    const mesh::HexMesh& mesh() const { return mesh_; }
    const CaseSettings& settings() const { return settings_; }
    // The end board's rigid-body index, when the case has one (a gripper of several fingers: the
    // first finger's; endBoards() lists them all, one per finger).
    std::optional<std::size_t> endBoard() const { return endBoard_; }
    const std::vector<std::size_t>& endBoards() const { return endBoards_; }
    // The membrane's separate pieces (a gripper's fingers): the part of each node, and how many.
    std::span<const int> nodeParts() const { return nodeParts_; }
    std::size_t partCount() const { return partCount_; }
    // The grasped object (constant/objectProperties), if any, and the contact load of the last
    // cycle (on the object, from the membrane, by finger), evaluated at the cycle's start time
    // objectLoadTime() (NaN before the first cycle of this solver) and the centre it had then.
    const fem::RigidObject* object() const { return object_ ? &*object_ : nullptr; }
    const fem::ObjectLoad& objectLoad() const { return objectLoad_; }
    double objectLoadTime() const { return objectLoadTime_; }
    // Restart: the object's pose, velocities and contact springs (<time>/object.state).
    ObjectState objectState() const;
    void restoreObject(const ObjectState& state);
    // The masses as simulated (particle density scaling applied) over the physical ones.
    double particleDensityScaling() const { return settings_.control.quasiStatic.particleDensityScaling; }

private:
    // The most compressed membrane element and the particle nearest it, for a failure message.
    std::string describeWorstElement() const;
    // Where a node or a face of the self-contact check lies: now, in the mesh, and on which face group.
    std::string describeSurfacePlace(const Eigen::Vector3d& now, const Eigen::Vector3d& inMesh, const std::vector<std::int32_t>& nodes) const;
    void chooseTimeSteps();
    void setUpActuation();

    CaseSettings settings_;
    mesh::HexMesh mesh_;
    std::unique_ptr<fem::ExplicitSolver> fem_;
    std::unique_ptr<dem::DemSimulation> dem_;
    std::unique_ptr<MembraneWall> membraneWall_;
    std::unique_ptr<ContactReaction> contactReaction_;   // the coupling force of the current cycle
    std::unique_ptr<fem::SurfaceSelfContact> selfContact_;
    std::size_t wallIndex_ = 0;
    std::optional<std::size_t> endBoard_;
    std::vector<std::size_t> endBoards_;
    std::vector<int> nodeParts_;
    std::size_t partCount_ = 0;
    std::optional<fem::RigidObject> object_;
    std::unique_ptr<fem::ObjectContact> objectContact_;
    fem::ObjectLoad objectLoad_;
    double objectLoadTime_ = std::numeric_limits<double>::quiet_NaN();
    // The stable step of the object's contact (its stiffest node against the object, at the
    // membrane's safety factor); infinite without an object.
    double objectStepLimit() const;
    void setUpObject();
    TimeSteps steps_;
    std::vector<std::string> chamberGroups_;
    double membraneVolume_ = 0;   // reference volume, for the hourglass check's energy floor
    bool stepLimitedByContact_ = false;
    std::int64_t demStepsTaken_ = 0;
    // subCycles auto: the DEM sub-steps that keep the DEM step at demSafetyFactor in a FEM step.
    int autoSubCycles(double femStep) const;
};

} // namespace softgrain::coupling
