// Where each speed knob of the coupled solver fails, and that the solver says so (the stability
// map, tutorials/stabilityMap, docs/stabilityMap.md). Each failure is provoked on a small scene
// of its own next to a control run with the knob in its safe range, which must not fail: a test
// that passes with the failure switched off would prove nothing.
#include <cmath>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "SoftMembraneSettings.hpp"
#include "coupling/CoupledSolver.hpp"
#include "dem/TimeStep.hpp"
#include "mesh/BoxMesh.hpp"

using namespace softgrain;

namespace {

const dem::MaterialTable kPmma{{"pmma", 1180, 2.91e9, 0.38}};

// A soft (Ecoflex) membrane plate 40 x 40 x 4 mm, its bottom fixed, its top the particles' wall;
// PMMA particles, Hertz with restitution 0.5, no friction, no gravity, no actuation to speak of.
coupling::CaseSettings plateSettings()
{
    auto s = coupledTests::softMembraneSettings();
    s.boundary = {"zmin", "", {"zmax"}};
    return s;
}

mesh::HexMesh plate(int cellsAcross = 10) { return mesh::boxMesh({-0.02, -0.02, 0.0}, {0.04, 0.04, 0.004}, {cellsAcross, cellsAcross, 2}); }

// Runs `cycles` coupling cycles, checking health after each; returns the failure's message, if any.
std::optional<std::string> runChecked(coupling::CoupledSolver& solver, int cycles, const std::function<void()>& afterCycle = {})
{
    try {
        for (int c = 0; c < cycles; ++c) {
            solver.advanceCycle();
            if (afterCycle) afterCycle();
            solver.checkHealth(solver.diagnostics());
        }
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

// The control run must run clean; the provoked one must stop, its message containing each of
// `says` (what failed and which setting to change).
void expectCleanControlAndNamedFailure(const std::optional<std::string>& control, const std::optional<std::string>& failure, const char* what,
                                       std::initializer_list<const char*> says)
{
    EXPECT_FALSE(control) << *control;
    ASSERT_TRUE(failure) << what << ": the run was not stopped";
    std::printf("%s: %s\n", what, failure->c_str());
    for (const char* needle : says) EXPECT_NE(failure->find(needle), std::string::npos) << *failure;
}

// (a) The DEM step. Two chains of five particles, each contact pressed 2% of a radius deep,
// spring apart in free space above the plate. A fixed DEM step above the Rayleigh step is
// refused before the first step, naming the limit (dem::checkTimeStep; the tangent Hertz stiffness of these contacts
// gives 2/omega = 1.5 Rayleigh steps, so the refusal comes first). The control, at 0.8 of the
// Rayleigh step (the largest the contact-time limit, 0.2 of the Hertz contact time at 1 m/s, lets
// through), runs 400 steps without a failure and without energy growth: the particles'
// kinetic plus contact energy stays below the contact energy they started with (restitution
// 0.5 only removes energy).
struct Chains {
    std::optional<std::string> failure;
    double initialEnergy = 0, largestEnergy = 0;
};

Chains pressedChains(double stepOverRayleigh)
{
    auto s = plateSettings();
    s.control.timeStep.automatic = false;
    s.control.timeStep.subCycles = 1;
    s.control.quasiStatic.membraneMassScaling = 1e4;   // keeps the membrane's own step out of the way
    const double r = 0.002;
    s.control.timeStep.fixedDemStep = stepOverRayleigh * dem::rayleighTimeStep(r, kPmma[0]);
    s.control.writeInterval = s.control.timeStep.fixedDemStep;
    dem::ParticleData particles;
    for (double y : {-0.006, 0.006})
        for (int k = 0; k < 5; ++k) particles.addSphere({-0.008 + k * 1.96 * r, y, 0.012}, r, 0, kPmma, 1);
    Chains c;
    try {
        coupling::CoupledSolver solver(s, plate(4), particles);
        const auto energy = [&] { const auto d = solver.diagnostics(); return d.demKinetic + d.contactElastic; };
        c.initialEnergy = energy();
        c.failure = runChecked(solver, 400, [&] { c.largestEnergy = std::max(c.largestEnergy, energy()); });
    } catch (const std::exception& e) {
        c.failure = e.what();
    }
    return c;
}

TEST(StabilityDetection, DemStepAboveTheRayleighStepIsRefused)
{
    const Chains control = pressedChains(0.8);
    EXPECT_FALSE(control.failure) << *control.failure;
    std::printf("DEM step 0.8 x Rayleigh: particle energy at most %.4g of its initial %.4g J\n", control.largestEnergy / control.initialEnergy,
                control.initialEnergy);
    EXPECT_GT(control.initialEnergy, 0.0);
    EXPECT_LE(control.largestEnergy, control.initialEnergy * (1 + 1e-9));
    const Chains refused = pressedChains(2.0);
    ASSERT_TRUE(refused.failure) << "2 Rayleigh steps were not refused";
    std::printf("DEM step 2 x Rayleigh: %s\n", refused.failure->c_str());
    EXPECT_NE(refused.failure->find("refused above 1 of the Rayleigh step"), std::string::npos) << *refused.failure;
}

// (b) The FEM step. A membrane plate (no particles) restored, as from a tampered restart, with a
// FEM step 1.5 times its critical step: the membrane's energy check stops it within 200 steps,
// saying the step is above the stability limit. The control at 0.9 of the critical step runs.
std::optional<std::string> plateAtFemStep(double stepOverCritical, double energyBalanceTolerance = 0.05)
{
    auto s = plateSettings();
    s.control.limits.energyBalanceTolerance = energyBalanceTolerance;
    s.actuation.finalStrain = -0.05;    // something to move: 5% shrinkage over 2 ms
    s.actuation.actuationTime = 2e-3;
    coupling::CoupledSolver solver(s, plate(), dem::ParticleData{});
    const double step = stepOverCritical * solver.timeSteps().femCritical;
    solver.restoreTimeSteps(step / solver.timeSteps().subCycles, step);
    return runChecked(solver, 200);
}

TEST(StabilityDetection, FemStepAboveTheCriticalStepIsDetected)
{
    expectCleanControlAndNamedFailure(plateAtFemStep(0.9), plateAtFemStep(1.5), "FEM step 1.5 x critical", {"above the stability limit"});
}

// failure/energyBalanceTolerance reaches the membrane's check: the same unstable run with a
// tolerance of 0.5 % stops on the balance, quoting it, before the element folds (which at the
// default 5 % comes first, at a balance error of about 1 %).
TEST(StabilityDetection, EnergyBalanceToleranceIsTheCaseSetting)
{
    const auto failure = plateAtFemStep(1.5, 0.005);
    ASSERT_TRUE(failure) << "not stopped at a 0.5 % tolerance";
    EXPECT_NE(failure->find("(tolerance 0.5%)"), std::string::npos) << *failure;
}

// (c) The sub-cycle count. In automatic mode a large N does not lengthen the FEM step past the
// membrane's stable step: the DEM step is shortened instead (N = 100: DEM step = stable / 100).
// In fixed mode N x demTimeStep above the critical step is refused
// (CoupledSolver.FixedStepAboveTheStableLimitIsRefused).
TEST(StabilityDetection, LargeSubCycleCountShortensTheDemStepNotTheFemStep)
{
    auto s = plateSettings();
    s.control.timeStep.subCycles = 100;
    dem::ParticleData particles;
    particles.addSphere({0.0, 0.0, 0.0065}, 0.002, 0, kPmma, 1);
    coupling::CoupledSolver solver(s, plate(), particles);
    const auto& t = solver.timeSteps();
    EXPECT_LE(t.fem, solver.fem().stableTimeStep() * (1 + 1e-12));
    EXPECT_NEAR(t.dem * t.subCycles, t.fem, 1e-15);
    EXPECT_LT(t.dem, s.control.timeStep.demSafetyFactor * t.rayleigh);
}

// (d) Membrane mass scaling. The plate shrinks by 5% over 5 ms, undamped. Unscaled, its
// lowest modes (periods of a few ms) follow the ramp: afterwards the kinetic energy stays below
// 1% of the stored one (measured 0.74% at most). With its mass scaled by 100 the periods are
// 10 times longer and the plate rings after the ramp with up to 46% of the stored energy as
// kinetic energy: with failure/maxKineticToInternal = 0.1 the run stops saying it is not
// quasi-static and naming the mass scaling.
std::optional<std::string> shrinkingPlate(double massScaling)
{
    auto s = plateSettings();
    s.actuation.finalStrain = -0.05;
    s.actuation.actuationTime = 0.005;
    s.control.quasiStatic.membraneMassScaling = massScaling;
    s.control.limits.maxKineticToInternal = 0.1;
    coupling::CoupledSolver solver(s, plate(), dem::ParticleData{});
    return runChecked(solver, static_cast<int>(std::ceil(0.2 / solver.timeSteps().fem)));   // 0.2 s
}

TEST(StabilityDetection, MassScaledRunThatIsNotQuasiStaticIsDetected)
{
    expectCleanControlAndNamedFailure(shrinkingPlate(1), shrinkingPlate(100), "mass scaling 100", {"not quasi-static", "membraneMassScaling"});
}

// (e) Particle stiffness scaling. Two particles meet head-on at 2 m/s each, elastically. The largest overlap
// follows Hertz's delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (tolerance 5%); scaled by 1e-4
// it is 0.63 of a radius, above failure/maxOverlapFraction = 0.5, and the run stops naming the
// overlap and the stiffness scaling. The control, scaled by 0.1, stays at 0.04 of a radius.
struct Collision {
    double largestOverlap = 0, hertz = 0;
    std::optional<std::string> failure;
};

Collision headOn(double stiffnessScaling)
{
    auto s = plateSettings();
    s.control.quasiStatic.particleStiffnessScaling = stiffnessScaling;
    dem::ModelCoefficients elastic;   // Hertz's delta_max is for an elastic impact
    elastic.set("restitution", 1.0);
    s.contact = dem::makeContactModel(s.contactSelection, elastic);
    s.control.timeStep.subCycles = 1;   // the health check after every DEM step sees the peak
    const double r = 0.002, v = 2.0;
    dem::ParticleData particles;
    particles.addSphere({-r - 2e-4, 0.0, 0.012}, r, 0, kPmma, 1, {v, 0, 0});
    particles.addSphere({r + 2e-4, 0.0, 0.012}, r, 0, kPmma, 1, {-v, 0, 0});
    coupling::CoupledSolver solver(s, plate(4), particles);
    Collision c;
    const double m = solver.dem().particles().mass[0];
    const double E = kPmma[0].youngsModulus * stiffnessScaling, nu = kPmma[0].poissonRatio;
    const double eStar = E / (2 * (1 - nu * nu)), rStar = r / 2, mStar = m / 2, relative = 2 * v;
    c.hertz = std::pow(15 * mStar * relative * relative / (16 * eStar * std::sqrt(rStar)), 0.4) / r;
    const double duration = 4 * 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * relative), 0.2) + 4e-4 / relative;
    const int cycles = static_cast<int>(std::ceil(duration / solver.timeSteps().fem));
    c.failure = runChecked(solver, cycles, [&] { c.largestOverlap = std::max(c.largestOverlap, solver.diagnostics().largestOverlapFraction); });
    return c;
}

TEST(StabilityDetection, SoftParticlesOverlappingTooDeeplyAreDetected)
{
    const Collision control = headOn(0.1);
    EXPECT_FALSE(control.failure) << *control.failure;
    std::printf("stiffness x0.1: largest overlap %.4f r, Hertz %.4f r (%.2f%%)\n", control.largestOverlap, control.hertz,
                100 * (control.largestOverlap / control.hertz - 1));
    EXPECT_NEAR(control.largestOverlap / control.hertz, 1.0, 0.05);
    const Collision soft = headOn(1e-4);
    ASSERT_TRUE(soft.failure) << "overlap " << soft.largestOverlap << " r (Hertz " << soft.hertz << " r) was not stopped";
    std::printf("stiffness x1e-4 (Hertz %.3f r): %s\n", soft.hertz, soft.failure->c_str());
    EXPECT_GT(soft.hertz, 0.5);
    EXPECT_NE(soft.failure->find("maxOverlapFraction"), std::string::npos) << *soft.failure;
    EXPECT_NE(soft.failure->find("particleStiffnessScaling"), std::string::npos) << *soft.failure;
    // Which contact: the other particle of the pair.
    EXPECT_NE(soft.failure->find("pressed against particle"), std::string::npos) << *soft.failure;
}

// The same stop for a particle driven into the membrane: a sphere of 2 mm at 10 m/s onto the soft
// plate, particle stiffness x1e-4 (Hertz's elastic estimate of its indentation, the membrane's
// own give left out: 1.7 radii; at 5 m/s, 0.98, it reached 0.42 as the plate gave way). The
// message names the membrane and the place on it, not a particle: what tells a particle pressed
// into the wall (or through it) from a jammed pair. (The hourglass check must stay quiet on
// this sudden point load under physical control: it compares both energies at t_n.)
TEST(StabilityDetection, ParticlePressedIntoTheMembraneIsNamed)
{
    auto s = plateSettings();
    s.control.quasiStatic.particleStiffnessScaling = 1e-4;
    s.control.timeStep.subCycles = 1;   // (hourglass control: the default, physical stiffness)
    const double r = 0.002;
    dem::ParticleData particles;
    particles.addSphere({0.0005, 0.0005, 0.004 + r + 1e-4}, r, 0, kPmma, 1, {0, 0, -10.0});
    coupling::CoupledSolver solver(s, plate(), particles);
    const auto failure = runChecked(solver, static_cast<int>(std::ceil(0.004 / solver.timeSteps().fem)));
    ASSERT_TRUE(failure) << "a particle at 10 m/s into the plate with stiffness x1e-4 was not stopped";
    std::printf("into the membrane: %s\n", failure->c_str());
    EXPECT_NE(failure->find("maxOverlapFraction"), std::string::npos) << *failure;
    EXPECT_NE(failure->find("pressed into the membrane at ("), std::string::npos) << *failure;
    EXPECT_EQ(failure->find("pressed against particle"), std::string::npos) << *failure;
    EXPECT_EQ(failure->find("hourglass"), std::string::npos) << *failure;
}

// (f) Hourglass control off. A point load on the middle node of the plate's top face: with the
// one-point element and no hourglass control the zero-energy modes under the load grow without
// resistance (measured: 0.99 of the strain energy at physical stabilisation after 8 ms), and the
// run stops at the default failure/maxHourglassFraction = 0.9, naming the hourglass settings.
// With physical control the same load runs clean (0.57: a point load on two elements through
// the thickness is bending that the stabilisation carries).
std::optional<std::string> pointLoad(double hourglassCoefficient)
{
    auto s = plateSettings();
    s.membrane.hourglass.coefficient = hourglassCoefficient;
    s.control.quasiStatic.membraneDamping = 200;
    coupling::CoupledSolver solver(s, plate(), dem::ParticleData{});
    const auto top = solver.mesh().nodesOf("zmax");
    std::int32_t middle = top.front();
    for (auto n : top)
        if (solver.mesh().nodes[n].norm() < solver.mesh().nodes[middle].norm()) middle = n;
    const std::int32_t node[] = {middle};
    solver.fem().addPointLoad(node, {0, 0, -0.05}, [](double t) { return std::min(t / 2e-3, 1.0); });
    return runChecked(solver, 400);
}

TEST(StabilityDetection, HourglassModesWithControlOffAreDetected)
{
    expectCleanControlAndNamedFailure(pointLoad(1.0), pointLoad(0.0), "hourglass control off", {"hourglass", "maxHourglassFraction"});
}

// (g) A collapsing membrane. The plate's top face pressed by a uniform pressure ramped to 40 % of
// the membrane's Young's modulus over 5 ms. St Venant-Kirchhoff's compressive stress peaks at a
// stretch of 1/sqrt(3) (about 0.19 E in uniaxial compression) and falls beyond it, so no stress
// can carry that pressure: the cells thin towards zero thickness and the run stops when one is
// compressed below failure/minVolumeFraction (0.05) of its stress-free volume, saying so and
// naming the likely causes (CoupledSolver::checkCollapse, after every cycle). Why not the stable
// step: the cell keeps its mass as it thins, so its step falls only as the square root of its
// thickness; checked every 10 cycles (as demFemSolver does, timeStepCheckDue) it was still 0.22
// of its first value when an element inverted, reported as an unstable step: the wrong cause.
// The control, the same plate as neo-Hookean (its stress grows without bound in compression),
// carries the pressure and runs the same 20 ms clean.
std::optional<std::string> pressedPlate(const std::string& model)
{
    auto s = plateSettings();
    const double young = 0.1424e6;
    if (model == "stVenantKirchhoff") s.membrane.material = fem::StVenantKirchhoff::fromYoungAndPoisson(young, 0.48);
    s.control.quasiStatic.membraneDamping = 200;
    coupling::CoupledSolver solver(s, plate(), dem::ParticleData{});
    solver.fem().addFollowerPressure("zmax", [young](double t) { return 0.4 * young * std::min(t / 5e-3, 1.0); });
    try {
        for (int cycle = 0; cycle < 200000 && solver.time() < 0.02; ++cycle) {
            solver.advanceCycle();
            solver.checkHealth(solver.diagnostics());
            if (solver.timeStepCheckDue()) solver.updateTimeSteps(); // as demFemSolver does
        }
    } catch (const std::exception& e) {
        std::printf("%s: t = %.6g s\n", model.c_str(), solver.time());
        return std::string(e.what());
    }
    std::printf("%s: t = %.6g s, step %.4g s\n", model.c_str(), solver.time(), solver.timeSteps().fem);
    return std::nullopt;
}

TEST(StabilityDetection, CollapsingMembraneIsStopped)
{
    expectCleanControlAndNamedFailure(pressedPlate("neoHookean"), pressedPlate("stVenantKirchhoff"), "St Venant-Kirchhoff plate at 0.4 E",
                                      {"collapsed", "minVolumeFraction", "St Venant-Kirchhoff"});
}

// The collapse message points at the element: the most compressed one must be the one that
// crossed failure/minVolumeFraction (0.05), below 5 % of its volume in the mesh (no eigenstrain here).
TEST(StabilityDetection, CollapseNamesTheMostCompressedElement)
{
    const auto failure = pressedPlate("stVenantKirchhoff");
    ASSERT_TRUE(failure) << "not stopped";
    const auto at = failure->find("of its volume");
    ASSERT_NE(at, std::string::npos) << *failure;
    const auto open = failure->rfind(", at ", at);
    ASSERT_NE(open, std::string::npos) << *failure;
    const double ratio = std::stod(failure->substr(open + 5, at - open - 5));
    EXPECT_LT(ratio, 0.05) << *failure;
    EXPECT_NE(failure->find("(element "), std::string::npos) << *failure;
}

} // namespace
