// The force sweep: every pair of the neighbour list, every wall contact and the second
// half-kick, in one pass over the particles.
//
// The rows are visited in increasing order and each pair is added to both particles at once.
// Particle i's force is complete once row i is done (its other pairs come from rows i' < i,
// already done), so its wall contacts and half-kick follow at once, and nothing reads its state
// again in this sweep. Every particle's sum is one fixed chain, whatever the thread count: minus
// its pairs (i', i) in increasing i', then its own row in increasing partner, then its walls.
//
// Threads own contiguous blocks of rows [begin, end) of about equal work (updateSweepBlocks). A
// pair whose second particle lies in a later block (a cross pair) is computed beforehand by the
// owner of that particle, which puts it at the front of its chain in the order above and leaves
// the result, spring included, for the row's owner (crossPairs_). Each thread runs its rows that
// have no cross pair first, then waits at one barrier for the cross pairs of its last rows; it
// writes no particle outside its block, so there are no races and no per-pair buffers.
#include "dem/DemSimulation.hpp"

#include "dem/ContactKernel.hpp"
#include "dem/PairContact.hpp"
#include "dem/WallContactResponse.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>

namespace softgrain::dem {

void DemSimulation::updateSweepBlocks(std::size_t threads)
{
    // Equal shares of the estimated work, not of the particles: a settled bed's lower layers have
    // more pairs than its top, and only the particles near the walls have wall contacts (the
    // benchmark bed split by count: a sixth of the two threads' time went in waiting). Cost of a
    // row, in units of one listed pair: one for the particle's own integration and packing, one
    // per listed pair, one and a half per candidate plane.
    const std::size_t n = particles_.size();
    if (sweepBlocksBuild_ == neighbours_.buildCount() && sweepBlockStart_.size() == threads + 1 &&
        sweepBlockStart_.back() == n)
        return;
    const auto rowStart = neighbours_.rowStart();
    const auto cost = [&](std::size_t i) {
        return 1.0 + static_cast<double>(rowStart[i + 1] - rowStart[i]) +
               1.5 * std::popcount(planeCandidates_.empty() ? 0u : planeCandidates_[i]);
    };
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        total += cost(i);
    sweepBlockStart_.assign(threads + 1, n);
    sweepBlockStart_[0] = 0;
    double running = 0.0;
    std::size_t block = 1;
    for (std::size_t i = 0; i < n && block < threads; ++i) {
        running += cost(i);
        while (block < threads && running >= total * static_cast<double>(block) / static_cast<double>(threads))
            sweepBlockStart_[block++] = i + 1;
    }
    sweepBlocksBuild_ = neighbours_.buildCount();
}

std::pair<std::size_t, std::size_t> DemSimulation::sweepBlock(std::size_t thread, std::size_t threads) const
{
    // The blocks of equal work (updateSweepBlocks); equal counts if the team is not the size
    // they were made for.
    const std::size_t n = particles_.size();
    if (sweepBlockStart_.size() == threads + 1 && sweepBlockStart_.back() == n)
        return {sweepBlockStart_[thread], sweepBlockStart_[thread + 1]};
    return {n * thread / threads, n * (thread + 1) / threads};
}

// The sweep of one evaluation, for one set of contact sub-models: each stage below is a function
// named for what it does; runBlock strings them together for one thread's block of rows.
template <class Damping, class Tangential, class Rolling>
class ForceSweep {
public:
    ForceSweep(DemSimulation& dem, const Damping& damping, const Tangential& tangential, const Rolling& rolling,
               bool halfKickAfterwards)
        : dem_(dem), springStep_(halfKickAfterwards ? dem.settings_.timeStep : 0.0),
          pairContact_(dem.sweep_, dem.elasticity_, damping, tangential, rolling, springStep_),
          wallContact_(dem.elasticity_, damping, tangential, rolling, springStep_),
          rowStart_(dem.neighbours_.rowStart()), partner_(dem.neighbours_.partner()),
          history_(dem.neighbours_.contactHistory()), load_(dem.sweep_.load), motion_(dem.sweep_.motion),
          inertia_(dem.particles_.inertia), halfKickAfterwards_(halfKickAfterwards),
          halfStep_(0.5 * dem.settings_.timeStep), gravity_(dem.settings_.gravity),
          // The drag of setVelocityDrag, applied with the second half-kick (1: none).
          drag_(dem.velocityDrag_ > 0.0 ? std::exp(-dem.velocityDrag_ * dem.settings_.timeStep) : 1.0)
    {
    }

    // Thread `thread`'s share of the sweep in a team of `threads` (called inside the parallel
    // region: it holds the team's one barrier).
    void runBlock(std::size_t thread, std::size_t threads)
    {
        // Any split gives the same sums (see the top of this file).
        const auto [begin, end] = dem_.sweepBlock(thread, threads);
        WallContactScratch& scratch = dem_.scratch_[thread];
        if (threads > 1 && begin > 0)
            crossPairsInto(begin, end);
        // Rows before the first one with a partner in a later block read no cross pair, so they
        // run before the barrier: the thread that owns them does not wait while the next block's
        // thread computes the cross pairs.
        const std::size_t firstCrossRow = threads > 1 ? firstRowWithLaterPartner(begin, end) : end;
        sweepRows(begin, firstCrossRow, end, scratch);
        if (threads > 1) {
#pragma omp barrier
        }
        sweepRows(firstCrossRow, end, end, scratch);
    }

private:
    // The pairs (first, j) of earlier blocks' rows whose second particle j is in this block,
    // computed here and put at the front of j's chain; the row's owner reads them after the
    // barrier (crossPairs_, their springs included).
    void crossPairsInto(std::size_t begin, std::size_t end)
    {
        const auto transposedStart = dem_.neighbours_.transposedStart();
        const auto transposedPair = dem_.neighbours_.transposedPair();
        const auto transposedFirst = dem_.neighbours_.transposedFirst();
        for (std::size_t j = begin; j < end; ++j) {
            PackedLoad sum;
            for (std::size_t t = transposedStart[j]; t < transposedStart[j + 1]; ++t) {
                const auto first = static_cast<std::size_t>(transposedFirst[t]);
                if (first >= begin)
                    break; // the rest are this block's own rows (increasing first)
                const std::size_t k = transposedPair[t];
                DemSimulation::CrossPair& c = dem_.crossPairs_[k];
                c.shear = history_[k]; // the row's owner stores it after the barrier
                c.touching = pairContact_(pairContact_.row(first), j, c.shear, c.result);
                if (c.touching) {
                    sum.force -= c.result.force;
                    sum.torque += c.result.torqueSecond;
                }
            }
            load_[j] = sum;
        }
    }

    // The first row of [begin, end) with a partner beyond end (rows are sorted by partner: a
    // row's last partner is its largest); end if none.
    [[nodiscard]] std::size_t firstRowWithLaterPartner(std::size_t begin, std::size_t end) const
    {
        for (std::size_t i = begin; i < end; ++i)
            if (rowStart_[i + 1] > rowStart_[i] && static_cast<std::size_t>(partner_[rowStart_[i + 1] - 1]) >= end)
                return i;
        return end;
    }

    // Rows [from, to) of a block ending at blockEnd: each particle's pairs, walls and half-kick.
    void sweepRows(std::size_t from, std::size_t to, std::size_t blockEnd, WallContactScratch& scratch)
    {
        for (std::size_t i = from; i < to; ++i) {
            const RowParticle a = pairContact_.row(i);
            PackedLoad sum = rowPairs(i, a, blockEnd);
            planeContacts(i, a, sum);
            membraneContacts(i, a, sum, scratch);
            // The packed records hold the state (no later row reads particle i); ParticleData
            // is written from them when asked (syncParticles).
            load_[i] = sum;
            if (halfKickAfterwards_)
                secondHalfKick(i, a, sum);
        }
    }

    // Particle i's load from the rows before it, plus its own row's pairs (each also added,
    // with the opposite sign, to its partner); the cross pairs were computed by their partner's
    // thread.
    [[gnu::always_inline]] inline PackedLoad rowPairs(std::size_t i, const RowParticle& a, std::size_t blockEnd)
    {
        PackedLoad sum = load_[i];
        for (std::size_t k = rowStart_[i]; k < rowStart_[i + 1]; ++k) {
            const auto j = static_cast<std::size_t>(partner_[k]);
            if (j >= blockEnd) {
                const DemSimulation::CrossPair& c = dem_.crossPairs_[k];
                history_[k] = c.shear;
                if (c.touching) {
                    sum.force += c.result.force;
                    sum.torque += c.result.torqueFirst;
                }
                continue;
            }
            PairResult r;
            if (!pairContact_(a, j, history_[k], r))
                continue;
            sum.force += r.force;
            sum.torque += r.torqueFirst;
            load_[j].force -= r.force;
            load_[j].torque += r.torqueSecond;
        }
        return sum;
    }

    // The planes within reach at the last rebuild; one bit per plane marks a live spring, so that
    // particles away from the planes touch no spring memory.
    [[gnu::always_inline]] inline void planeContacts(std::size_t i, const RowParticle& a, PackedLoad& sum)
    {
        const std::uint32_t candidates = dem_.planeCandidates_[i];
        if (candidates == 0)
            return;
        std::uint32_t touching = dem_.planeTouching_[i];
        for (std::uint32_t left = candidates; left != 0; left &= left - 1) {
            const auto w = static_cast<std::size_t>(std::countr_zero(left));
            const PlaneWall& plane = dem_.planes_[w];
            const std::uint32_t bit = std::uint32_t{1} << w;
            const double gap = plane.signedDistance(a.position);
            if (gap >= a.radius) {
                if (touching & bit) {
                    dem_.planeShear_[w][i] = {};
                    touching &= ~bit;
                }
                continue;
            }
            touching |= bit;
            wallContact_(a, {plane.normal, a.radius - gap, plane.velocity, plane.material, 0.0}, dem_.planeShear_[w][i], sum);
        }
        dem_.planeTouching_[i] = touching;
    }

    // The triangulated walls: contacts found, answered, and each contact's force kept for the
    // wall's node reactions (accumulateNodeReactions, after the sweep).
    [[gnu::always_inline]] inline void membraneContacts(std::size_t i, const RowParticle& a, PackedLoad& sum,
                                                        WallContactScratch& scratch)
    {
        for (auto& mesh : dem_.meshes_) {
            TriangulatedWall& wall = mesh.wall;
            wall.updateContacts(i, a.position, a.radius, scratch);
            for (auto& contact : wall.contactsOf(i))
                contact.force = wallContact_(
                    a, {contact.normal, contact.overlap, wall.velocityAt(contact), wall.material(), wall.mobilityAt(contact)},
                    contact.shear, sum);
        }
    }

    // The second half-kick of velocity Verlet (and the drag), as soon as particle i's load is
    // complete.
    [[gnu::always_inline]] inline void secondHalfKick(std::size_t i, const RowParticle& a, const PackedLoad& sum)
    {
        const double overMass = halfStep_ / a.mass, overInertia = halfStep_ / inertia_[i];
        PackedMotion& m = motion_[i];
        m.vx = (a.velocity.x + (overMass * sum.force.x + halfStep_ * gravity_.x)) * drag_;
        m.vy = (a.velocity.y + (overMass * sum.force.y + halfStep_ * gravity_.y)) * drag_;
        m.vz = (a.velocity.z + (overMass * sum.force.z + halfStep_ * gravity_.z)) * drag_;
        m.wx = (a.angularVelocity.x + overInertia * sum.torque.x) * drag_;
        m.wy = (a.angularVelocity.y + overInertia * sum.torque.y) * drag_;
        m.wz = (a.angularVelocity.z + overInertia * sum.torque.z) * drag_;
    }

    DemSimulation& dem_;
    double springStep_; // the tangential springs advance by v_t dt only in a step's force pass
    PairContact<Damping, Tangential, Rolling> pairContact_;
    WallContactResponse<Damping, Tangential, Rolling> wallContact_;
    std::span<const std::size_t> rowStart_;
    std::span<const int> partner_;
    std::span<Vec3> history_;
    std::span<PackedLoad> load_;
    std::span<PackedMotion> motion_;
    std::span<const double> inertia_;
    bool halfKickAfterwards_;
    double halfStep_;
    Vec3 gravity_;
    double drag_;
};

void DemSimulation::evaluateForces(bool halfKickAfterwards, std::optional<bool> particlesBeyondSkin,
                                   bool loadsCleared)
{
    // 1. Loads cleared (unless the first half-step just did), the contact search brought up to
    //    date, the thread blocks of equal work.
    const std::size_t n = particles_.size();
    const bool threaded = n >= settings_.minimumParticlesForThreads;
    if (!loadsCleared) {
        ensurePacked();
        const std::span<PackedLoad> cleared = sweep_.load;
#pragma omp parallel for schedule(static) if (threaded)
        for (std::size_t i = 0; i < n; ++i)
            cleared[i] = {};
    }
    updateContactSearch(particlesBeyondSkin);
    const std::size_t pairs = neighbours_.partner().size();
    if (threaded && omp_get_max_threads() > 1 && crossPairs_.size() < pairs)
        crossPairs_.resize(pairs);
    if (threaded && omp_get_max_threads() > 1)
        updateSweepBlocks(static_cast<std::size_t>(omp_get_max_threads()));
    scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));

    // 2. The sweep. The tangential springs advance by v_t dt only in a step's force pass: an
    //    evaluation outside a step (computeForces: the forces of a state, before the first kick)
    //    reads them. Advancing them there too loaded every spring touched at the start by one
    //    step more than the motion had, and each further call by one more (LAMMPS' setup pass
    //    likewise leaves the shear history alone).
    withSubModels(model_, [&](const auto& damping, const auto& tangential, const auto& rolling) {
        ForceSweep sweep(*this, damping, tangential, rolling, halfKickAfterwards);
#pragma omp parallel if (threaded)
        sweep.runBlock(static_cast<std::size_t>(omp_get_thread_num()), static_cast<std::size_t>(omp_get_num_threads()));
    });

    // 3. The membrane walls' node reactions from their contacts' forces.
    for (auto& mesh : meshes_)
        mesh.wall.accumulateNodeReactions();
    forcesCurrent_ = true;
    particlesCurrent_ = false; // the loads (and velocities) are new in the packed records only
}

} // namespace softgrain::dem
