// One velocity-Verlet step in two sweeps over the particles: the first half-step (half-kick,
// drift, cleared loads, neighbour-list test) and the force sweep (ForceSweep.cpp), which ends
// with each particle's second half-kick. Both work on the packed records (PairContact.hpp), which
// hold the stepping state; ParticleData is written from them only when asked (particles()). A
// settled bed has only a few pairs per particle, so every extra pass over the particles is a
// sizeable share of the step.
#include "dem/DemSimulation.hpp"
#include "dem/PairContact.hpp"

#include <omp.h>

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace softgrain::dem {

void DemSimulation::setVelocityDrag(double rate)
{
    if (!(rate >= 0.0))
        throw std::invalid_argument("DEM: velocity drag must be >= 0 (1/s), got " + std::to_string(rate));
    velocityDrag_ = rate;
}

void DemSimulation::ensurePacked()
{
    if (packedCurrent_)
        return;
    // Short loops of few arrays each: the columns are as long as one another and often start at
    // the same offset within a page (large blocks come straight from mmap), so one loop over all
    // of them maps more lines to one L1 set than the set holds (measured here: three times the
    // split loops' cost).
    const ParticleData& p = particles_;
    const std::size_t n = p.size();
    sweep_.resize(n);
    const std::span<PackedPosition> position = sweep_.position;
    const std::span<PackedMotion> motion = sweep_.motion;
    const std::span<PackedLoad> load = sweep_.load;
#pragma omp parallel if (n >= settings_.minimumParticlesForThreads)
    {
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            position[i] = {p.x[i], p.y[i], p.z[i], p.radius[i]};
            motion[i].mass = p.mass[i];
            motion[i].material = p.material[i];
        }
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            motion[i].vx = p.vx[i]; motion[i].vy = p.vy[i]; motion[i].vz = p.vz[i];
            motion[i].wx = p.wx[i]; motion[i].wy = p.wy[i]; motion[i].wz = p.wz[i];
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            load[i] = {{p.fx[i], p.fy[i], p.fz[i]}, {p.tx[i], p.ty[i], p.tz[i]}};
    }
    packedCurrent_ = true;
}

void DemSimulation::syncParticles() const
{
    if (particlesCurrent_)
        return;
    ParticleData& p = particles_;
    const std::size_t n = p.size();
    const std::span<const PackedPosition> position = sweep_.position;
    const std::span<const PackedMotion> motion = sweep_.motion;
    const std::span<const PackedLoad> load = sweep_.load;
#pragma omp parallel if (n >= settings_.minimumParticlesForThreads)
    {
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            p.x[i] = position[i].x; p.y[i] = position[i].y; p.z[i] = position[i].z;
        }
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            p.vx[i] = motion[i].vx; p.vy[i] = motion[i].vy; p.vz[i] = motion[i].vz;
        }
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            p.wx[i] = motion[i].wx; p.wy[i] = motion[i].wy; p.wz[i] = motion[i].wz;
        }
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            p.fx[i] = load[i].force.x; p.fy[i] = load[i].force.y; p.fz[i] = load[i].force.z;
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            p.tx[i] = load[i].torque.x; p.ty[i] = load[i].torque.y; p.tz[i] = load[i].torque.z;
        }
    }
    particlesCurrent_ = true;
}

bool DemSimulation::firstHalfStep(bool checkNeighbourList)
{
    ensurePacked();
    const std::size_t n = particles_.size();
    const double dt = settings_.timeStep, half = 0.5 * dt;
    const Vec3 g = settings_.gravity;
    const std::span<const double> inertia = particles_.inertia;
    const std::span<PackedPosition> position = sweep_.position;
    const std::span<PackedMotion> motion = sweep_.motion;
    const std::span<PackedLoad> load = sweep_.load;
    const NeighbourList::BuildReference built = neighbours_.buildReference();
    bool beyondSkin = false;
    // One loop: the packed records are three streams, the build reference four more. Each thread
    // takes its block of the last sweep, whose records are in its cache.
#pragma omp parallel reduction(|| : beyondSkin) if (n >= settings_.minimumParticlesForThreads)
    {
        const auto [begin, end] = sweepBlock(static_cast<std::size_t>(omp_get_thread_num()),
                                             static_cast<std::size_t>(omp_get_num_threads()));
        for (std::size_t i = begin; i < end; ++i) {
            PackedMotion& m = motion[i];
            PackedPosition& q = position[i];
            const PackedLoad& l = load[i];
            const double halfOverMass = half / m.mass, halfOverInertia = half / inertia[i];
            m.vx += halfOverMass * l.force.x + half * g.x;
            m.vy += halfOverMass * l.force.y + half * g.y;
            m.vz += halfOverMass * l.force.z + half * g.z;
            m.wx += halfOverInertia * l.torque.x;
            m.wy += halfOverInertia * l.torque.y;
            m.wz += halfOverInertia * l.torque.z;
            q.x += dt * m.vx;
            q.y += dt * m.vy;
            q.z += dt * m.vz;
            load[i] = {};
            if (checkNeighbourList)
                beyondSkin = beyondSkin || NeighbourList::beyondHalfSkin(q.x - built.x[i], q.y - built.y[i], q.z - built.z[i],
                                                                         q.radius - built.radius[i], built.halfSkin);
        }
    }
    particlesCurrent_ = false;
    return beyondSkin;
}

bool DemSimulation::packedBeyondSkin() const
{
    const std::size_t n = particles_.size();
    const std::span<const PackedPosition> position = sweep_.position;
    const NeighbourList::BuildReference built = neighbours_.buildReference();
    bool beyondSkin = false;
#pragma omp parallel for reduction(|| : beyondSkin) schedule(static) if (n >= settings_.minimumParticlesForThreads)
    for (std::size_t i = 0; i < n; ++i)
        beyondSkin = beyondSkin || NeighbourList::beyondHalfSkin(position[i].x - built.x[i], position[i].y - built.y[i],
                                                                 position[i].z - built.z[i],
                                                                 position[i].radius - built.radius[i], built.halfSkin);
    return beyondSkin;
}

void DemSimulation::computeForces() { evaluateForces(false); }

void DemSimulation::step()
{
    const double dt = settings_.timeStep;
    if (!forcesCurrent_ || particles_.size() != neighbours_.particleCount())
        computeForces();
    // Radius growth changes the radii after this pass, so then the list is tested afterwards.
    const bool listBuilt = neighbours_.builtFor(particles_.size());
    bool beyondSkin = firstHalfStep(listBuilt && !growth_);
    for (auto& plane : planes_)
        plane.advance(dt);
    for (auto& mesh : meshes_)
        if (mesh.motion == WallMotion::nodeVelocities)
            mesh.wall.advance(dt);
    time_ += dt;
    if (growth_) {
        // Growth changes radii and inertias only, which ParticleData holds current (the packed
        // records carry a copy of the radius).
        growth_->apply(particles_, time_);
        const std::span<PackedPosition> position = sweep_.position;
        const std::span<const double> radius = particles_.radius;
        for (std::size_t i = 0; i < position.size(); ++i)
            position[i].radius = radius[i];
        beyondSkin = listBuilt && packedBeyondSkin();
    }
    // Forces at the new positions, then the second half-kick.
    evaluateForces(true, listBuilt ? std::optional<bool>(beyondSkin) : std::nullopt, true);
}

void DemSimulation::run(std::size_t steps)
{
    for (std::size_t s = 0; s < steps; ++s)
        step();
}

} // namespace softgrain::dem
