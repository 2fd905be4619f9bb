// Tangential Mindlin contact with Coulomb cap: oblique impacts and a sphere on an incline.
#include "DemTestScenes.hpp"

#include "dem/EffectiveProperties.hpp"
#include "dem/TimeStep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

namespace softgrain::dem {
namespace {

struct Rebound {
    double tangentialSpeed = 0.0; // of the centre, after contact
    double angularSpeed = 0.0;    // about the axis that rolling would turn
};

// An elastic (e = 1) sphere without spin hits a plane with normal speed vn and tangential speed
// vt (along +x), at a step of a thousandth of its Hertz contact time; its state after the contact.
Rebound sphereOffAPlane(double vn, double vt, double friction)
{
    const Material material = test::particleMaterial();
    const MaterialTable materials{material};
    const double radius = 2e-3;
    ParticleData particles;
    const double mass = material.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double tc = hertzContactTime(mass, radius, pairElasticity(material, material).effectiveModulus, vn);
    const double dt = tc / 1000.0;
    particles.addSphere({0.0, 0.0, radius + 2.0 * vn * dt}, radius, 0, materials, 0, {vt, 0.0, -vn});
    DemSimulation sim(particles, materials, test::hertzMindlin(1.0, friction), {dt, 0.1 * radius, {}});
    sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0));
    bool touched = false;
    for (int step = 0; step < 20000; ++step) {
        sim.step();
        const bool inContact = sim.particles().z[0] < radius;
        touched = touched || inContact;
        if (touched && !inContact)
            break;
    }
    EXPECT_TRUE(touched);
    // Friction against +x sliding acts at the bottom point and spins the sphere about +y.
    return {sim.particles().vx[0], sim.particles().wy[0]};
}

// At speed 1 m/s and incidence angle theta from the normal (Chung & Ooi 2011, Test 6 style:
// constant speed, varying angle).
Rebound obliqueImpact(double incidenceDegrees, double friction)
{
    const double theta = incidenceDegrees * M_PI / 180.0;
    return sphereOffAPlane(std::cos(theta), std::sin(theta), friction);
}

// The oblique impact of Maw, Barber & Fawcett (1976) in their normalised form: an elastic sphere
// without spin meets a plane of its own material with contact-point tangential speed V_t1 and
// normal speed v_n, and leaves with V_t2. psi = V_t / (f (1 + e) v_n), here e = 1. The reference
// is the one-dimensional impact the Hertz-Mindlin law reduces to for a sphere on a plane, integrated
// here apart from the library: delta'' = -F_n / m, F_n = 4/3 E* sqrt(R) delta^1.5; the centre's
// v' = F_t / m and the spin w' = -r F_t / I about the arm r = R - delta to the contact patch
// (I = 2/5 m R^2), the contact point moving at V = v - r w; the spring xi' = V, F_t = -8 G* a xi
// with a = sqrt(R delta), capped at f F_n with xi shortened to match (E* = E / (2 (1 - nu^2)),
// G* = G / (2 (2 - nu)) for equal materials, by hand). Semi-implicit Euler at 400,000 steps per
// contact; psi2 from v - R w after the contact. MBF's three regimes: at small psi1 the contact
// sticks and the point leaves with most of its speed (psi2 ~ 0.8 psi1 here); from psi1 of about 1
// the tangential compliance throws it back (psi2 < 0, MBF's negative recoil, deepest near psi1 = 2);
// from psi1 = 7/2 it slides throughout, psi2 = psi1 - 7/2 (rigid-body Coulomb, to the arm's
// shortening by delta). Catches a torque arm, a moment of inertia or a tangential stiffness off by any factor, a cap
// at the wrong force, a spring that forgets or doubles its history.
double reducedImpactRecoil(double psi1, double friction)
{
    const Material m = test::particleMaterial();
    const double radius = 2e-3, vn = 1.0;
    const double mass = m.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double eStar = m.youngsModulus / (2.0 * (1.0 - m.poissonRatio * m.poissonRatio));
    const double gStar = m.youngsModulus / (2.0 * (1.0 + m.poissonRatio)) / (2.0 * (2.0 - m.poissonRatio));
    // Hertz's contact time, 2.87 (m^2 / (R E*^2 v))^(1/5) with m* = m, R* = R for a plane.
    const double tc = 2.87 * std::pow(mass * mass / (radius * eStar * eStar * vn), 0.2);
    const double dt = tc / 4e5;
    const double inertia = 0.4 * mass * radius * radius;
    double delta = 0.0, normalSpeed = vn, centreSpeed = psi1 * friction * 2.0 * vn, spin = 0.0, xi = 0.0;
    do {
        const double a = std::sqrt(radius * std::max(delta, 0.0));
        const double normalForce = 4.0 / 3.0 * eStar * a * std::max(delta, 0.0);
        const double stiffness = 8.0 * gStar * a;
        double tangentialForce = -stiffness * xi;
        if (std::abs(tangentialForce) > friction * normalForce) {
            tangentialForce = std::copysign(friction * normalForce, tangentialForce);
            xi = stiffness > 0.0 ? -tangentialForce / stiffness : 0.0;
        }
        const double arm = radius - std::max(delta, 0.0);
        normalSpeed -= dt * normalForce / mass;
        centreSpeed += dt * tangentialForce / mass;
        spin -= dt * arm * tangentialForce / inertia;
        delta += dt * normalSpeed;
        xi += dt * (centreSpeed - arm * spin);
    } while (delta > 0.0);
    return (centreSpeed - radius * spin) / (friction * 2.0 * vn);
}

// The library's sphere on a plane wall at the same psi1: psi2 from the centre's speed and spin
// after the contact, V_t = v_x - R w_y.
double simulatedRecoil(double psi1, double friction)
{
    const double radius = 2e-3, vn = 1.0;
    const Rebound r = sphereOffAPlane(vn, psi1 * friction * 2.0 * vn, friction);
    return (r.tangentialSpeed - radius * r.angularSpeed) / (friction * 2.0 * vn);
}

// Measured, |psi2 - reference| over the curve: at most 1.2e-5 (psi2 from -0.76 to +2.5);
// tolerance 5e-5. The sliding regime sits 0.012 above psi1 - 7/2 in both: the arm R - delta
// (delta about 0.006 R at 1 m/s) turns the sphere a little less than rigid-body theory's R.
TEST(ObliqueImpact, RecoilCurveFollowsTheHertzMindlinImpactOfMawBarberFawcett)
{
    const double f = 0.3;
    double largest = 0.0, lowest = 0.0;
    for (const double psi1 : {0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0}) {
        const double reference = reducedImpactRecoil(psi1, f);
        const double simulated = simulatedRecoil(psi1, f);
        std::printf("psi1 %4.2f: psi2 %+.5f, reference %+.5f (rigid-body sliding %+.3f)\n", psi1, simulated, reference, psi1 - 3.5);
        EXPECT_NEAR(simulated, reference, 5e-5) << "psi1 " << psi1;
        largest = std::max(largest, std::abs(simulated - reference));
        lowest = std::min(lowest, reference);
        if (psi1 >= 4.0) {
            EXPECT_NEAR(reference, psi1 - 3.5, 0.02) << "the reference slides throughout: rigid-body Coulomb";
        }
        if (psi1 >= 1.0 && psi1 <= 3.0) {
            EXPECT_LT(reference, 0.0) << "the reference's negative recoil";
        }
    }
    std::printf("largest |psi2 - reference| %.2e; the deepest recoil %.3f\n", largest, lowest);
}

// Reference: rigid-body Coulomb impact theory (Maw, Barber & Fawcett 1976; Chung & Ooi 2011,
// Sec. 3.6). With restitution e the normal impulse is (1+e) m v_n. A solid sphere without
// initial spin slides throughout the contact when tan(theta) > 7/2 f (1+e); then the tangential
// impulse is f (1+e) m v_n, so v_t' = v_t - f (1+e) v_n and w' r = 5/2 f (1+e) v_n.
// Below that angle the contact sticks for part of the impact and the tangential impulse is
// smaller than Coulomb's. Tolerance: 2% in the sliding regime (the requirement).
TEST(ObliqueImpact, SlidingRegimeMatchesCoulombAndStickingRegimeStaysBelowIt)
{
    const double f = 0.3, e = 1.0, radius = 2e-3, speed = 1.0;
    const double slidingThreshold = std::atan(3.5 * f * (1.0 + e)) * 180.0 / M_PI; // about 64.5 deg
    for (const double angle : {5.0, 15.0, 30.0, 45.0, 70.0, 75.0, 80.0, 85.0}) {
        const Rebound r = obliqueImpact(angle, f);
        const double theta = angle * M_PI / 180.0;
        const double vn = speed * std::cos(theta), vt = speed * std::sin(theta);
        const double coulombSpin = 2.5 * f * (1.0 + e) * vn / radius;
        const double coulombTangential = vt - f * (1.0 + e) * vn;
        std::printf("incidence %4.1f deg: w' r / (Coulomb) = %.4f, v_t' / (Coulomb) = %.4f, rebound angle %.2f deg\n",
                    angle, r.angularSpeed / coulombSpin, r.tangentialSpeed / coulombTangential,
                    std::atan2(r.tangentialSpeed, e * vn) * 180.0 / M_PI);
        if (angle > slidingThreshold + 5.0) {
            EXPECT_NEAR(r.angularSpeed / coulombSpin, 1.0, 0.02) << angle;
            EXPECT_NEAR(r.tangentialSpeed / coulombTangential, 1.0, 0.02) << angle;
        } else if (angle < 0.5 * slidingThreshold) {
            // Sticking: the tangential impulse, measured by the spin, is clearly below Coulomb's.
            EXPECT_LT(r.angularSpeed / coulombSpin, 0.9) << angle;
        }
    }
}

// Mindlin's no-slip tangential stiffness, S_t = 8 G* a with a = sqrt(R* delta) and, for equal
// materials, G* = G / (2 (2 - nu)) = E / (4 (2 - nu)(1 + nu)) (Mindlin 1949; Johnson 1985, Sec.
// 7.2), derived here by hand, not from the library's PairElasticity. Kinematic tests: spheres of
// enormous density move as prescribed (the contact forces change their velocities by 1e-12 of
// the prescribed ones), so the contact sees an exact history.
//  - A sphere held at overlap delta on a plane of its own material, dragged tangentially by s:
//    F_t = 8 G* a s while F_t < f F_n. Measured up to 8e-11 (the first step's s = 1e-10 m);
//    tolerance 1e-9.
//  - Two spheres sheared by s, then the pair turned rigidly by 90 deg about the contact: the
//    spring turns with the contact, F_t keeps its magnitude and stays in the tangent plane, now
//    along the old normal's negative. Measured: the spring loses 3.9e-4 of its length over the
//    turn at 7.9e-5 rad per step, 9.8e-5 at half that (a second-order error of the frame's turn
//    per step; a run turns its contacts by far less per step); tolerance 1e-3. Catches a tangential stiffness off by a factor (the 2 - nu,
//    the 8, the contact radius) and a spring that is not rotated with the contact (frozen in
//    space, the rigid turn alone would load or unload it).
constexpr double kHeavy = 1e15;   // kg/m^3

double mindlinShearModulus(const Material& m) { return m.youngsModulus / (4.0 * (2.0 - m.poissonRatio) * (1.0 + m.poissonRatio)); }

TEST(MindlinStiffness, DraggedSphereOnAPlaneLoadsTheSpringAtEightGStarA)
{
    Material material = test::particleMaterial();
    material.density = kHeavy;
    const MaterialTable materials{material};
    const double radius = 2e-3, overlap = 1e-3 * radius, speed = 1e-3, dt = 1e-7;
    ParticleData particles;
    particles.addSphere({0.0, 0.0, radius - overlap}, radius, 0, materials, 0, {speed, 0.0, 0.0});
    DemSimulation sim(particles, materials, test::hertzMindlin(1.0, 10.0), {dt, 0.1 * radius, {}});
    sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0));
    const double contactRadius = std::sqrt(radius * overlap);
    const double stiffness = 8.0 * mindlinShearModulus(material) * contactRadius;
    double largestError = 0;
    for (int step = 1; step <= 2000; ++step) {
        sim.step();
        const ParticleData& p = std::as_const(sim).particles();
        const double dragged = p.x[0];   // the centre's tangential travel (no spin) is the spring's
        largestError = std::max(largestError, std::abs(p.fx[0] + stiffness * dragged) / (stiffness * dragged));
    }
    const ParticleData& p = std::as_const(sim).particles();
    std::printf("dragged sphere: F_t / (8 G* a s) - 1 up to %.2e over s = 0 ... %.3g m (F_t/F_n %.3f)\n", largestError, p.x[0],
                std::abs(p.fx[0]) / p.fz[0]);
    EXPECT_LT(std::abs(p.fx[0]), 10.0 * p.fz[0]);   // below the Coulomb limit: no slip
    EXPECT_LT(largestError, 1e-9);
    // Evaluating the forces of a state is a read: it advances no spring (it once did, by v_t dt
    // per call, so a contact present at the start carried one step of shear too many).
    const double before = p.fx[0];
    sim.computeForces();
    sim.computeForces();
    EXPECT_EQ(std::as_const(sim).particles().fx[0], before);
}

TEST(MindlinStiffness, SpringTurnsWithAPairTurnedRigidly)
{
    Material material = test::particleMaterial();
    material.density = kHeavy;
    const MaterialTable materials{material};
    const double radius = 2e-3, overlap = 1e-3 * radius, dt = 1e-7;
    ParticleData start;
    start.addSphere({0.0, 0.0, 0.0}, radius, 0, materials);
    start.addSphere({2 * radius - overlap, 0.0, 0.0}, radius, 0, materials);
    DemSimulation sim(start, materials, test::hertzMindlin(1.0, 10.0), {dt, 0.1 * radius, {}});
    const double contactRadius = std::sqrt(0.5 * radius * overlap);
    const double stiffness = 8.0 * mindlinShearModulus(material) * contactRadius;
    // 1. Shear: sphere 1 moves along +y by s.
    const int shearSteps = 1000;
    const double shearSpeed = 1e-3;
    sim.particles().vy[1] = shearSpeed;
    sim.run(shearSteps);
    const double shear = shearSpeed * shearSteps * dt;
    // The tangential force on sphere 0 (dragged along +y), without the normal force's share: the
    // normal has tilted by s / (2 r).
    auto tangentialOnFirst = [&] {
        const ParticleData& p = std::as_const(sim).particles();
        const Vec3 apart{p.x[1] - p.x[0], p.y[1] - p.y[0], p.z[1] - p.z[0]};
        const Vec3 normal = (1.0 / norm(apart)) * apart;
        const Vec3 force{p.fx[0], p.fy[0], p.fz[0]};
        return std::pair{normal, force - dot(force, normal) * normal};
    };
    const double sheared = norm(tangentialOnFirst().second);
    // 2. Turn the pair by 90 deg about z through the contact point: positions set on the exact
    // arc every step, velocities and spins those of the rigid rotation.
    const int turnSteps = 20000;
    const double omega = 0.5 * M_PI / (turnSteps * dt);
    const Vec3 centre{0.5 * (2 * radius - overlap), 0.5 * shear, 0.0};
    std::array<Vec3, 2> offsets;
    for (std::size_t i = 0; i < 2; ++i) {
        const ParticleData& p = std::as_const(sim).particles();
        offsets[i] = Vec3{p.x[i], p.y[i], p.z[i]} - centre;
    }
    for (int step = 0; step < turnSteps; ++step) {
        const double angle = omega * step * dt, c = std::cos(angle), s = std::sin(angle);
        ParticleData& p = sim.particles();
        for (std::size_t i = 0; i < 2; ++i) {
            const Vec3 r{c * offsets[i].x - s * offsets[i].y, s * offsets[i].x + c * offsets[i].y, offsets[i].z};
            p.x[i] = centre.x + r.x, p.y[i] = centre.y + r.y, p.z[i] = centre.z + r.z;
            p.vx[i] = -omega * r.y, p.vy[i] = omega * r.x, p.vz[i] = 0.0;
            p.wx[i] = 0.0, p.wy[i] = 0.0, p.wz[i] = omega;
        }
        sim.step();
    }
    const auto [normal, tangential] = tangentialOnFirst();
    std::printf("turned pair: normal (%.4f %.4f), F_t before %.6e after (%.6e %.6e), |F_t| / (8 G* a s) %.9f -> %.9f\n", normal.x,
                normal.y, sheared, tangential.x, tangential.y, sheared / (stiffness * shear), norm(tangential) / (stiffness * shear));
    EXPECT_NEAR(sheared, stiffness * shear, 1e-6 * stiffness * shear);
    EXPECT_NEAR(normal.y, 1.0, 1e-6);                                        // the pair did turn
    EXPECT_NEAR(tangential.x, -stiffness * shear, 1e-3 * stiffness * shear); // the spring turned with it
    EXPECT_NEAR(tangential.y, 0.0, 1e-4 * stiffness * shear);
}

struct SlopeMotion {
    double acceleration = 0.0;   // of the centre along the slope
    double slipVelocity = 0.0;   // of the contact point along the slope, at the end
    double travelled = 0.0;      // along the slope
};

// A sphere released on a plane tilted by theta (gravity rotated instead of the plane).
SlopeMotion onIncline(double tanTheta, double friction, bool rotationLocked)
{
    const MaterialTable materials{test::particleMaterial()};
    const double radius = 2e-3, g = 9.81;
    const double theta = std::atan(tanTheta);
    ParticleData particles;
    particles.addSphere({0.0, 0.0, radius}, radius, 0, materials);
    if (rotationLocked)
        particles.inertia[0] = 1e30; // a block that cannot roll
    DemSimulation sim(particles, materials, test::hertzMindlin(0.5, friction),
                      {2e-7, 0.1 * radius, {g * std::sin(theta), 0.0, -g * std::cos(theta)}});
    sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0));
    sim.run(10000); // 2 ms: the normal oscillation of the first touch has died out
    const double v1 = sim.particles().vx[0], t1 = sim.time(), x1 = sim.particles().x[0];
    sim.run(10000);
    const auto& p = sim.particles();
    const double arm = radius - (radius - p.z[0]);
    return {(p.vx[0] - v1) / (sim.time() - t1), p.vx[0] - p.wy[0] * arm, p.x[0] - x1};
}

// Reference: rigid-body statics and dynamics on an incline. A block (no rotation) sticks when
// tan(theta) < f and slides with a = g (sin - f cos) above. A free solid sphere rolls without
// slip when tan(theta) < 7/2 f, with a = 5/7 g sin(theta), and slips with a = g (sin - f cos)
// above. Tolerances: 1% on accelerations; "sticks" means the block creeps less than 1e-9 m in
// 2 ms (gravity alone would move it 1e-5 m).
TEST(Incline, BlockSticksBelowFrictionAngleAndSlidesAbove)
{
    const double f = 0.4, g = 9.81;
    const SlopeMotion stuck = onIncline(0.9 * f, f, true);
    EXPECT_LT(std::abs(stuck.travelled), 1e-9);
    const double tanTheta = 1.2 * f, theta = std::atan(tanTheta);
    const SlopeMotion sliding = onIncline(tanTheta, f, true);
    std::printf("block: stuck creep %.2e m, sliding acceleration error %+.2e\n", stuck.travelled,
                sliding.acceleration / (g * (std::sin(theta) - f * std::cos(theta))) - 1.0);
    EXPECT_NEAR(sliding.acceleration / (g * (std::sin(theta) - f * std::cos(theta))), 1.0, 0.01);
}

TEST(Incline, SphereRollsWithoutSlipBelowSevenHalvesFrictionAndSlipsAbove)
{
    const double f = 0.2, g = 9.81;
    {
        const double theta = std::atan(0.8 * 3.5 * f);
        const SlopeMotion rolling = onIncline(std::tan(theta), f, false);
        std::printf("sphere rolling: acceleration error %+.2e, slip velocity %.2e m/s\n",
                    rolling.acceleration / (5.0 / 7.0 * g * std::sin(theta)) - 1.0, rolling.slipVelocity);
        EXPECT_NEAR(rolling.acceleration / (5.0 / 7.0 * g * std::sin(theta)), 1.0, 0.01);
        EXPECT_LT(std::abs(rolling.slipVelocity), 1e-3 * 5.0 / 7.0 * g * std::sin(theta) * 4e-3);
    }
    {
        const double theta = std::atan(1.3 * 3.5 * f);
        const SlopeMotion slipping = onIncline(std::tan(theta), f, false);
        std::printf("sphere slipping: acceleration error %+.2e\n",
                    slipping.acceleration / (g * (std::sin(theta) - f * std::cos(theta))) - 1.0);
        EXPECT_NEAR(slipping.acceleration / (g * (std::sin(theta) - f * std::cos(theta))), 1.0, 0.01);
    }
}

} // namespace
} // namespace softgrain::dem

namespace softgrain::dem {
namespace {

// Reference: rigid-body dynamics of a sphere rolling without slip on a level plane against a
// constant rolling torque M = mu_r r m g: deceleration a = M / (r m (1 + I/(m r^2))) = 5/7 mu_r g.
// Tolerance: 1%.
TEST(RollingResistance, ConstantTorqueDeceleratesRollingSphereAtFiveSeventhsMuRG)
{
    const MaterialTable materials{test::particleMaterial()};
    const double radius = 2e-3, g = 9.81, muR = 0.1, speed = 0.1;
    ParticleData particles;
    particles.addSphere({0.0, 0.0, radius}, radius, 0, materials, 0, {speed, 0.0, 0.0});
    particles.setAngularVelocity(0, {0.0, speed / radius, 0.0}); // rolling: v = w r
    ContactModelSelection selection;
    selection.rolling = "constantTorque";
    const auto model = makeContactModel(selection, {{"restitution", 0.5}, {"friction", 0.5}, {"rollingFriction", muR}});
    DemSimulation sim(particles, materials, model, {5e-7, 0.1 * radius, {0.0, 0.0, -g}});
    sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0));
    sim.run(10000); // 5 ms: the first touch has settled
    const double v1 = sim.particles().vx[0], t1 = sim.time();
    sim.run(40000);
    const double deceleration = (v1 - sim.particles().vx[0]) / (sim.time() - t1);
    std::printf("rolling resistance: deceleration error %+.2e\n", deceleration / (5.0 / 7.0 * muR * g) - 1.0);
    EXPECT_NEAR(deceleration / (5.0 / 7.0 * muR * g), 1.0, 0.01);
}

// The paper's damping (F = -c m* v) has no closed-form restitution with Hertz; what must hold:
// no damping gives e = 1 (to 1e-6), and e falls as the rate c grows.
TEST(ViscousReducedMassDamping, RestitutionIsOneWithoutDampingAndFallsWithTheRate)
{
    const MaterialTable materials{test::particleMaterial()};
    const auto restitution = [&](double rate) {
        ContactModelSelection selection;
        selection.damping = "viscousReducedMass";
        selection.tangential = "none";
        const auto model = makeContactModel(selection, {{"normalDampingRate", rate}, {"tangentialDampingRate", rate}});
        ParticleData particles;
        particles.addSphere({0.0, 0.0, 2.001e-3}, 2e-3, 0, materials, 0, {0.0, 0.0, -1.0});
        DemSimulation sim(particles, materials, model, {1e-8, 2e-4, {}});
        sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0));
        while (sim.particles().vz[0] < 0.0 || sim.particles().z[0] < 2e-3)
            sim.step();
        return sim.particles().vz[0];
    };
    const double none = restitution(0.0), some = restitution(2e4), more = restitution(1e5);
    std::printf("viscousReducedMass: e = %.6f (c = 0), %.4f (c = 2e4 /s), %.4f (c = 1e5 /s)\n", none, some, more);
    EXPECT_NEAR(none, 1.0, 1e-6);
    EXPECT_LT(some, 0.99);
    EXPECT_LT(more, some);
    EXPECT_GT(more, 0.0);
}

} // namespace
} // namespace softgrain::dem
