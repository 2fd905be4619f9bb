#pragma once
// Everything the coupled solver reads from a case, as plain values: system/controlDict and
// constant/{materialProperties, contactProperties, actuationProperties}. Reading checks every
// value and every keyword (a typo is an error naming file:line and the nearest valid keyword).
//
// The quasi-static knobs are all here and all reported in the log: load-time scaling
// (actuationTime), membrane mass scaling, particle density and stiffness scaling, damping.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "core/Messages.hpp"
#include "coupling/ObjectInput.hpp"
#include "dem/ContactModel.hpp"
#include "dem/Material.hpp"
#include "dem/Vec3.hpp"
#include "fem/ExplicitSolver.hpp"

namespace softgrain::coupling {

// The membrane's contact modulus as the particles' wall, in multiples of its own small-strain
// modulus, unless materialProperties membrane/contact gives one (readMembrane).
inline constexpr double kContactModulusFactor = 100;

struct MembraneSettings {
    fem::Material material;
    double density = 950;
    fem::Formulation formulation = fem::Formulation::onePointHourglass;
    fem::HourglassControl hourglass;
    double contactYoungsModulus = 0;  // the membrane as a DEM wall (Hertz with R -> infinity)
    double contactPoissonRatio = 0;
};

struct EndBoardSettings {
    double density = 7800;
    double thickness = 0.002;         // the board covers the tip face, this thick
};

struct TimeStepSettings {
    bool automatic = true;
    double demSafetyFactor = 0.2;     // of the Rayleigh step
    double femSafetyFactor = 0.9;     // of the critical step estimate
    int subCycles = 10;               // DEM steps per FEM step (the paper's 10); 1 = synchronous
    bool autoSubCycles = false;       // subCycles auto: as many as keep the DEM step at demSafetyFactor
    double fixedDemStep = 0;          // when not automatic
};

struct QuasiStaticSettings {
    double membraneMassScaling = 1.0;        // multiplies the membrane density (>= 1)
    // Selective mass scaling (fem/SelectiveMass.hpp): the membrane's stable step raised to this
    // multiple of its smallest element's by mass on the elements' deformation modes only; 1: off.
    double selectiveMassScaling = 1.0;
    std::string selectiveMassMethod = "reciprocal";   // reciprocal | consistent (fem::SolverOptions)
    int reciprocalSmoothingPasses = 4;
    std::string selectiveMassBesideConstraints = "lumped";   // lumped | scaled | boardMotion (fem::SolverOptions::reciprocalMeans)
    double particleDensityScaling = 1.0;     // multiplies the particle densities
    double particleStiffnessScaling = 1.0;   // multiplies the particle Young's moduli (<= 1)
    double membraneDamping = 0.0;            // mass-proportional, 1/s
    double particleDamping = 0.0;            // global viscous drag on particle velocities, 1/s
    bool kineticDamping = false;             // membrane dynamic relaxation (stop at kinetic-energy peaks)
    bool adaptiveDamping = false;            // membrane damping + 2 omega of its current mode (Underwood)
};

struct FailureLimits {
    double maxOverlapFraction = 0.5;   // largest overlap / radius before the run stops
    // The membrane's energy balance error, relative to its energy scale, that stops the run
    // (fem SolverOptions::energyBalanceTolerance).
    double energyBalanceTolerance = 0.05;
    // The membrane's stable step falling below this fraction of its value at the start: an element
    // is collapsing (e.g. St Venant-Kirchhoff beyond its compression limit) and the run would
    // crawl on at ever smaller steps. (Energy growth of the membrane is caught by its own energy
    // balance check, fem InstabilityError.)
    double minTimeStepFraction = 1e-3;
    // An element compressed below this fraction of its stress-free volume (det Fe, fem
    // smallestStressFreeVolumeRatio): the membrane is collapsing. Checked every cycle, because a
    // collapse runs from a thinning cell to an inverted one within a few cycles; and needed beside
    // the step, because the stable step of a thinning cell falls only as the square root of its
    // thickness (its mass stays). A membrane that carries its load stays near 1 (0.88 and above in
    // the default case).
    double minVolumeFraction = 0.05;
    // Hourglass modes of the one-point membrane element holding more than this fraction of its
    // strain energy, measured at physical stabilisation (fem physicalHourglassEnergy): the
    // zero-energy modes have grown (control off or too weak). 1 switches the check off. With
    // physical control a point load on a two-element-thick plate gives 0.57, control off 0.99
    // (tests/coupling/StabilityDetectionTest.cpp).
    double maxHourglassFraction = 0.9;
    // Kinetic over stored energy above this once the actuation is complete: not quasi-static
    // (too much mass scaling, too short a load time). 0: not checked (the default: dynamic runs
    // are legitimate; the stability map and quasi-static studies switch it on).
    double maxKineticToInternal = 0;
    // The membrane touching itself: two parts of its boundary surface that were at least three
    // element sizes apart in the mesh coming closer than this fraction of the element size, or
    // passing through each other (fem SurfaceSelfContact). Self-contact is not modelled (a
    // curling finger or a folding wrinkle would pass through itself silently), so the run stops.
    // 0: only a crossing stops it.
    double minSelfContactGapFraction = 0.1;
};

// Equilibrium by force residual: the membrane's out-of-balance force over its loads and
// reactions (fem relativeOutOfBalance) and the particles' net force over their contact forces
// (dem forceBalance), both below tolerance. A small kinetic energy is not enough: a heavily damped
// finger creeps with little of it.
struct EquilibriumSettings {
    // On the default finger (its 14 MPa wall contact) the membrane's falls smoothly through the
    // hold: 6e-4 at endTime with the tip angle 2.9 deg short of its final value, 1.2e-4 0.6 deg
    // short, 4.4e-5 0.12 deg short, 2.5e-5 0.005 deg short. 5e-5 ends that hold near 0.28 s.
    double tolerance = 5e-5;
    // Hold the final load past endTime until both residuals are below tolerance, for at most
    // maxHoldTime (s) more.
    bool hold = false;
    double maxHoldTime = 0;
};

struct ControlSettings {
    double endTime = 0.1;
    double writeInterval = 0.05;
    double progressInterval = 5.0;     // wall-clock seconds between progress lines
    bool deterministic = true;
    dem::Vec3 gravity{};
    TimeStepSettings timeStep;
    QuasiStaticSettings quasiStatic;
    FailureLimits limits;
    EquilibriumSettings equilibrium;
};

enum class ActuationMode { shrinkage, expansion, pneumatic, vacuum };

// The actuation modes by name, one table for the dictionary's choices and the log's names.
struct ActuationModeEntry {
    std::string_view name;
    ActuationMode mode;
};
inline constexpr std::array<ActuationModeEntry, 4> kActuationModes{{
    {"shrinkage", ActuationMode::shrinkage},
    {"expansion", ActuationMode::expansion},
    {"pneumatic", ActuationMode::pneumatic},
    {"vacuum", ActuationMode::vacuum},
}};

// An external load on the end board after actuation: the second stage of the bending stiffness
// probe (the paper's N', Eq. 6), ramped from startTime over rampTime and then held.
struct TipLoad {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, total
    double startTime = 0;
    double rampTime = 0;
};

struct ActuationSettings {
    ActuationMode mode = ActuationMode::shrinkage;
    std::string modeName = "shrinkage";
    std::string law = "linear";        // ramp over normalised time tau = t / actuationTime
    double actuationTime = 0.1;        // load-time scaling: the paper's 10 s in this many seconds
    double finalStrain = -0.3;         // shrinkage: gamma (T1 - T0); expansion: alpha (T1 - T0)
    double pressure = 0;               // pneumatic (> 0 inflates) and vacuum (< 0), Pa
    int chamber = 1;                   // expansion, pneumatic, vacuum
    double gamma = 0, temperatureRise = 0;   // as given, for the log
    std::optional<TipLoad> tipLoad;
};

// Which face groups do what. The finger's defaults; validation scenes (a plate, a closed box)
// name their own.
struct BoundarySettings {
    std::string fixedGroup = "fixed";                         // empty: nothing fixed
    std::string endBoardGroup = "tip";                        // empty: no end board
    std::vector<std::string> contactGroups{"chamber1", "chamber2"};   // the particles' walls (those present)
};

struct CaseSettings {
    ControlSettings control;
    core::Dictionary controlDict;   // system/controlDict as read: the run's start (startFrom, startTime) and where its entries are
    core::Messages messages = core::Messages::standard();   // where the solver's set-up lines go
    BoundarySettings boundary;
    MembraneSettings membrane;
    EndBoardSettings endBoard;
    dem::MaterialTable particleMaterials;   // in the order of constant/materialProperties
    dem::ContactModelSelection contactSelection;
    dem::ContactModel contact;
    ActuationSettings actuation;
    // constant/objectProperties, when the case has one: the object a gripper grasps.
    std::optional<ObjectSettings> object;
};

// Prints what it selects ("Selecting ...") to messages, which the settings keep for the solver.
CaseSettings readCaseSettings(const core::Case& theCase, const core::Messages& messages = core::Messages::standard());

std::string toString(ActuationMode mode);

} // namespace softgrain::coupling
