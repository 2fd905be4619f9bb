// The force sweep: every pair of the neighbour list, every wall contact and the second
// half-kick, in one pass over the particles.
//
// The rows are visited in increasing order and each pair is added to both particles at once.
// Particle i's force is complete once row i is done (its other pairs come from rows i' < i,
// already done), so its wall contacts and half-kick follow at once, and nothing reads its state
// again in this sweep. Every particle's sum is one fixed chain, whatever the thread count: minus
// its pairs (i', i) in increasing i', then its own row in increasing partner, then its walls.
//
// Threads own contiguous blocks of rows [begin, end). A pair whose second particle lies in a
// later block (a cross pair) is computed beforehand by the owner of that particle, which puts it
// at the front of its chain in the order above and leaves the result, spring included, for the
// row's owner (crossPairs_). After a barrier each thread runs its own rows and writes no
// particle outside its block, so there are no races and no per-pair buffers for the others.
#include "dem/DemSimulation.hpp"

#include "dem/ContactKernel.hpp"
#include "dem/PairContact.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <span>

namespace softgrain::dem {

void DemSimulation::packForSweep(bool threaded)
{
    // Short loops of few arrays each (see firstHalfStep).
    const ParticleData& p = particles_;
    const std::size_t n = p.size();
    sweep_.position.resize(n);
    sweep_.motion.resize(n);
    sweep_.load.resize(n);
    const std::span<PackedPosition> position = sweep_.position;
    const std::span<PackedMotion> motion = sweep_.motion;
    const std::span<PackedLoad> load = sweep_.load;
#pragma omp parallel if (threaded)
    {
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            position[i] = {p.x[i], p.y[i], p.z[i], p.radius[i]};
            load[i] = {};
        }
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            motion[i].vx = p.vx[i];
            motion[i].vy = p.vy[i];
            motion[i].vz = p.vz[i];
            motion[i].mass = p.mass[i];
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            motion[i].wx = p.wx[i];
            motion[i].wy = p.wy[i];
            motion[i].wz = p.wz[i];
            motion[i].material = p.material[i];
        }
    }
}

void DemSimulation::evaluateForces(bool halfKickAfterwards, std::optional<bool> particlesBeyondSkin)
{
    updateContactSearch(particlesBeyondSkin);
    ParticleData& p = particles_;
    const std::size_t n = p.size();
    const double dt = settings_.timeStep;
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    const auto history = neighbours_.contactHistory();
    const bool threaded = n >= settings_.minimumParticlesForThreads;
    packForSweep(threaded);
    const std::span<PackedLoad> load = sweep_.load;
    const std::span<PackedMotion> motion = sweep_.motion;
    if (threaded && omp_get_max_threads() > 1 && crossPairs_.size() < partner.size())
        crossPairs_.resize(partner.size());
    scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    // Local views: the sweep writes through them, and plain spans let the compiler keep the
    // array addresses in registers.
    const std::span<double> fx = p.fx, fy = p.fy, fz = p.fz, tx = p.tx, ty = p.ty, tz = p.tz;
    const std::span<double> vx = p.vx, vy = p.vy, vz = p.vz, wx = p.wx, wy = p.wy, wz = p.wz;
    const std::span<const double> inertia = p.inertia;

    withSubModels(model_, [&](const auto& damping, const auto& tangential, const auto& rolling) {
        const PairContact pairContact(sweep_, elasticity_, damping, tangential, rolling, dt);

        // Wall contacts of particle a (index i), added to its force and torque.
        const auto wallContacts = [&](std::size_t i, const RowParticle& a, Vec3& force, Vec3& torque,
                                      WallContactScratch& scratch) {
            const auto respond = [&](const Vec3& normal, double overlap, const Vec3& wallVelocity, int wallMaterial,
                                     Vec3& shear) {
                ContactPoint c;
                c.normal = normal;
                c.overlap = overlap;
                // The contact point is on the wall surface; the wall is a sphere of infinite
                // radius and infinite mass: R* = r, m* = m.
                const double arm = std::max(a.radius - overlap, 0.0);
                c.relativeVelocity = a.velocity - arm * cross(a.angularVelocity, normal) - wallVelocity;
                c.relativeAngularVelocity = a.angularVelocity;
                c.effectiveRadius = a.radius;
                c.effectiveMass = a.mass;
                const ContactResponse response =
                    hertzMindlin(damping, tangential, rolling, elasticity_(a.material, wallMaterial), c, shear, dt);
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
                    respond(plane.normal, a.radius - gap, plane.velocity, plane.material, planeShear_[w][i]);
                }
                planeTouching_[i] = touching;
            }
            for (auto& mesh : meshes_) {
                mesh.wall.updateContacts(i, a.position, a.radius, scratch);
                for (auto& contact : mesh.wall.contactsOf(i))
                    contact.force = respond(contact.normal, contact.overlap, mesh.wall.velocityAt(contact),
                                            mesh.wall.material(), contact.shear);
            }
        };

        const double halfStep = 0.5 * dt;
        const Vec3 gravity = settings_.gravity;

#pragma omp parallel if (threaded)
        {
            const auto threads = static_cast<std::size_t>(omp_get_num_threads());
            const auto thread = static_cast<std::size_t>(omp_get_thread_num());
            const std::size_t begin = n * thread / threads, end = n * (thread + 1) / threads;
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
#pragma omp barrier
            }
            for (std::size_t i = begin; i < end; ++i) {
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
                // Results go to the packed copies first (lines already in cache; no later row
                // reads particle i) and to ParticleData in the short loops below.
                load[i] = {force, torque};
                if (halfKickAfterwards) {
                    // The second half-kick of velocity Verlet, as soon as the force is complete.
                    const double overMass = halfStep / a.mass, overInertia = halfStep / inertia[i];
                    PackedMotion& m = motion[i];
                    m.vx = a.velocity.x + (overMass * force.x + halfStep * gravity.x);
                    m.vy = a.velocity.y + (overMass * force.y + halfStep * gravity.y);
                    m.vz = a.velocity.z + (overMass * force.z + halfStep * gravity.z);
                    m.wx = a.angularVelocity.x + overInertia * torque.x;
                    m.wy = a.angularVelocity.y + overInertia * torque.y;
                    m.wz = a.angularVelocity.z + overInertia * torque.z;
                }
            }
            // Back to the struct-of-arrays state, each thread its own block.
            for (std::size_t i = begin; i < end; ++i) {
                fx[i] = load[i].force.x; fy[i] = load[i].force.y; fz[i] = load[i].force.z;
            }
            for (std::size_t i = begin; i < end; ++i) {
                tx[i] = load[i].torque.x; ty[i] = load[i].torque.y; tz[i] = load[i].torque.z;
            }
            if (halfKickAfterwards) {
                for (std::size_t i = begin; i < end; ++i) {
                    vx[i] = motion[i].vx; vy[i] = motion[i].vy; vz[i] = motion[i].vz;
                }
                for (std::size_t i = begin; i < end; ++i) {
                    wx[i] = motion[i].wx; wy[i] = motion[i].wy; wz[i] = motion[i].wz;
                }
            }
        }
    });

    for (auto& mesh : meshes_)
        mesh.wall.accumulateNodeReactions();
    forcesCurrent_ = true;
}

} // namespace softgrain::dem
