#include "dem/DemSimulation.hpp"

#include <limits>
#include <utility>
#include <algorithm>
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

void DemSimulation::updateContactSearch(std::optional<bool> particlesBeyondSkin)
{
    // The particles' share of the test may have been made already, inside the first half-step.
    // Otherwise the test reads ParticleData, so that is brought up to date first.
    if (!particlesBeyondSkin)
        syncParticles();
    bool rebuild = contactSearchStale_ ||
                   (particlesBeyondSkin ? *particlesBeyondSkin : neighbours_.needsRebuild(particles_));
    // The candidates stay complete while particle and node motions each stay below skin/2.
    for (const auto& mesh : meshes_)
        rebuild = rebuild || mesh.wall.largestNodeDisplacementSinceBuild() > 0.5 * settings_.skin;
    // A plane may be moved or turned by its velocity or by the caller.
    // (Before the first build there is nothing to compare with: the stale flag forces it.)
    if (planesAtBuild_.size() != planes_.size()) rebuild = true;
    for (std::size_t w = 0; w < planes_.size() && !rebuild; ++w) {
        const PlaneWall& built = planesAtBuild_[w];
        rebuild = rebuild || std::abs(dot(planes_[w].point - built.point, built.normal)) > 0.5 * settings_.skin ||
                  squaredNorm(planes_[w].normal - built.normal) > 0.0;
    }
    if (!rebuild)
        return;
    syncParticles(); // the search reads ParticleData's positions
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

template <class Visit>
void DemSimulation::forEachNormalContact(const ParticleData& p, Visit&& visit) const
{
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    for (std::size_t i = 0; i + 1 < rowStart.size(); ++i)
        for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
            const auto j = static_cast<std::size_t>(partner[k]);
            const double overlap = p.radius[i] + p.radius[j] - norm(p.position(i) - p.position(j));
            if (overlap > 0.0)
                visit(i, std::optional<std::size_t>(j), elasticity_(p.material[i], p.material[j]), reducedValue(p.radius[i], p.radius[j]), overlap);
        }
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (const auto& plane : planes_) {
            const double overlap = p.radius[i] - plane.signedDistance(p.position(i));
            if (overlap > 0.0)
                visit(i, std::optional<std::size_t>(), elasticity_(p.material[i], plane.material), p.radius[i], overlap);
        }
        for (const auto& mesh : meshes_)
            for (const auto& c : mesh.wall.contactsOf(i))
                visit(i, std::optional<std::size_t>(), elasticity_(p.material[i], mesh.wall.material()), p.radius[i], c.overlap);
    }
}

double DemSimulation::contactElasticEnergy(std::optional<int> chamber) const
{
    const ParticleData& p = particles();
    double energy = 0.0;
    forEachNormalContact(p, [&](std::size_t i, std::optional<std::size_t>, const PairElasticity& e, double effectiveRadius, double overlap) {
        if (!chamber || p.chamber[i] == *chamber)
            energy += 8.0 / 15.0 * e.effectiveModulus * std::sqrt(effectiveRadius) * std::pow(overlap, 2.5);
    });
    return energy;
}

void DemSimulation::markForceWindow()
{
    const ParticleData& p = std::as_const(*this).particles();
    forceWindow_ = std::move(newerForceWindow_);
    auto& w = newerForceWindow_;
    w.time = time_;
    w.position.resize(p.size());
    w.velocity.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        w.position[i] = p.position(i);
        w.velocity[i] = p.velocity(i);
    }
    if (forceWindow_.position.size() != p.size()) forceWindow_ = w;
}

double DemSimulation::wallContactStepLimit(std::size_t index) const
{
    const ParticleData& p = particles();
    const TriangulatedWall& wall = meshes_.at(index).wall;
    double limit = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (const auto& c : wall.contactsOf(i)) {
            const double stiffness = 2.0 * elasticity_(p.material[i], wall.material()).effectiveModulus * std::sqrt(p.radius[i] * c.overlap);
            const double mobility = wall.mobilityAt(c);
            if (stiffness > 0.0 && mobility > 0.0) limit = std::min(limit, 2.0 / std::sqrt(stiffness * mobility));
        }
    return limit;
}

DemSimulation::ForceBalance DemSimulation::forceBalance() const
{
    const ParticleData& p = particles();
    // Each particle's elastic normal contact forces, summed in magnitude (a pair's on both).
    std::vector<double> contact(p.size(), 0.0);
    forEachNormalContact(p, [&](std::size_t i, std::optional<std::size_t> j, const PairElasticity& e, double effectiveRadius, double overlap) {
        const double f = 4.0 / 3.0 * e.effectiveModulus * std::sqrt(effectiveRadius * overlap) * overlap;
        contact[i] += f;
        if (j) contact[*j] += f;
    });
    const auto& w = forceWindow_;
    const double span = time_ - w.time;
    const bool windowed = span > 0 && w.position.size() == p.size();
    ForceBalance balance;
    for (std::size_t i = 0; i < p.size(); ++i) {
        // The weight counts among the forces to balance: a falling particle is not at rest.
        const Vec3 weight = p.mass[i] * settings_.gravity;
        const double scale = contact[i] + std::sqrt(squaredNorm(weight));
        balance.contact += scale * scale;
        const Vec3 mean = windowed ? (p.mass[i] / span) * ((p.velocity(i) - w.velocity[i]) + velocityDrag_ * (p.position(i) - w.position[i]))
                                   : p.force(i) + weight;
        balance.net += squaredNorm(mean);
    }
    balance.net = std::sqrt(balance.net);
    balance.contact = std::sqrt(balance.contact);
    return balance;
}

std::size_t DemSimulation::particleContactCount() const
{
    std::size_t count = 0;
    const ParticleData& p = particles();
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
