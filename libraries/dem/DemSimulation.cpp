#include "dem/DemSimulation.hpp"

#include "dem/ContactKernel.hpp"
#include "dem/VelocityVerlet.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace softgrain::dem {

DemSimulation::DemSimulation(ParticleData particles, MaterialTable materials, ContactModel model, DemSettings settings)
    : particles_(std::move(particles)), materials_(std::move(materials)), model_(std::move(model)),
      settings_(settings), elasticity_(materials_), neighbours_(settings.skin)
{
    if (materials_.empty())
        throw std::invalid_argument("DEM: at least one material is needed");
    for (const auto& m : materials_)
        validate(m);
    if (!(settings_.timeStep > 0.0))
        throw std::invalid_argument("DEM: time step must be positive");
    for (const int m : particles_.material)
        if (m < 0 || static_cast<std::size_t>(m) >= materials_.size())
            throw std::out_of_range("DEM: particle material index " + std::to_string(m) + " out of range");
}

std::size_t DemSimulation::addPlaneWall(const PlaneWall& wall)
{
    if (wall.material < 0 || static_cast<std::size_t>(wall.material) >= materials_.size())
        throw std::out_of_range("DEM: plane wall material index out of range");
    if (planes_.size() == 32)
        throw std::length_error("DEM: at most 32 plane walls");
    planes_.push_back(wall);
    planeShear_.emplace_back(particles_.size());
    contactSearchStale_ = true; // its candidates are found at the next rebuild
    forcesCurrent_ = false;
    return planes_.size() - 1;
}

std::size_t DemSimulation::addTriangulatedWall(TriangulatedWall wall, WallMotion motion)
{
    if (wall.material() < 0 || static_cast<std::size_t>(wall.material()) >= materials_.size())
        throw std::out_of_range("DEM: triangulated wall material index out of range");
    meshes_.push_back({std::move(wall), motion});
    contactSearchStale_ = true; // the new wall needs its candidates; pair springs are kept
    forcesCurrent_ = false;
    return meshes_.size() - 1;
}

void DemSimulation::updateContactSearch()
{
    bool rebuild = contactSearchStale_ || neighbours_.needsRebuild(particles_);
    // The candidates stay complete while particle and node motions each stay below skin/2.
    for (const auto& mesh : meshes_)
        rebuild = rebuild || mesh.wall.largestNodeDisplacementSinceBuild() > 0.5 * settings_.skin;
    // A plane may be moved or turned by its velocity or by the caller.
    for (std::size_t w = 0; w < planes_.size(); ++w) {
        const PlaneWall& built = planesAtBuild_[w];
        rebuild = rebuild || std::abs(dot(planes_[w].point - built.point, built.normal)) > 0.5 * settings_.skin ||
                  squaredNorm(planes_[w].normal - built.normal) > 0.0;
    }
    if (!rebuild)
        return;
    neighbours_.rebuild(particles_);
    for (auto& mesh : meshes_)
        mesh.wall.rebuildCandidates(particles_, neighbours_.grid(), settings_.skin);
    for (auto& shear : planeShear_)
        shear.resize(particles_.size());
    planeTouching_.resize(particles_.size(), 0);
    // Candidate planes of each particle: within radius + skin now, hence still the only ones it
    // can touch until the next rebuild (particle and plane each move less than skin/2).
    planeCandidates_.assign(particles_.size(), 0);
    for (std::size_t i = 0; i < particles_.size(); ++i)
        for (std::size_t w = 0; w < planes_.size(); ++w)
            if (planes_[w].signedDistance(particles_.position(i)) < particles_.radius[i] + settings_.skin)
                planeCandidates_[i] |= std::uint32_t{1} << w;
    planesAtBuild_ = planes_;
    contactSearchStale_ = false;
}

void DemSimulation::computeForces() { evaluateForces(false); }

void DemSimulation::evaluateForces(bool halfKickAfterwards)
{
    updateContactSearch();
    ParticleData& p = particles_;
    const std::size_t n = p.size();
    const double dt = settings_.timeStep;
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    const auto history = neighbours_.contactHistory();
    // neighbours_ is only read from here on; the history span is written pair by pair.
    auto& elasticity = elasticity_;
    const bool deterministic = settings_.accumulation == ForceAccumulation::deterministic;
    if (deterministic) {
        pairTouching_.resize(partner.size());
        pairForce_.resize(partner.size());
        pairTorqueSecond_.resize(partner.size());
        rowForce_.resize(n);
        rowTorque_.resize(n);
    }
    scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    const bool threaded = n >= settings_.minimumParticlesForThreads;
    // Local views: the force loops write through references, and plain spans let the compiler
    // keep the array addresses in registers.
    const std::span<const double> x = p.x, y = p.y, z = p.z, vx = p.vx, vy = p.vy, vz = p.vz;
    const std::span<const double> wx = p.wx, wy = p.wy, wz = p.wz, radius = p.radius, mass = p.mass;
    const std::span<const int> material = p.material;

    withSubModels(model_, [&](const auto& damping, const auto& tangential, const auto& rolling) {
        // Force on i, torques on i and j of pair (i, j); false when the pair does not touch.
        const auto pairContact = [&](std::size_t i, std::size_t j, Vec3& shear, Vec3& force, Vec3& torqueI,
                                     Vec3& torqueJ) {
            const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
            const double reach = radius[i] + radius[j];
            const double distance2 = dx * dx + dy * dy + dz * dz;
            if (distance2 >= reach * reach) {
                shear = {}; // the spring of a broken contact is gone
                return false;
            }
            const double distance = std::sqrt(distance2);
            ContactPoint c;
            c.normal = Vec3{dx, dy, dz} * (1.0 / distance);
            c.overlap = reach - distance;
            // Lever arms to the middle of the overlap: they add up to the centre distance, so
            // the pair conserves angular momentum.
            const double armI = radius[i] - 0.5 * c.overlap, armJ = radius[j] - 0.5 * c.overlap;
            const Vec3 wi{wx[i], wy[i], wz[i]}, wj{wx[j], wy[j], wz[j]};
            c.relativeVelocity = (Vec3{vx[i], vy[i], vz[i]} - armI * cross(wi, c.normal)) -
                                 (Vec3{vx[j], vy[j], vz[j]} + armJ * cross(wj, c.normal));
            c.relativeAngularVelocity = wi - wj;
            c.effectiveRadius = reducedValue(radius[i], radius[j]);
            c.effectiveMass = reducedValue(mass[i], mass[j]);
            const ContactResponse r =
                hertzMindlin(damping, tangential, rolling, elasticity(material[i], material[j]), c, shear, dt);
            force = r.force;
            const Vec3 normalCrossTangential = cross(c.normal, r.tangentialForce);
            torqueI = -armI * normalCrossTangential + r.rollingTorque;
            torqueJ = -armJ * normalCrossTangential - r.rollingTorque;
            return true;
        };

        // Wall contacts of particle i, added to its force and torque (writes only particle i).
        const auto wallContacts = [&](std::size_t i, Vec3& force, Vec3& torque, WallContactScratch& scratch) {
            const Vec3 centre{x[i], y[i], z[i]};
            const double r = radius[i];
            const auto respond = [&](const Vec3& normal, double overlap, const Vec3& wallVelocity, int wallMaterial,
                                     Vec3& shear) {
                // Velocities are read only here: most particles touch no wall.
                const Vec3 velocity{vx[i], vy[i], vz[i]}, omega{wx[i], wy[i], wz[i]};
                ContactPoint c;
                c.normal = normal;
                c.overlap = overlap;
                // The contact point is on the wall surface; the wall is a sphere of infinite
                // radius and infinite mass: R* = r, m* = m.
                const double arm = std::max(r - overlap, 0.0);
                c.relativeVelocity = velocity - arm * cross(omega, normal) - wallVelocity;
                c.relativeAngularVelocity = omega;
                c.effectiveRadius = r;
                c.effectiveMass = mass[i];
                const ContactResponse response =
                    hertzMindlin(damping, tangential, rolling, elasticity(material[i], wallMaterial), c, shear, dt);
                force += response.force;
                torque += -arm * cross(normal, response.tangentialForce) + response.rollingTorque;
                return response.force;
            };
            // One bit per plane marks a live spring, so that particles away from the planes touch
            // no spring memory at all.
            std::uint32_t& touching = planeTouching_[i];
            for (std::uint32_t candidates = planeCandidates_[i]; candidates != 0; candidates &= candidates - 1) {
                const auto w = static_cast<std::size_t>(std::countr_zero(candidates));
                const PlaneWall& plane = planes_[w];
                const std::uint32_t bit = std::uint32_t{1} << w;
                const double gap = plane.signedDistance(centre);
                if (gap >= r) {
                    if (touching & bit) {
                        planeShear_[w][i] = {};
                        touching &= ~bit;
                    }
                    continue;
                }
                touching |= bit;
                respond(plane.normal, r - gap, plane.velocity, plane.material, planeShear_[w][i]);
            }
            for (auto& mesh : meshes_) {
                mesh.wall.updateContacts(i, centre, r, scratch);
                for (auto& contact : mesh.wall.contactsOf(i))
                    contact.force = respond(contact.normal, contact.overlap, mesh.wall.velocityAt(contact),
                                            mesh.wall.material(), contact.shear);
            }
        };

        // The second half-kick of velocity Verlet, done as soon as particle i's force is complete
        // (it reads and writes particle i only), saves a pass over the particles and a barrier.
        const double halfStep = 0.5 * dt;
        const Vec3 gravity = settings_.gravity;
        const auto halfKick = [&](std::size_t i) {
            const double overMass = halfStep / mass[i], overInertia = halfStep / p.inertia[i];
            p.vx[i] += overMass * p.fx[i] + halfStep * gravity.x;
            p.vy[i] += overMass * p.fy[i] + halfStep * gravity.y;
            p.vz[i] += overMass * p.fz[i] + halfStep * gravity.z;
            p.wx[i] += overInertia * p.tx[i];
            p.wy[i] += overInertia * p.ty[i];
            p.wz[i] += overInertia * p.tz[i];
        };

        if (deterministic) {
            // Row i's own share is summed at once (one thread owns the row); what the second
            // particles of the row receive waits in per-pair buffers for the gather below.
#pragma omp parallel for schedule(static) if (threaded)
            for (std::size_t i = 0; i < n; ++i) {
                Vec3 force, torque;
                for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
                    Vec3 pairForce, torqueFirst;
                    pairTouching_[k] = pairContact(i, static_cast<std::size_t>(partner[k]), history[k], pairForce,
                                                   torqueFirst, pairTorqueSecond_[k]);
                    if (pairTouching_[k]) {
                        force += pairForce;
                        torque += torqueFirst;
                        pairForce_[k] = pairForce;
                    }
                }
                rowForce_[i] = force;
                rowTorque_[i] = torque;
            }
            const auto transposedStart = neighbours_.transposedStart();
            const auto transposedPair = neighbours_.transposedPair();
#pragma omp parallel if (threaded)
            {
                auto& scratch = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
                for (std::size_t i = 0; i < n; ++i) {
                    Vec3 force = rowForce_[i], torque = rowTorque_[i];
                    for (std::size_t t = transposedStart[i]; t < transposedStart[i + 1]; ++t) {
                        const std::size_t k = transposedPair[t];
                        if (pairTouching_[k]) {
                            force -= pairForce_[k];
                            torque += pairTorqueSecond_[k];
                        }
                    }
                    wallContacts(i, force, torque, scratch);
                    p.fx[i] = force.x; p.fy[i] = force.y; p.fz[i] = force.z;
                    p.tx[i] = torque.x; p.ty[i] = torque.y; p.tz[i] = torque.z;
                    if (halfKickAfterwards)
                        halfKick(i);
                }
            }
        } else {
            p.clearForcesAndTorques();
            for (std::size_t i = 0; i < n; ++i) {
                Vec3 forceI, torqueI;
                for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
                    const auto j = static_cast<std::size_t>(partner[k]);
                    Vec3 force, torqueFirst, torqueSecond;
                    if (!pairContact(i, j, history[k], force, torqueFirst, torqueSecond))
                        continue;
                    forceI += force;
                    torqueI += torqueFirst;
                    p.fx[j] -= force.x; p.fy[j] -= force.y; p.fz[j] -= force.z;
                    p.tx[j] += torqueSecond.x; p.ty[j] += torqueSecond.y; p.tz[j] += torqueSecond.z;
                }
                p.fx[i] += forceI.x; p.fy[i] += forceI.y; p.fz[i] += forceI.z;
                p.tx[i] += torqueI.x; p.ty[i] += torqueI.y; p.tz[i] += torqueI.z;
            }
#pragma omp parallel if (threaded)
            {
                auto& scratch = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
                for (std::size_t i = 0; i < n; ++i) {
                    Vec3 force, torque;
                    wallContacts(i, force, torque, scratch);
                    p.fx[i] += force.x; p.fy[i] += force.y; p.fz[i] += force.z;
                    p.tx[i] += torque.x; p.ty[i] += torque.y; p.tz[i] += torque.z;
                    if (halfKickAfterwards)
                        halfKick(i);
                }
            }
        }
    });

    for (auto& mesh : meshes_)
        mesh.wall.accumulateNodeReactions();
    forcesCurrent_ = true;
}

void DemSimulation::step()
{
    const double dt = settings_.timeStep;
    if (!forcesCurrent_ || particles_.size() != neighbours_.particleCount())
        computeForces();
    kickAndDrift(particles_, dt, settings_.gravity);
    for (auto& plane : planes_)
        plane.advance(dt);
    for (auto& mesh : meshes_)
        if (mesh.motion == WallMotion::nodeVelocities)
            mesh.wall.advance(dt);
    time_ += dt;
    if (growth_)
        growth_->apply(particles_, time_);
    evaluateForces(true); // forces at the new positions, then the second half-kick
}

void DemSimulation::run(std::size_t steps)
{
    for (std::size_t s = 0; s < steps; ++s)
        step();
}

double DemSimulation::contactElasticEnergy() const
{
    const ParticleData& p = particles_;
    const auto hertzEnergy = [](const PairElasticity& e, double effectiveRadius, double overlap) {
        return 8.0 / 15.0 * e.effectiveModulus * std::sqrt(effectiveRadius) * std::pow(overlap, 2.5);
    };
    double energy = 0.0;
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    for (std::size_t i = 0; i + 1 < rowStart.size(); ++i)
        for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
            const auto j = static_cast<std::size_t>(partner[k]);
            const double overlap = p.radius[i] + p.radius[j] - norm(p.position(i) - p.position(j));
            if (overlap > 0.0)
                energy += hertzEnergy(elasticity_(p.material[i], p.material[j]), reducedValue(p.radius[i], p.radius[j]),
                                      overlap);
        }
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (const auto& plane : planes_) {
            const double overlap = p.radius[i] - plane.signedDistance(p.position(i));
            if (overlap > 0.0)
                energy += hertzEnergy(elasticity_(p.material[i], plane.material), p.radius[i], overlap);
        }
        for (const auto& mesh : meshes_)
            for (const auto& c : mesh.wall.contactsOf(i))
                energy += hertzEnergy(elasticity_(p.material[i], mesh.wall.material()), p.radius[i], c.overlap);
    }
    return energy;
}

std::size_t DemSimulation::particleContactCount() const
{
    std::size_t count = 0;
    const ParticleData& p = particles_;
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    for (std::size_t i = 0; i + 1 < rowStart.size(); ++i)
        for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
            const auto j = static_cast<std::size_t>(partner[k]);
            if (norm(p.position(i) - p.position(j)) < p.radius[i] + p.radius[j])
                ++count;
        }
    return count;
}

} // namespace softgrain::dem
