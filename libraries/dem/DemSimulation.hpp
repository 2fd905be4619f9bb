#pragma once
// The DEM system: particles, materials, contact model, walls, neighbour list and the
// velocity-Verlet step. This is what the packing utility and the coupled solver drive:
//
//   DemSimulation dem(particles, materials, makeContactModel(selection, coefficients), settings);
//   auto& membrane = dem.triangulatedWall(dem.addTriangulatedWall(TriangulatedWall(x, y, z, tris, m)));
//   loop: membrane.setNodePositions(...); membrane.setNodeVelocities(...);   // from the FE step
//         dem.step();                                                         // one DEM step
//         membrane.nodeForceX() ...                                           // reactions for the FE
//
// Forces are computed in parallel (OpenMP): one sweep over the neighbour rows adds each pair to
// both particles, every particle's sum in one fixed order whatever the thread count (results are
// bitwise independent of it), then each particle's wall contacts and velocity half-kick follow
// in the same sweep (ForceSweep.cpp explains the order and the thread blocks). The step works on
// packed per-particle records (DemStep.cpp); particles() hands out ParticleData brought up to date.
#include "dem/ContactModel.hpp"
#include "dem/DemState.hpp"
#include "dem/EffectiveProperties.hpp"
#include "dem/Material.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/PairContact.hpp"
#include "dem/ParticleData.hpp"
#include "dem/PlaneWall.hpp"
#include "dem/RadiusGrowth.hpp"
#include "dem/TriangulatedWall.hpp"
#include "dem/Vec3.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace softgrain::dem {

// Both modes now run the same thread-count independent sweep (it is no slower than the former
// unordered direct sum); `direct` is kept so that existing settings still parse.
enum class ForceAccumulation { deterministic, direct };

// How a triangulated wall moves during step(): not at all by itself (fixed, or moved by the
// caller with setNodePositions, as the coupling does), or with its node velocities.
enum class WallMotion { external, nodeVelocities };

struct DemSettings {
    double timeStep = 1e-6; // s
    double skin = 0.0;      // neighbour-list skin, m (e.g. 0.1 to 0.2 of the smallest diameter)
    Vec3 gravity;           // m/s^2
    ForceAccumulation accumulation = ForceAccumulation::deterministic;
    // Below this many particles the loops run on one thread: waking threads costs more than a
    // small scene's whole step (and oversubscribed cores make it far worse).
    std::size_t minimumParticlesForThreads = 2000;
};

template <class Damping, class Tangential, class Rolling>
class ForceSweep; // ForceSweep.cpp: one evaluation's sweep, stage by stage

class DemSimulation {
public:
    DemSimulation(ParticleData particles, MaterialTable materials, ContactModel model, DemSettings settings);

    // The particles, brought up to date first. While the simulation steps, the positions,
    // velocities, forces and torques live in the packed records of the force sweep
    // (PairContact.hpp), and ParticleData is written from them only when someone asks: a step
    // that also kept twelve struct-of-arrays columns current moved twice the bytes (the settling
    // benchmark: 0.87 of the CPU time without them). The non-const access may change anything
    // (velocities, radii, appended particles), so the next step packs from ParticleData again:
    // take it once, not every step. Neither is safe against a step() running at the same time.
    [[nodiscard]] ParticleData& particles()
    {
        syncParticles();
        packedCurrent_ = false;
        return particles_;
    }
    [[nodiscard]] const ParticleData& particles() const
    {
        syncParticles();
        return particles_;
    }
    [[nodiscard]] const MaterialTable& materials() const { return materials_; }
    [[nodiscard]] const DemSettings& settings() const { return settings_; }
    [[nodiscard]] double time() const { return time_; }
    void setTimeStep(double dt) { settings_.timeStep = dt; }
    void setGravity(const Vec3& g) { settings_.gravity = g; }
    // Viscous drag on every particle, rate in 1/s: at the end of each step the velocities and
    // angular velocities are multiplied by exp(-rate dt) (the coupling's quasi-static damping;
    // 0 = none). Inside the step, so that the caller need not change the particles every step.
    void setVelocityDrag(double rate);
    // Switches the contact law between steps (e.g. frictionless while packing, then frictional);
    // tangential springs are kept.
    void setContactModel(ContactModel model) { model_ = std::move(model); }
    [[nodiscard]] const ContactModel& contactModel() const { return model_; }

    std::size_t addPlaneWall(const PlaneWall& wall);
    std::size_t addTriangulatedWall(TriangulatedWall wall, WallMotion motion = WallMotion::external);
    [[nodiscard]] PlaneWall& planeWall(std::size_t index) { return planes_[index]; }
    [[nodiscard]] TriangulatedWall& triangulatedWall(std::size_t index) { return meshes_[index].wall; }
    [[nodiscard]] std::size_t planeWallCount() const { return planes_.size(); }
    [[nodiscard]] std::size_t triangulatedWallCount() const { return meshes_.size(); }

    void setRadiusGrowth(RadiusGrowth growth) { growth_.emplace(std::move(growth)); }

    // One velocity-Verlet step of settings().timeStep.
    void step();
    void run(std::size_t steps);
    // Forces and torques on every particle (and wall node reactions) at the current state.
    void computeForces();

    // Restart (DemState.cpp): the whole evolving state, and back. After restoreState the next
    // step() continues exactly as the run that saved it.
    [[nodiscard]] DemState saveState() const;
    void restoreState(const DemState& state);

    [[nodiscard]] const NeighbourList& neighbourList() const { return neighbours_; }
    // Normal elastic (Hertz) energy stored in all current contacts, J; with a chamber id, in the
    // contacts of that chamber's particles (a pair counted once, as its first particle's).
    [[nodiscard]] double contactElasticEnergy(std::optional<int> chamber = std::nullopt) const;
    [[nodiscard]] std::size_t particleContactCount() const;
    // The particles' equilibrium (forceBalance): the norm of their net forces (contacts and
    // weight; the drag is velocity's and vanishes at rest) against the norm of each particle's
    // sum of elastic (Hertz) normal contact force magnitudes, walls included, and its weight. A
    // particle touching nothing with gravity off is at rest (a rattler). The net forces are means
    // over the steps since the mark before the last markForceWindow(), from each particle's
    // momentum balance m (dv + drag dx) / dt: a stiff contact's vibration carries large forces
    // with little energy and averages out, a drift does not. Before any step of the window, the
    // current forces.
    void markForceWindow();
    // The longest step at which a deformable wall's nodes stay stable against the current
    // contacts of triangulated wall `index`: min over contacts of 2 / sqrt(k mobility), k = 2 E*
    // sqrt(r delta) the Hertz law's normal tangent stiffness and mobility the wall's at the
    // contact point (TriangulatedWall::mobilityAt). The wall moves once per coupling cycle, so it
    // is the coupling step this limits; infinity without contacts or node masses.
    [[nodiscard]] double wallContactStepLimit(std::size_t index) const;
    struct ForceBalance {
        double net = 0, contact = 0;
        [[nodiscard]] double relative() const { return contact > 0 ? net / contact : 0.0; }
    };
    [[nodiscard]] ForceBalance forceBalance() const;

private:
    template <class Damping, class Tangential, class Rolling>
    friend class ForceSweep;
    // Calls visit(i, j, elasticity, effectiveRadius, overlap) for every touching pair (j: the
    // other particle) and every particle touching a wall (j: std::nullopt), from the current
    // positions: the elastic normal (Hertz) contacts that contactElasticEnergy and forceBalance
    // sum.
    template <class Visit>
    void forEachNormalContact(const ParticleData& p, Visit&& visit) const;
    struct MeshWall {
        TriangulatedWall wall;
        WallMotion motion;
    };
    // Rebuilds the neighbour list and wall candidates when needed; particlesBeyondSkin is the
    // particles' part of that test when the caller has made it (firstHalfStep).
    void updateContactSearch(std::optional<bool> particlesBeyondSkin = std::nullopt);
    // Velocity half-kick and drift of every particle in the packed records, their loads cleared
    // for the sweep, and (with checkNeighbourList) whether some particle moved or grew beyond its
    // share of the skin.
    bool firstHalfStep(bool checkNeighbourList);
    // Whether some particle has moved or grown beyond its share of the skin (packed records).
    [[nodiscard]] bool packedBeyondSkin() const;
    // Forces, torques and wall reactions (ForceSweep.cpp); with halfKickAfterwards each particle
    // also gets the second half-kick of velocity Verlet (and the drag) as soon as its force is
    // complete. loadsCleared: firstHalfStep has just cleared the packed loads.
    void evaluateForces(bool halfKickAfterwards, std::optional<bool> particlesBeyondSkin = std::nullopt,
                        bool loadsCleared = false);
    // The packed records from ParticleData, if ParticleData was handed out for change since.
    void ensurePacked();
    // ParticleData from the packed records, if a step has moved them on since.
    void syncParticles() const;
    // The first row of each thread's block in the force sweep, for this many threads.
    void updateSweepBlocks(std::size_t threads);
    // Thread `thread`'s rows [first, second) of the sweep in a team of `threads`; the first
    // half-step uses the same split, so that each thread kicks the records it swept last.
    [[nodiscard]] std::pair<std::size_t, std::size_t> sweepBlock(std::size_t thread, std::size_t threads) const;

    // mutable: a cache of the packed records' state, filled by syncParticles() on const access.
    mutable ParticleData particles_;
    mutable bool particlesCurrent_ = true; // particles_ holds the current state
    bool packedCurrent_ = false;           // sweep_ holds it (positions, velocities, forces)
    MaterialTable materials_;
    ContactModel model_;
    DemSettings settings_;
    PairElasticityTable elasticity_;
    NeighbourList neighbours_;
    std::vector<PlaneWall> planes_;
    std::vector<std::vector<Vec3>> planeShear_; // [plane][particle]
    std::vector<std::uint32_t> planeTouching_;  // bit w: particle touches plane w
    std::vector<std::uint32_t> planeCandidates_; // bit w: plane w within radius + skin at the last build
    std::vector<PlaneWall> planesAtBuild_;
    std::vector<MeshWall> meshes_;
    std::optional<RadiusGrowth> growth_;
    // A pair whose particles lie in two threads' blocks, computed by the second one's thread.
    struct CrossPair {
        PairResult result;
        Vec3 shear; // the pair's spring after this step
        bool touching = false;
    };
    std::vector<CrossPair> crossPairs_; // indexed by pair; only the cross pairs are written
    std::vector<std::size_t> sweepBlockStart_; // [thread]: first row of its block; back() = particles
    std::size_t sweepBlocksBuild_ = 0;         // the neighbour-list build they were made for
    SweepParticles sweep_;              // the particles' stepping state, packed for the force sweep
    std::vector<WallContactScratch> scratch_; // one per thread
    double time_ = 0.0;
    double velocityDrag_ = 0.0; // 1/s
    // The last two marks (as fem ExplicitSolver's residual window): the mean runs from the older.
    struct ForceWindow { double time = 0; std::vector<Vec3> position, velocity; } forceWindow_, newerForceWindow_;
    bool forcesCurrent_ = false;
    bool contactSearchStale_ = true;
};

} // namespace softgrain::dem
