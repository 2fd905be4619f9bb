// One velocity-Verlet step in two sweeps over the particles: the first half-step (half-kick,
// drift, the packed copies for the sweep, neighbour-list test) and the force sweep
// (ForceSweep.cpp), which
// ends with each particle's second half-kick. A settled bed has only a few pairs per particle, so
// every extra pass over the particle arrays is a sizeable share of the step.
#include "dem/DemSimulation.hpp"
#include "dem/PairContact.hpp"

#include <span>

namespace softgrain::dem {

bool DemSimulation::firstHalfStep(bool checkNeighbourList)
{
    // Several short loops instead of one: each touches at most eight arrays. The arrays are as
    // long as one another and often start at the same offset within a page (large blocks come
    // straight from mmap), so one loop over all of them maps more lines to one L1 set than the
    // set holds, and every access then misses (measured here: the fused loop cost three times
    // the split ones).
    ParticleData& p = particles_;
    const std::size_t n = p.size();
    const double dt = settings_.timeStep, half = 0.5 * dt;
    const Vec3 g = settings_.gravity;
    const std::span<double> x = p.x, y = p.y, z = p.z, vx = p.vx, vy = p.vy, vz = p.vz, wx = p.wx, wy = p.wy,
                            wz = p.wz;
    const std::span<const double> fx = p.fx, fy = p.fy, fz = p.fz, tx = p.tx, ty = p.ty, tz = p.tz;
    const std::span<const double> mass = p.mass, inertia = p.inertia, radius = p.radius;
    const std::span<const int> material = p.material;
    sweep_.resize(n);
    const std::span<PackedPosition> position = sweep_.position;
    const std::span<PackedMotion> motion = sweep_.motion;
    const std::span<PackedLoad> load = sweep_.load;
    const NeighbourList::BuildReference built = neighbours_.buildReference();
    bool beyondSkin = false;
#pragma omp parallel if (n >= settings_.minimumParticlesForThreads)
    {
        // Each loop also writes the packed copies the force sweep reads (PairContact.hpp), so
        // that the sweep needs no packing pass of its own over the same arrays.
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            const double halfOverMass = half / mass[i];
            PackedMotion& m = motion[i];
            m.vx = vx[i] += halfOverMass * fx[i] + half * g.x;
            m.vy = vy[i] += halfOverMass * fy[i] + half * g.y;
            m.vz = vz[i] += halfOverMass * fz[i] + half * g.z;
            m.mass = mass[i];
        }
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            const double halfOverInertia = half / inertia[i];
            PackedMotion& m = motion[i];
            m.wx = wx[i] += halfOverInertia * tx[i];
            m.wy = wy[i] += halfOverInertia * ty[i];
            m.wz = wz[i] += halfOverInertia * tz[i];
            m.material = material[i];
        }
        // The same static schedule: each thread drifts the particles it has just kicked.
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            position[i] = {x[i] += dt * vx[i], y[i] += dt * vy[i], z[i] += dt * vz[i], radius[i]};
            load[i] = {};
        }
        if (checkNeighbourList) {
#pragma omp for reduction(|| : beyondSkin) schedule(static)
            for (std::size_t i = 0; i < n; ++i)
                beyondSkin = beyondSkin || NeighbourList::beyondHalfSkin(x[i] - built.x[i], y[i] - built.y[i],
                                                                         z[i] - built.z[i],
                                                                         radius[i] - built.radius[i], built.halfSkin);
        }
    }
    return beyondSkin;
}

void DemSimulation::computeForces() { evaluateForces(false); }

void DemSimulation::step()
{
    const double dt = settings_.timeStep;
    if (!forcesCurrent_ || particles_.size() != neighbours_.particleCount())
        computeForces();
    // Radius growth changes the radii after this pass, so then the list is tested afterwards.
    const bool checkHere = !growth_ && neighbours_.builtFor(particles_.size());
    const bool beyondSkin = firstHalfStep(checkHere);
    for (auto& plane : planes_)
        plane.advance(dt);
    for (auto& mesh : meshes_)
        if (mesh.motion == WallMotion::nodeVelocities)
            mesh.wall.advance(dt);
    time_ += dt;
    if (growth_)
        growth_->apply(particles_, time_);
    // Forces at the new positions, then the second half-kick. The first half-step packed the
    // particles for the sweep, unless radius growth has changed them since.
    evaluateForces(true, checkHere ? std::optional<bool>(beyondSkin) : std::nullopt, !growth_);
}

void DemSimulation::run(std::size_t steps)
{
    for (std::size_t s = 0; s < steps; ++s)
        step();
}

} // namespace softgrain::dem
