// The coupled DEM-FEM solver on scenes with known answers.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "SoftMembraneSettings.hpp"
#include "coupling/CoupledSolver.hpp"
#include "mesh/BoxMesh.hpp"
#include "mesh/GripperGeometry.hpp"
#include "mesh/MshReader.hpp"
#include "coupling/DemStateFile.hpp"
#include "coupling/FemStateFile.hpp"
#include "ScratchDirectory.hpp"

using namespace softgrain;

namespace {

// A case set up in code: Ecoflex-like membrane, PMMA particles, Hertz-Mindlin with the given
// restitution and friction, shrinkage actuation by `strain` over `actuationTime`.
coupling::CaseSettings baseSettings(double restitution, double friction, double strain, double actuationTime)
{
    auto s = coupledTests::softMembraneSettings(restitution, friction);
    s.actuation.finalStrain = strain;
    s.actuation.actuationTime = actuationTime;
    return s;
}

mesh::HexMesh gripperMesh(const std::string& name, const std::string& dictText)
{
    const auto dir = softgrain::testSupport::scratchDirectory("coupling_" + name);
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system" / "gripperMeshDict") << "FoamFile { object gripperMeshDict; }\n" << dictText;
    const std::string command = std::string(GRIPPER_MESH_EXE) + " -case " + dir.string() + " > " + (dir / "log").string() + " 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("gripperMesh failed in " + dir.string());
    return mesh::readMsh(dir / "constant" / "membrane.msh");
}

// A cubic lattice of spheres inside a box, with the given chamber id.
void fillBox(dem::ParticleData& p, const mesh::Box& box, double radius, int chamber, double gap, int maxPerAxis = 1000)
{
    const dem::MaterialTable pmma{{"pmma", 1180, 2.91e9, 0.38}};
    const double pitch = 2 * radius + gap;
    const auto count = [&](double a, double b) { return std::min(maxPerAxis, static_cast<int>((b - a - gap) / pitch)); };
    for (int i = 0; i < count(box.x0, box.x1); ++i)
        for (int j = 0; j < count(box.y0, box.y1); ++j)
            for (int k = 0; k < count(box.z0, box.z1); ++k)
                p.addSphere({box.x0 + gap + radius + i * pitch, box.y0 + gap + radius + j * pitch, box.z0 + gap + radius + k * pitch}, radius, 0, pmma, chamber);
}

Eigen::Vector3d totalMomentum(const coupling::CoupledSolver& solver)
{
    // The membrane's velocities are at the half step; the particles' at the full step, so their
    // momentum is taken at the same half step, m v - dt/2 F (velocity Verlet = leapfrog).
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    const auto& fem = solver.fem();
    const auto masses = fem.nodalMasses();
    for (std::size_t n = 0; n < masses.size(); ++n) p += masses[n] * fem.velocities()[n];
    const auto& particles = solver.dem().particles();
    const double half = 0.5 * solver.timeSteps().dem;
    for (std::size_t i = 0; i < particles.size(); ++i)
        p += Eigen::Vector3d(particles.mass[i] * particles.vx[i] - half * particles.fx[i], particles.mass[i] * particles.vy[i] - half * particles.fy[i],
                             particles.mass[i] * particles.vz[i] - half * particles.fz[i]);
    return p;
}

// The closed box's particles: a lattice filling its cavity, thrown at about 1 m/s along x with a
// random spread of 0.5 m/s in every direction (seeded: the same throw every run).
dem::ParticleData particlesThrownAtTheBoxWalls()
{
    dem::ParticleData particles;
    mesh::GripperGeometry g;
    g.variant = mesh::ChamberVariant::singleChamber; g.L = 0.04; g.b = 0.03; g.a1 = 0.012; g.a2 = 0.012;
    fillBox(particles, g.cavities()[0], 0.002, 1, 0.0015);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> speed(-0.5, 0.5);
    for (std::size_t i = 0; i < particles.size(); ++i) particles.setVelocity(i, {1.0 + speed(random), speed(random), speed(random)});
    return particles;
}

// A closed membrane box (the single-chamber finger, nothing fixed, no end board), particles
// thrown at its walls, no damping, no gravity. Reference: Newton's third law through the load
// transfer; tolerance 1e-10 of the initial momentum.
TEST(CoupledSolver, ClosedBoxConservesLinearMomentum)
{
    const auto mesh = gripperMesh("box", "variant singleChamber; L 0.04; b 0.03; a1 0.012; a2 0.012; elementSize 0.004;\n");
    auto s = baseSettings(1.0, 0.5, -0.02, 0.01);
    s.boundary = {"", "", {"chamber1"}};
    const dem::ParticleData particles = particlesThrownAtTheBoxWalls();
    ASSERT_GT(particles.size(), 20u);

    coupling::CoupledSolver solver(s, mesh, particles);
    const Eigen::Vector3d initial = totalMomentum(solver);
    const double initialEnergy = solver.dem().particles().kineticEnergy();
    std::size_t contacts = 0;
    for (int cycle = 0; cycle < 400; ++cycle) {
        solver.advanceCycle();
        contacts = std::max(contacts, solver.dem().triangulatedWall(0).contactsOf(0).size());
    }
    const Eigen::Vector3d final = totalMomentum(solver);
    const double drift = (final - initial).norm() / initial.norm();
    const auto d = solver.diagnostics();
    const double energy = d.demKinetic + d.femKinetic + d.femInternal + d.contactElastic;
    std::printf("momentum drift %.3e relative over 400 cycles; energy now %.6e J (initial %.6e J, eigenstrain work %.3e J, FEM balance error %.2e)\n", drift,
                energy, initialEnergy, d.eigenstrainWork, d.femBalanceError);
    EXPECT_LT(drift, 1e-10);
    // The particles did reach the walls: the membrane moved.
    EXPECT_GT(solver.fem().energy().kinetic, 0.0);
}

// The same closed box with every dissipation off: frictionless Hertz contact with restitution 1,
// no damping, no eigenstrain, the default wall contact (100 x the membrane's modulus). Reference:
// the total energy (particles' kinetic, membrane's kinetic and internal, contact elastic) keeps
// its initial value up to the integrators' O(dt^2) error.
// Measured over 8 ms of particles thrown at the walls: the energy GROWS, by 0.49 % at the default
// wall, 1.0 % at x10 and 1.7 % at the membrane's own modulus, in jumps at impacts where a
// particle's wall contacts change between 2, 3 and 4 (a dimple or the cavity's corners: the
// features kept as one physical contact change; TriangulatedWall.hpp). It is not the time
// integration nor the staggering: to 4 ms at x1 the gain is 0.996 % at the DEM step's default
// (0.2 of the Rayleigh step), 0.998 % at a quarter of it, 0.993 % with one DEM step per membrane
// step. Tolerance 1 %, twice the measured gain: it keeps the gain from growing unseen; a
// conservative contact with a deforming triangulated wall is left to an issue (docs/model.md).
TEST(CoupledSolver, ClosedBoxWithoutDissipationGainsLessThanOnePercentOfItsEnergy)
{
    const auto mesh = gripperMesh("energyBox", "variant singleChamber; L 0.04; b 0.03; a1 0.012; a2 0.012; elementSize 0.004;\n");
    auto s = baseSettings(1.0, 0.0, 0.0, 0.01);
    s.boundary = {"", "", {"chamber1"}};
    s.membrane.contactYoungsModulus *= 100;   // the default wall (CaseSettings: modulusFactor 100)
    const dem::ParticleData particles = particlesThrownAtTheBoxWalls();

    coupling::CoupledSolver solver(s, mesh, particles);
    auto total = [&] {
        const auto d = solver.diagnostics();
        return d.demKinetic + d.femKinetic + d.femInternal + d.contactElastic;
    };
    const double initial = total();
    double largestChange = 0, membraneShare = 0;
    while (solver.time() < 0.008) {
        solver.advanceCycle();
        largestChange = std::max(largestChange, std::abs(total() - initial) / initial);
        const auto d = solver.diagnostics();
        membraneShare = std::max(membraneShare, (d.femKinetic + d.femInternal) / initial);
    }
    std::printf("closed box without dissipation: largest energy change %.3e of the initial %.4e J to t = %.4g s; the membrane held up "
                "to %.3f of it\n", largestChange, initial, solver.time(), membraneShare);
    EXPECT_GT(membraneShare, 0.1);   // the particles did load the membrane
    EXPECT_LT(largestChange, 0.01);
}

// A sphere dropped on a very stiff (steel) membrane plate rebounds as from a rigid wall.
// Reference: Hertz contact time t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5) with R* = r, m* = m and E*
// of the sphere and the plate; tolerance 2%.
TEST(CoupledSolver, StiffPlateReboundsLikeARigidWall)
{
    const auto plate = mesh::boxMesh({-0.02, -0.02, 0.0}, {0.04, 0.04, 0.01}, {4, 4, 2});
    auto s = baseSettings(1.0, 0.0, -1e-9, 1.0);
    s.membrane.material = fem::StVenantKirchhoff::fromYoungAndPoisson(2.0e11, 0.3);
    s.membrane.density = 7800;
    s.membrane.contactYoungsModulus = 2.0e11;
    s.membrane.contactPoissonRatio = 0.3;
    s.boundary = {"zmin", "", {"zmax"}};
    s.control.timeStep.automatic = false;
    s.control.timeStep.subCycles = 1;
    s.control.timeStep.fixedDemStep = 2e-8;
    s.control.writeInterval = 2e-8;
    const double r = 0.002, v = 1.0;
    dem::ParticleData particles;
    const dem::MaterialTable pmma{{"pmma", 1180, 2.91e9, 0.38}};
    particles.addSphere({0.001, 0.0005, 0.01 + r + 2e-6}, r, 0, pmma, 1, {0, 0, -v});
    coupling::CoupledSolver solver(s, plate, particles);

    double start = -1, end = -1;
    for (int step = 0; step < 4000 && end < 0; ++step) {
        solver.advanceCycle();
        const bool touching = !solver.dem().triangulatedWall(0).contactsOf(0).empty();
        if (touching && start < 0) start = solver.time();
        if (!touching && start >= 0) end = solver.time();
    }
    ASSERT_GT(end, 0) << "the sphere never left the plate";
    const double m = solver.dem().particles().mass[0];
    const double eStar = 1.0 / ((1 - 0.38 * 0.38) / 2.91e9 + (1 - 0.3 * 0.3) / 2.0e11);
    const double theory = 2.868 * std::pow(m * m / (r * eStar * eStar * v), 0.2);
    const double measured = end - start;
    const double rebound = solver.dem().particles().vz[0] / v;
    std::printf("contact time %.4e s, Hertz %.4e s (%.2f%%), rebound speed ratio %.4f\n", measured, theory, 100 * (measured / theory - 1), rebound);
    EXPECT_NEAR(measured / theory, 1.0, 0.02);
    EXPECT_NEAR(rebound, 1.0, 0.02);
}

// A heavy sphere resting near the free end of a soft cantilever plate, gravity on: it sinks in
// as the plate's stiffness says. Reference: Euler-Bernoulli deflection at the sphere, x = a, of a
// cantilever under its own weight q and the sphere's weight P there,
//   w(a) = q a^2 (6 L^2 - 4 L a + a^2) / (24 E I) + P a^3 / (3 E I),
// plus the Hertz overlap (3 P / (4 E* sqrt(r)))^(2/3) of the contact itself (0.3 % of the sink).
// L/h = 20: shear adds ~0.3 %. Tolerance 2 %, as the FEM's own Euler-Bernoulli test (issue 4).
TEST(CoupledSolver, SoftPlateSinksAsItsBendingStiffnessSays)
{
    const double L = 0.05, h = 0.0025, b = 0.01, E = 1e7, nu = 0.3, rho = 950, g = 9.81;
    const auto plate = mesh::boxMesh({0.0, -0.5 * b, 0.0}, {L, b, h}, {40, 1, 2});   // origin and size
    auto s = coupledTests::tungstenOnPlateSettings(E);
    s.membrane.density = rho;
    s.boundary = {"xmin", "", {"zmax"}};
    s.control.gravity = {0, 0, -g};
    // About critical damping of the loaded plate's first mode (omega ~ 70 rad/s).
    s.control.quasiStatic.membraneDamping = 140;
    s.control.quasiStatic.particleDamping = 140;
    const double r = 0.002, a = 0.045;
    dem::ParticleData particles;
    particles.addSphere({a, 0.0, h + r + 1e-7}, r, 0, dem::MaterialTable{{"tungsten", 19300, 2.91e9, 0.38}}, 1);
    coupling::CoupledSolver solver(s, plate, particles);
    const double P = solver.dem().particles().mass[0] * g;

    double previous = 0, change = 1;
    for (int block = 0; block < 60 && change > 1e-5; ++block) {   // until the sink settles to 1e-5 of itself
        for (int cycle = 0; cycle < 500; ++cycle) solver.advanceCycle();
        const double sink = h + r - solver.dem().particles().z[0];
        change = std::abs(sink - previous) / std::abs(sink);
        previous = sink;
    }
    ASSERT_LT(change, 1e-5) << "the plate did not settle";
    const double I = b * h * h * h / 12, q = rho * g * b * h;
    const double eStar = 1.0 / ((1 - 0.38 * 0.38) / 2.91e9 + (1 - nu * nu) / E);
    const double hertz = std::pow(3 * P / (4 * eStar * std::sqrt(r)), 2.0 / 3.0);
    const double selfWeight = q * a * a * (6 * L * L - 4 * L * a + a * a) / (24 * E * I);
    const double sphere = P * a * a * a / (3 * E * I);
    const double theory = selfWeight + sphere + hertz;
    std::printf("sink %.5e m at t = %.3f s; Euler-Bernoulli %.5e m (own weight %.3e, sphere %.3e, Hertz %.2e): %+.2f%%\n", previous, solver.time(),
                theory, selfWeight, sphere, hertz, 100 * (previous / theory - 1));
    EXPECT_NEAR(previous / theory, 1.0, 0.02);
    // The sphere's weight matters: without it the plate would sink by its own weight only.
    EXPECT_GT(sphere, selfWeight);
}

// No tunnelling: particles shot at a soft (Ecoflex) membrane plate at up to 5 m/s, far above the
// speeds of a quasi-static actuation (the solver logs the largest particle speed, v_max), are all
// turned back; none ends on the far side of the plate's top surface. Counted, tolerance zero.
TEST(CoupledSolver, FastParticlesDoNotTunnelThroughTheMembrane)
{
    const auto plate = mesh::boxMesh({-0.03, -0.03, 0.0}, {0.06, 0.06, 0.004}, {15, 15, 2});
    auto s = baseSettings(0.5, 0.5, -1e-9, 1.0);
    s.boundary = {"zmin", "", {"zmax"}};
    s.control.quasiStatic.particleStiffnessScaling = 0.1;   // as the tutorials run
    dem::ParticleData particles;
    const dem::MaterialTable pmma{{"pmma", 1180, 2.91e9, 0.38}};
    const double r = 0.002;
    int shot = 0;
    for (double speed : {0.5, 1.0, 2.0, 3.0, 5.0})
        for (double offset : {-0.0007, 0.0, 0.0011}) {   // on faces, edges and nodes of the plate's mesh
            particles.addSphere({-0.02 + 0.01 * (shot % 5) + offset, -0.012 + 0.012 * (shot / 5) + offset, 0.004 + r + 1e-4}, r, 0, pmma, 1,
                                {0, 0, -speed});
            ++shot;
        }
    coupling::CoupledSolver solver(s, plate, particles);
    std::vector<double> lowest(particles.size(), 1.0);
    while (solver.time() < 0.01) {
        solver.advanceCycle();
        const auto& p = solver.dem().particles();
        for (std::size_t i = 0; i < p.size(); ++i) lowest[i] = std::min(lowest[i], p.z[i]);
    }
    // The top surface under each particle, from the deformed plate: its lowest node near the
    // particle bounds it from below.
    std::size_t through = 0;
    const auto& x = solver.fem().positions();
    const auto& p = solver.dem().particles();
    double deepest = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        double surface = 1.0;
        for (auto n : solver.mesh().nodesOf("zmax"))
            if (std::hypot(x.x[n] - p.x[i], x.y[n] - p.y[i]) < 2 * r) surface = std::min(surface, x.z[n]);
        if (p.z[i] < surface || p.vz[i] < 0) ++through;
        deepest = std::max(deepest, 0.004 + r - lowest[i]);
    }
    std::printf("%d particles shot at 0.5 to 5 m/s: %zu through or still sinking; deepest approach %.3g of a radius below first touch\n", shot,
                through, deepest / r);
    EXPECT_EQ(through, 0u);
}

// A fixed FEM step above the membrane's critical step fails before the first step, saying what
// to change, instead of filling files with NaN.
TEST(CoupledSolver, FixedStepAboveTheStableLimitIsRefused)
{
    const auto mesh = gripperMesh("unstable", "L 0.04; elementSize 0.004;\n");
    auto s = baseSettings(0.5, 0.5, -0.1, 0.1);
    s.control.timeStep.automatic = false;
    s.control.timeStep.fixedDemStep = 1e-5;   // x 10 sub-cycles = 1e-4 s, several times the critical step
    try {
        coupling::CoupledSolver solver(s, mesh, dem::ParticleData{});
        FAIL() << "no error";
    } catch (const coupling::SimulationFailure& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("above the membrane's critical step"), std::string::npos) << what;
        EXPECT_NE(what.find("demTimeStep"), std::string::npos) << what;
    }
}

// Shrinkage of a finger with the given fill of each chamber; returns the end board's rotation
// about y (the bending angle, degrees).
double bendingAngle(int layersChamber1, int layersChamber2)
{
    const auto mesh = gripperMesh("finger", "L 0.048; elementSize 0.004;\n");
    auto s = baseSettings(0.5, 0.5, -0.2, 0.02);
    s.control.quasiStatic.membraneDamping = 50;
    s.control.quasiStatic.particleDamping = 50;
    s.control.quasiStatic.particleDensityScaling = 4;
    s.control.writeInterval = 0.001;
    mesh::GripperGeometry g;
    g.L = 0.048;
    dem::ParticleData particles;
    const auto cavities = g.cavities();
    for (int chamber = 0; chamber < 2; ++chamber) {
        mesh::Box box = cavities[chamber];
        const int layers = chamber == 0 ? layersChamber1 : layersChamber2;
        box.z1 = box.z0 + layers * (0.004 + 0.0004) + 0.0004;   // fill from the free end up
        fillBox(particles, box, 0.002, chamber + 1, 0.0004);
    }
    coupling::CoupledSolver solver(s, mesh, particles);
    while (solver.time() < 0.025) {
        if (solver.cycles() % 10 == 0) solver.updateTimeSteps();
        solver.advanceCycle();
    }
    const Eigen::AngleAxisd rotation(solver.fem().rigidBody(*solver.endBoard()).rotation);
    return (rotation.angle() * rotation.axis()).y() * 180 / M_PI;
}

// Symmetry (model.md: with equal fill the finger must not bend) and mirror symmetry (swapping
// the chambers' contents flips the bending). Tolerance 1 degree.
TEST(CoupledSolver, EqualFillDoesNotBendAndSwappedFillMirrors)
{
    const double equal = bendingAngle(8, 8);
    const double oneWay = bendingAngle(8, 3);
    const double swapped = bendingAngle(3, 8);
    std::printf("bending: equal fill %.4f deg, chamber 1 fuller %.4f deg, swapped %.4f deg\n", equal, oneWay, swapped);
    EXPECT_LT(std::abs(equal), 1.0);
    EXPECT_GT(std::abs(oneWay), 1.0) << "unequal fill should bend the finger";
    EXPECT_NEAR(oneWay, -swapped, 1.0);
}

// Restart: stop half way, write the complete state to files, read it into a new solver and go
// on: the result equals the uninterrupted run's bit for bit (deterministic mode), and so do the
// contact forces of the first step after the restart (no force jump from lost springs).
void restartFromFilesContinuesBitForBit(double selectiveMassScaling)
{
    const auto mesh = gripperMesh("restart", "L 0.048; elementSize 0.004;\n");
    auto s = baseSettings(0.5, 0.5, -0.1, 0.01);
    s.control.quasiStatic.membraneDamping = 50;
    s.control.quasiStatic.selectiveMassScaling = selectiveMassScaling;
    s.control.quasiStatic.reciprocalSmoothingPasses = 8;
    s.control.writeInterval = 0.001;
    mesh::GripperGeometry g;
    g.L = 0.048;
    dem::ParticleData particles;
    // Touching lattices (a small initial overlap): pair and wall springs from the first step.
    for (int chamber = 0; chamber < 2; ++chamber) fillBox(particles, g.cavities()[chamber], 0.002, chamber + 1, -2e-5);
    const auto dir = softgrain::testSupport::scratchDirectory("restartState");

    coupling::CoupledSolver first(s, mesh, particles);
    for (int cycle = 0; cycle < 150; ++cycle) first.advanceCycle();
    coupling::writeFemState(dir / "fem.state", first.fem().saveState());
    coupling::writeDemState(dir / "dem.state", first.dem().saveState());
    const auto steps = first.timeSteps();
    std::size_t contactsAtStop = first.dem().particleContactCount();
    for (std::size_t i = 0; i < first.dem().particles().size(); ++i) contactsAtStop += first.dem().triangulatedWall(0).contactsOf(i).size();
    first.advanceCycle();
    const auto forceAfterOneCycle = first.dem().particles().fx;
    for (int cycle = 1; cycle < 150; ++cycle) first.advanceCycle();

    coupling::CoupledSolver second(s, mesh, particles);
    second.fem().restoreState(coupling::readFemState(dir / "fem.state"));
    second.dem().restoreState(coupling::readDemState(dir / "dem.state"));
    second.restoreTimeSteps(steps.dem, steps.fem);
    second.advanceCycle();
    EXPECT_EQ(second.dem().particles().fx, forceAfterOneCycle) << "contact forces jump at the restart";
    for (int cycle = 1; cycle < 150; ++cycle) second.advanceCycle();

    EXPECT_GT(contactsAtStop, 0u);
    EXPECT_EQ(second.time(), first.time());
    EXPECT_EQ(second.fem().positions().x, first.fem().positions().x);
    EXPECT_EQ(second.fem().positions().z, first.fem().positions().z);
    EXPECT_EQ(second.dem().particles().x, first.dem().particles().x);
    const auto& a = first.fem().rigidBody(*first.endBoard());
    const auto& b = second.fem().rigidBody(*second.endBoard());
    EXPECT_EQ(a.centre, b.centre) << "tip moved to " << a.centre.transpose() << " uninterrupted, " << b.centre.transpose() << " restarted";
}

TEST(CoupledSolver, RestartFromFilesContinuesBitForBit) { restartFromFilesContinuesBitForBit(1); }

// The same with the default's selective mass scaling (reciprocal, x7, 8 passes), whose momenta
// travel in the membrane's state.
TEST(CoupledSolver, RestartWithSelectiveMassContinuesBitForBit) { restartFromFilesContinuesBitForBit(7); }

} // namespace
