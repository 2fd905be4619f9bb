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

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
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

void DemSimulation::evaluateForces(bool halfKickAfterwards, std::optional<bool> particlesBeyondSkin,
                                   bool loadsCleared)
{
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
    const double dt = settings_.timeStep;
    // The tangential springs advance by v_t dt only in a step's force pass: an evaluation
    // outside a step (computeForces: the forces of a state, before the first kick) reads them.
    // Advancing them there too loaded every spring touched at the start by one step more than
    // the motion had, and each further call by one more (LAMMPS' setup pass likewise leaves
    // the shear history alone).
    const double springStep = halfKickAfterwards ? dt : 0.0;
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    const auto history = neighbours_.contactHistory();
    const std::span<PackedLoad> load = sweep_.load;
    const std::span<PackedMotion> motion = sweep_.motion;
    if (threaded && omp_get_max_threads() > 1 && crossPairs_.size() < partner.size())
        crossPairs_.resize(partner.size());
    if (threaded && omp_get_max_threads() > 1)
        updateSweepBlocks(static_cast<std::size_t>(omp_get_max_threads()));
    scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    const std::span<const double> inertia = particles_.inertia;
    // The drag of setVelocityDrag, applied with the second half-kick (1: none).
    const double drag = velocityDrag_ > 0.0 ? std::exp(-velocityDrag_ * dt) : 1.0;

    withSubModels(model_, [&](const auto& damping, const auto& tangential, const auto& rolling) {
        const PairContact pairContact(sweep_, elasticity_, damping, tangential, rolling, springStep);

        // Wall contacts of particle a (index i), added to its force and torque.
        const auto wallContacts = [&](std::size_t i, const RowParticle& a, Vec3& force, Vec3& torque,
                                      WallContactScratch& scratch) {
            const auto respond = [&](const Vec3& normal, double overlap, const Vec3& wallVelocity, int wallMaterial,
                                     double wallMobility, Vec3& shear) {
                ContactPoint c;
                c.normal = normal;
                c.overlap = overlap;
                // The contact point is on the wall surface; the wall is a sphere of infinite
                // radius, R* = r. A fixed wall is infinitely heavy, m* = m; a membrane is not: its
                // nodes are lighter than a large particle, and damping calibrated on the particle's
                // mass alone, applied to them, is more than their step can integrate (c dt / m_node
                // above 2: an 8 mm particle on 2 mm membrane elements inverted one).
                const double arm = std::max(a.radius - overlap, 0.0);
                c.relativeVelocity = a.velocity - arm * cross(a.angularVelocity, normal) - wallVelocity;
                c.relativeAngularVelocity = a.angularVelocity;
                c.effectiveRadius = a.radius;
                c.effectiveMass = a.mass / (1.0 + a.mass * wallMobility);
                const ContactResponse response =
                    hertzMindlin(damping, tangential, rolling, elasticity_(a.material, wallMaterial), c, shear, springStep);
                force += response.force;
                torque += -arm * cross(normal, response.tangentialForce) + response.rollingTorque;
                return response.force;
            };
            // Only the planes within reach at the last rebuild are tested, and one bit per plane
            // marks a live spring, so that particles away from the planes touch no spring memory.
            const std::uint32_t candidates = planeCandidates_[i];
            if (candidates != 0) {
                std::uint32_t touching = planeTouching_[i];
                for (std::uint32_t left = candidates; left != 0; left &= left - 1) {
                    const auto w = static_cast<std::size_t>(std::countr_zero(left));
                    const PlaneWall& plane = planes_[w];
                    const std::uint32_t bit = std::uint32_t{1} << w;
                    const double gap = plane.signedDistance(a.position);
                    if (gap >= a.radius) {
                        if (touching & bit) {
                            planeShear_[w][i] = {};
                            touching &= ~bit;
                        }
                        continue;
                    }
                    touching |= bit;
                    respond(plane.normal, a.radius - gap, plane.velocity, plane.material, 0.0, planeShear_[w][i]);
                }
                planeTouching_[i] = touching;
            }
            for (auto& mesh : meshes_) {
                mesh.wall.updateContacts(i, a.position, a.radius, scratch);
                for (auto& contact : mesh.wall.contactsOf(i))
                    contact.force = respond(contact.normal, contact.overlap, mesh.wall.velocityAt(contact),
                                            mesh.wall.material(), mesh.wall.mobilityAt(contact), contact.shear);
            }
        };

        const double halfStep = 0.5 * dt;
        const Vec3 gravity = settings_.gravity;

#pragma omp parallel if (threaded)
        {
            const auto threads = static_cast<std::size_t>(omp_get_num_threads());
            const auto thread = static_cast<std::size_t>(omp_get_thread_num());
            // Any split gives the same sums (see the top of this file).
            const auto [begin, end] = sweepBlock(thread, threads);
            WallContactScratch& scratch = scratch_[thread];
            if (threads > 1) {
                // The cross pairs into this block, at the front of each particle's chain.
                const auto transposedStart = neighbours_.transposedStart();
                const auto transposedPair = neighbours_.transposedPair();
                const auto transposedFirst = neighbours_.transposedFirst();
                for (std::size_t j = begin; j < end && begin > 0; ++j) {
                    Vec3 force, torque;
                    for (std::size_t t = transposedStart[j]; t < transposedStart[j + 1]; ++t) {
                        const auto first = static_cast<std::size_t>(transposedFirst[t]);
                        if (first >= begin)
                            break; // the rest are this block's own rows (increasing first)
                        const std::size_t k = transposedPair[t];
                        CrossPair& c = crossPairs_[k];
                        c.shear = history[k]; // the row's owner stores it after the barrier
                        c.touching = pairContact(pairContact.row(first), j, c.shear, c.result);
                        if (c.touching) {
                            force -= c.result.force;
                            torque += c.result.torqueSecond;
                        }
                    }
                    load[j] = {force, torque};
                }
            }
            // Rows before the first one with a partner in a later block read no cross pair, so
            // they run before the barrier: the thread that owns them does not wait while the
            // next block's thread computes the cross pairs (rows are sorted by partner: a row's
            // last partner is its largest).
            std::size_t firstCrossRow = end;
            if (threads > 1)
                for (std::size_t i = begin; i < end; ++i)
                    if (rowStart[i + 1] > rowStart[i] && static_cast<std::size_t>(partner[rowStart[i + 1] - 1]) >= end) {
                        firstCrossRow = i;
                        break;
                    }
            const auto sweepRows = [&](std::size_t from, std::size_t to) {
                for (std::size_t i = from; i < to; ++i) {
                    const RowParticle a = pairContact.row(i);
                    Vec3 force = load[i].force, torque = load[i].torque; // from earlier rows
                    for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
                        const auto j = static_cast<std::size_t>(partner[k]);
                        if (j >= end) {
                            const CrossPair& c = crossPairs_[k];
                            history[k] = c.shear;
                            if (c.touching) {
                                force += c.result.force;
                                torque += c.result.torqueFirst;
                            }
                            continue;
                        }
                        PairResult r;
                        if (!pairContact(a, j, history[k], r))
                            continue;
                        force += r.force;
                        torque += r.torqueFirst;
                        load[j].force -= r.force;
                        load[j].torque += r.torqueSecond;
                    }
                    wallContacts(i, a, force, torque, scratch);
                    // The packed records hold the state (no later row reads particle i);
                    // ParticleData is written from them when asked (syncParticles).
                    load[i] = {force, torque};
                    if (halfKickAfterwards) {
                        // The second half-kick of velocity Verlet, as soon as the force is complete.
                        const double overMass = halfStep / a.mass, overInertia = halfStep / inertia[i];
                        PackedMotion& m = motion[i];
                        m.vx = (a.velocity.x + (overMass * force.x + halfStep * gravity.x)) * drag;
                        m.vy = (a.velocity.y + (overMass * force.y + halfStep * gravity.y)) * drag;
                        m.vz = (a.velocity.z + (overMass * force.z + halfStep * gravity.z)) * drag;
                        m.wx = (a.angularVelocity.x + overInertia * torque.x) * drag;
                        m.wy = (a.angularVelocity.y + overInertia * torque.y) * drag;
                        m.wz = (a.angularVelocity.z + overInertia * torque.z) * drag;
                    }
                }
            };
            sweepRows(begin, firstCrossRow);
            if (threads > 1) {
#pragma omp barrier
            }
            sweepRows(firstCrossRow, end);
        }
    });

    for (auto& mesh : meshes_)
        mesh.wall.accumulateNodeReactions();
    forcesCurrent_ = true;
    particlesCurrent_ = false; // the loads (and velocities) are new in the packed records only
}

} // namespace softgrain::dem
