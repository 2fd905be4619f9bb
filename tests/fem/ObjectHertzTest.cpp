// A rigid sphere pressed into the membrane material (fem::ObjectContact; fem::RigidObject, its
// motion prescribed; fem::ExplicitSolver held to rest), against Hertz's solution for a sphere on an
// elastic half-space: H. Hertz, "Ueber die Beruehrung fester elastischer Koerper", J. reine angew.
// Math. 92 (1882) 156-171; K. L. Johnson, Contact Mechanics (1985), Sec. 4.2, with the sphere
// rigid: at indentation d the force is F = (4/3) E* sqrt(R) d^(3/2) over a contact radius
// a = sqrt(R d), E* = E / (1 - nu^2).
//
// A 10 mm sphere into Neo-Hookean rubber (E = 1 MPa, nu = 0.3), frictionless, by d/R = 0.005 and
// 0.01 (a/R = 0.07 and 0.1); one quarter of the block, by symmetry. Measured: +0.31 % and +1.13 %,
// exponent log(F2/F1) / log(d2/d1) = 1.512. What makes them up, by runs of the same set-up with
// one thing changed: the block's finite size, about +0.8 a/L (+0.55 % and +0.8 % here: a block
// of 241 a_max instead of 102 gave -0.01 % and +0.66 %); the contact's own give, -0.25 % and -0.2 %
// (its penetration is 0.36 % and 0.27 % of d; half of it raised the forces by 0.13 % and 0.10 %);
// the mesh, the forces rising to +0.81 % and +1.44 % with the cells under the contact halved; and
// the material's nonlinearity at these strains (St Venant-Kirchhoff, with the same small-strain
// moduli, gives -2.3 % and -2.6 %). Tolerance: 3 % on each force, above the mesh-converged errors
// and 2.7 times the larger measured one; 0.03 on the exponent (measured 0.012 off 3/2).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>
#include <vector>

#include "fem/ExplicitSolver.hpp"
#include "fem/ObjectContact.hpp"
#include "fem/RigidObject.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::fem {
namespace {

constexpr double kYoung = 1e6, kPoisson = 0.3, kRadius = 0.01;
constexpr double kShallow = 0.005 * kRadius, kDeep = 0.01 * kRadius;   // the two indentations

// The reference, from the closed form alone.
double hertzForce(double depth)
{
    const double reducedModulus = kYoung / (1 - kPoisson * kPoisson);
    return 4.0 / 3.0 * reducedModulus * std::sqrt(kRadius) * std::pow(depth, 1.5);
}

// The octant x, y >= 0, z <= 0 of a block whose top face z = 0 the sphere presses at the origin:
// a cube of edge `cubeCells` cells of size `cell` at the origin, wrapped in shells that are copies
// of the cube's outer surface scaled by growth^k, so that the cells grow in all three directions
// at once, out to a cube of half-width >= `size`. (A tensor-product grading instead runs slabs of
// fine cells across the whole block: scaled to one step they outweighed the block a thousandfold,
// where these shells add 2.3 times its mass, and it took 3.7 times the steps to rest, on 2.2 times
// the cells.)
struct OctantBlock {
    mesh::HexMesh mesh;
    std::vector<std::int32_t> xSymmetry, ySymmetry, bottom;   // nodes on x = 0, y = 0, z = -halfWidth
    std::size_t cubeElements = 0;                              // the first elements: the cube
    double halfWidth = 0;
    double outerCell = 0;   // the outermost shell's smallest cell dimension
};

OctantBlock octantBlock(double cell, int cubeCells, double growth, double size)
{
    const int n = cubeCells;
    const double edge = n * cell;
    const int shells = int(std::ceil(std::log(size / edge) / std::log(growth)));
    OctantBlock block;
    mesh::HexMesh& m = block.mesh;
    const auto cubeNode = [n](int i, int j, int l) { return std::int32_t(i + (n + 1) * (j + (n + 1) * l)); };
    for (int l = 0; l <= n; ++l)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) m.nodes.push_back(Eigen::Vector3d(i * cell, j * cell, -l * cell));
    for (int l = 0; l < n; ++l)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)   // gmsh order: the deeper face (l + 1) first
                m.hexes.push_back({cubeNode(i, j, l + 1), cubeNode(i + 1, j, l + 1), cubeNode(i + 1, j + 1, l + 1), cubeNode(i, j + 1, l + 1),
                                   cubeNode(i, j, l), cubeNode(i + 1, j, l), cubeNode(i + 1, j + 1, l), cubeNode(i, j + 1, l)});
    block.cubeElements = m.hexes.size();

    // The cube's outer surface (faces x = edge, y = edge, z = -edge): its nodes and quadrilaterals.
    std::vector<std::int32_t> surface, surfaceIndex(m.nodes.size(), -1);
    std::vector<bool> onBottom;
    for (int l = 0; l <= n; ++l)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i)
                if (i == n || j == n || l == n) {
                    surfaceIndex[cubeNode(i, j, l)] = std::int32_t(surface.size());
                    surface.push_back(cubeNode(i, j, l));
                    onBottom.push_back(l == n);
                }
    std::vector<std::array<std::int32_t, 4>> quads;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            quads.push_back({cubeNode(n, a, b), cubeNode(n, a + 1, b), cubeNode(n, a + 1, b + 1), cubeNode(n, a, b + 1)});
            quads.push_back({cubeNode(a, n, b), cubeNode(a + 1, n, b), cubeNode(a + 1, n, b + 1), cubeNode(a, n, b + 1)});
            quads.push_back({cubeNode(a, b, n), cubeNode(a + 1, b, n), cubeNode(a + 1, b + 1, n), cubeNode(a, b + 1, n)});
        }
    const auto cubeNodes = std::int32_t(m.nodes.size()), surfaceNodes = std::int32_t(surface.size());
    for (int k = 1; k <= shells; ++k)
        for (const auto p : surface) m.nodes.push_back(std::pow(growth, k) * m.nodes[static_cast<std::size_t>(p)]);
    const auto shellNode = [&](std::int32_t p, int k) { return k == 0 ? p : cubeNodes + (k - 1) * surfaceNodes + surfaceIndex[p]; };
    for (int k = 0; k < shells; ++k)
        for (const auto& q : quads) {
            mesh::Hex hex{shellNode(q[0], k), shellNode(q[1], k), shellNode(q[2], k), shellNode(q[3], k),
                          shellNode(q[0], k + 1), shellNode(q[1], k + 1), shellNode(q[2], k + 1), shellNode(q[3], k + 1)};
            // The quadrilaterals' turn differs between the cube's faces: order each cell right-handed.
            const Eigen::Vector3d origin = m.nodes[static_cast<std::size_t>(hex[0])];
            const auto at = [&](int a) { return Eigen::Vector3d(m.nodes[static_cast<std::size_t>(hex[a])] - origin); };
            if (at(1).cross(at(3)).dot(at(4)) < 0) {
                std::swap(hex[1], hex[3]);
                std::swap(hex[5], hex[7]);
            }
            m.hexes.push_back(hex);
        }
    for (std::size_t v = 0; v < m.nodes.size(); ++v) {
        if (m.nodes.x[v] == 0) block.xSymmetry.push_back(std::int32_t(v));
        if (m.nodes.y[v] == 0) block.ySymmetry.push_back(std::int32_t(v));
    }
    for (std::size_t s = 0; s < surface.size(); ++s)
        if (onBottom[s]) block.bottom.push_back(shellNode(surface[s], shells));
    block.halfWidth = std::pow(growth, shells) * edge;
    block.outerCell = std::pow(growth, shells - 1) * std::min(cell, edge * (growth - 1));
    return block;
}

struct Indentation {
    double depth = 0, force = 0;   // the whole sphere's: four times the quarter's
    std::size_t contacts = 0;      // nodes of the quarter in contact
    double penetration = 0;        // the contact's largest, m
    std::int64_t steps = 0;        // of the ramp and the hold
    bool atRest = false;
};

// The sphere pressed stepwise to each depth, each time over `rampSteps` and then held until the
// out-of-balance force is below 1e-4 of the contact forces: the force at rest.
std::vector<Indentation> pressSphere(const OctantBlock& block, const std::vector<double>& depths)
{
    // Statics: the mass is free. Every cell is raised to the outermost cells' step (dynamic
    // relaxation's fictitious masses) and Underwood's adaptive damping takes the slowest mode
    // critically; a residual of 1e-4 leaves the force within 0.01 % of its value at 3e-5.
    SolverOptions options;
    const double pWave = kYoung * (1 - kPoisson) / ((1 + kPoisson) * (1 - 2 * kPoisson));
    options.massScalingTargetStep = block.outerCell / std::sqrt(pWave / options.density);
    options.adaptiveDamping = true;
    ExplicitSolver membrane(block.mesh, NeoHookean::fromYoungAndPoisson(kYoung, kPoisson), options);
    membrane.fixNodes(block.xSymmetry, {true, false, false});
    membrane.fixNodes(block.ySymmetry, {false, true, false});
    membrane.fixNodes(block.bottom);

    // Stiff enough that its give, p0 / k at Hertz's peak pressure p0 = 2 E* a / (pi R), is 0.4 % of
    // the smaller depth (less at the larger, as p0 / d falls with a): -0.25 % on the force.
    const double reducedModulus = kYoung / (1 - kPoisson * kPoisson);
    const double peakPressure = 2 * reducedModulus * std::sqrt(kRadius * kShallow) / (std::numbers::pi * kRadius);
    const ObjectContactLaw law{.normalStiffness = peakPressure / (0.004 * kShallow), .friction = 0, .dampingRatio = 0, .maxPenetration = 0.5 * kShallow};
    // The contact is given the cube's cells only, whose top the sphere presses: stepLimit() takes
    // the stiffest contact over every boundary node it is given, and over the whole block that is
    // the fixed corner at the foot of the axis (three large faces on an eighth of one outer cell),
    // which the sphere never reaches, with a 5.5 times shorter step.
    mesh::HexMesh underTheSphere;
    underTheSphere.nodes = block.mesh.nodes;
    underTheSphere.hexes.assign(block.mesh.hexes.begin(), block.mesh.hexes.begin() + std::ptrdiff_t(block.cubeElements));
    ObjectContact contact(underTheSphere, membrane.nodalMasses(), law);
    RigidObject sphere = RigidObject::solid(ObjectGeometry::sphere(kRadius), 7800, {0.0, 0.0, kRadius});
    sphere.motion = ObjectMotion::prescribed;   // placed by the test at every step
    const double dt = 0.9 * std::min(membrane.stableTimeStep(), contact.stepLimit());

    constexpr int rampSteps = 300, checkEvery = 100;
    constexpr std::int64_t maxHold = 20000;
    constexpr double tolerance = 1e-4;
    std::vector<Indentation> results;
    double depth = 0;
    for (const double target : depths) {
        const double start = depth;
        Indentation result{.depth = target};
        ObjectLoad load;
        for (std::int64_t s = 1; s <= rampSteps + maxHold; ++s) {
            // A smooth ramp: no node is struck deeper than the contact's maxPenetration.
            const double share = std::min(1.0, double(s) / rampSteps);
            const double next = start + (target - start) * 0.5 * (1 - std::cos(std::numbers::pi * share));
            sphere.state.velocity = {0.0, 0.0, -(next - depth) / dt};
            sphere.state.centre = {0.0, 0.0, kRadius - next};
            depth = next;
            load = contact.apply(sphere, membrane.positions(), membrane.velocities(), dt, membrane.nextStepLoads());
            membrane.step(dt);
            result.steps = s;
            if (s > rampSteps && s % checkEvery == 0 && membrane.outOfBalanceForce() < tolerance * membrane.externalForceNorm()) {
                result.atRest = true;
                break;
            }
        }
        result.force = 4 * load.force.z();
        result.contacts = load.contacts;
        result.penetration = load.largestPenetration;
        results.push_back(result);
    }
    return results;
}

} // namespace

// The mesh: cells of a_max / 5 (a_max the contact radius at the larger depth, 1 mm) in a cube of
// 1.4 a_max, shells growing by 1.1 out to a 102 a_max block (6,958 cells); bottom fixed, outer
// sides free. Shells growing by 1.05 gave the same forces within 0.01 %, and pressing straight to
// the larger depth the same force within 0.002 %.
TEST(ObjectHertz, ARigidSphereOnAnElasticHalfSpaceCarriesHertzsForce)
{
    const auto begin = std::chrono::steady_clock::now();
    const double largestContact = std::sqrt(kRadius * kDeep), cell = largestContact / 5;
    const OctantBlock block = octantBlock(cell, 7, 1.1, 100 * largestContact);
    const std::vector<Indentation> runs = pressSphere(block, {kShallow, kDeep});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::cout << "Hertz: " << block.mesh.hexes.size() << " cells, block " << block.halfWidth / largestContact << " a_max, " << seconds << " s\n";
    for (const Indentation& run : runs) {
        const double reference = hertzForce(run.depth), contactRadius = std::sqrt(kRadius * run.depth);
        std::cout << "  d/R " << run.depth / kRadius << " (a/cell " << contactRadius / cell << "): F " << run.force << " N against Hertz's "
                  << reference << " N, error " << run.force / reference - 1 << "; " << run.contacts << " nodes in contact, penetration "
                  << run.penetration / run.depth << " of d, " << run.steps << " steps" << (run.atRest ? "" : ", NOT at rest") << "\n";
        EXPECT_TRUE(run.atRest);
        EXPECT_LT(run.penetration, 0.01 * run.depth);   // the contact's give, well below 1 % of d
        EXPECT_NEAR(run.force, reference, 0.03 * reference);
    }
    const double exponent = std::log(runs[1].force / runs[0].force) / std::log(runs[1].depth / runs[0].depth);
    std::cout << "  exponent log(F2/F1)/log(d2/d1) = " << exponent << " against 3/2\n";
    EXPECT_NEAR(exponent, 1.5, 0.03);
}

// The same at the larger depth on a cube of 10 cells instead of 7 (a_max / 7.1 instead of a_max /
// 5; 14,500 cells): the force moves by +0.27 % (measured; by +0.30 % at a_max / 10, 29,204 cells).
// Tolerance 1 %.
TEST(ObjectHertz, RefiningTheMeshUnderTheSphereMovesTheForceLittle)
{
    const double contactRadius = std::sqrt(kRadius * kDeep), cube = 1.4 * contactRadius;
    const auto forceOn = [&](int cubeCells) {
        const OctantBlock block = octantBlock(cube / cubeCells, cubeCells, 1.1, 100 * contactRadius);
        const Indentation run = pressSphere(block, {kDeep}).front();
        EXPECT_TRUE(run.atRest);
        std::cout << "  " << block.mesh.hexes.size() << " cells, a/cell " << contactRadius * cubeCells / cube << ": F " << run.force
                  << " N (Hertz " << hertzForce(kDeep) << " N), " << run.steps << " steps\n";
        return run.force;
    };
    const double coarse = forceOn(7), fine = forceOn(10);
    std::cout << "Hertz mesh refinement: the force moves by " << fine / coarse - 1 << "\n";
    EXPECT_NEAR(fine, coarse, 0.01 * coarse);
}

} // namespace softgrain::fem
