#include "ParticlePacker.hpp"

#include "core/InputError.hpp"
#include "dem/DemSimulation.hpp"
#include "dem/RadiusGrowth.hpp"
#include "dem/TimeStep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <unordered_map>

namespace softgrain::packing {

using dem::Vec3;

std::vector<std::size_t> plannedCounts(const PackingRequest& request, const std::vector<CavitySurface>& cavities,
                                       const core::SourceLocation& where)
{
    // A chamber's own count: given, or from its solid fraction. `sameAs` chambers take theirs
    // from a chamber with its own (readPackingRequest allows no chains).
    const auto ownCount = [&](std::size_t c) {
        const ChamberRequest& chamber = request.chambers[c];
        return chamber.count ? *chamber.count
                             : static_cast<std::size_t>(std::llround(*chamber.solidFraction * cavities[c].volume() /
                                                                     chamber.diameter.meanVolume()));
    };
    std::vector<std::size_t> counts;
    for (std::size_t c = 0; c < request.chambers.size(); ++c) {
        const ChamberRequest& chamber = request.chambers[c];
        const CavitySurface& cavity = cavities[c];
        if (chamber.diameter.largest >= cavity.smallestExtent())
            throw core::InputError(where, chamber.name,
                                   "particles of diameter " + shortNumber(chamber.diameter.largest) +
                                       " m do not fit a cavity whose narrowest extent is " +
                                       shortNumber(cavity.smallestExtent()) + " m");
        const double meanVolume = chamber.diameter.meanVolume();
        std::size_t count = 0;
        if (chamber.countSameAs) {
            for (std::size_t o = 0; o < request.chambers.size(); ++o)
                if (request.chambers[o].name == *chamber.countSameAs)
                    count = ownCount(o);
        } else {
            count = ownCount(c);
        }
        const double fraction = static_cast<double>(count) * meanVolume / cavity.volume();
        if (fraction > randomClosePacking)
            throw core::InputError(where, chamber.name,
                                   std::to_string(count) + " particles would fill " + shortNumber(fraction) +
                                       " of the cavity (" + shortNumber(cavity.volume()) +
                                       " m^3), above random close packing (" + shortNumber(randomClosePacking) +
                                       "): they do not fit");
        if (count == 0)
            throw core::InputError(where, chamber.name, "the request gives no particle for this cavity");
        counts.push_back(count);
    }
    return counts;
}

namespace {

// Inserted particles of one chamber, with a hash grid for the overlap test.
class Inserter {
public:
    explicit Inserter(double cellSize) : cellSize_(cellSize) {}

    [[nodiscard]] bool overlapsAny(const Vec3& p, double radius) const
    {
        const auto c = cellOf(p);
        for (long k = c[2] - 1; k <= c[2] + 1; ++k)
            for (long j = c[1] - 1; j <= c[1] + 1; ++j)
                for (long i = c[0] - 1; i <= c[0] + 1; ++i) {
                    const auto it = cells_.find(key({i, j, k}));
                    if (it == cells_.end())
                        continue;
                    for (const std::size_t n : it->second) {
                        const double reach = radius + radius_[n];
                        if (squaredNorm(p - centre_[n]) < reach * reach)
                            return true;
                    }
                }
        return false;
    }
    void add(const Vec3& p, double radius)
    {
        cells_[key(cellOf(p))].push_back(centre_.size());
        centre_.push_back(p);
        radius_.push_back(radius);
    }

private:
    [[nodiscard]] std::array<long, 3> cellOf(const Vec3& p) const
    {
        return {std::lround(std::floor(p.x / cellSize_)), std::lround(std::floor(p.y / cellSize_)),
                std::lround(std::floor(p.z / cellSize_))};
    }
    [[nodiscard]] static long long key(const std::array<long, 3>& c)
    {
        return (static_cast<long long>(c[0]) * 2000003LL + c[1]) * 2000003LL + c[2];
    }
    double cellSize_;
    std::vector<Vec3> centre_;
    std::vector<double> radius_;
    std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

} // namespace

PackingResult packParticles(const PackingRequest& request, const std::vector<CavitySurface>& cavities,
                            const std::vector<std::size_t>& counts, const dem::MaterialTable& particleMaterials,
                            const dem::ContactModel& contact)
{
    // The fixed cavity walls are as stiff as the particles (so that nothing sinks into them);
    // the coupled solver then uses the membrane's own contact modulus.
    dem::MaterialTable materials = particleMaterials;
    const int wallMaterial = static_cast<int>(materials.size());
    materials.push_back({"packingWall", particleMaterials.front().density, particleMaterials.front().youngsModulus,
                         particleMaterials.front().poissonRatio});

    // 1. Random insertion at reduced size, chamber by chamber.
    dem::ParticleData particles;
    // While packing, each requested cavity's particles carry its own number (its index + 1) as
    // their chamber: a gripper has a chamber1 in every finger, each filled and settled to its
    // own request.
    const auto packingId = [](std::size_t c) { return static_cast<int>(c) + 1; };
    std::vector<double> shrink(request.chambers.size());
    for (std::size_t c = 0; c < request.chambers.size(); ++c) {
        const ChamberRequest& chamber = request.chambers[c];
        const CavitySurface& cavity = cavities[c];
        const double fraction = static_cast<double>(counts[c]) * chamber.diameter.meanVolume() / cavity.volume();
        shrink[c] = std::min(1.0, std::cbrt(request.settling.insertionSolidFraction / fraction));
        std::mt19937_64 random(chamber.seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        Inserter inserted(shrink[c] * chamber.diameter.largest);
        const Vec3 lower = cavity.lower(), upper = cavity.upper();
        std::size_t placed = 0, attempts = 0;
        const std::size_t attemptLimit = 2000 * counts[c] + 100000;
        double diameter = chamber.diameter.smallest +
                          unit(random) * (chamber.diameter.largest - chamber.diameter.smallest);
        while (placed < counts[c]) {
            if (++attempts > attemptLimit)
                throw std::runtime_error(cavity.name() + ": placed only " + std::to_string(placed) + " of " +
                                         std::to_string(counts[c]) +
                                         " particles at the insertion size; lower insertionSolidFraction");
            const double r = 0.5 * shrink[c] * diameter;
            const Vec3 p{lower.x + r + unit(random) * (upper.x - lower.x - 2.0 * r),
                         lower.y + r + unit(random) * (upper.y - lower.y - 2.0 * r),
                         lower.z + r + unit(random) * (upper.z - lower.z - 2.0 * r)};
            if (inserted.overlapsAny(p, r) || cavity.distanceToWall(p) < r || !cavity.contains(p))
                continue;
            inserted.add(p, r);
            const std::size_t i = particles.addSphere(p, r, chamber.material, materials, packingId(c));
            // The mass is that of the full-size particle; the growth keeps it constant.
            const double fullRadius = 0.5 * diameter;
            particles.mass[i] = materials[static_cast<std::size_t>(chamber.material)].density * 4.0 / 3.0 *
                                std::numbers::pi * fullRadius * fullRadius * fullRadius;
            particles.inertia[i] = 0.4 * particles.mass[i] * r * r;
            ++placed;
            diameter = chamber.diameter.smallest + unit(random) * (chamber.diameter.largest - chamber.diameter.smallest);
        }
        std::printf("%s: inserted %zu particles at %.3f of their size (%zu attempts)\n", cavity.name().c_str(), placed,
                    shrink[c], attempts);
    }

    // 2. DEM inside the fixed walls while the particles grow back and settle.
    double smallestRadius = *std::min_element(particles.radius.begin(), particles.radius.end());
    const double rayleigh = dem::rayleighTimeStep(particles, materials);
    const double dt = request.settling.timeStepFraction * rayleigh;
    const auto check = dem::checkTimeStep(dt, particles, materials, 2.0);
    if (check.warning)
        std::printf("Warning: %s\n", check.warning->c_str());
    std::printf("Time step %.3g s (%.2f of the Rayleigh step of the inserted particles)\n", dt,
                request.settling.timeStepFraction);
    dem::DemSettings settings{dt, 0.2 * smallestRadius, request.settling.gravity};
    // Frictionless while growing, so that the particles slide past each other to a dense state
    // instead of jamming with large overlaps (frictional spheres jam near 0.55); the real
    // contact law takes over once they have their size.
    dem::ContactModel growthContact = contact;
    growthContact.tangential = dem::NoTangential{};
    growthContact.rolling = dem::NoRolling{};
    dem::DemSimulation sim(std::move(particles), materials, growthContact, settings);
    for (const auto& cavity : cavities)
        sim.addTriangulatedWall(dem::TriangulatedWall(cavity.nodeX(), cavity.nodeY(), cavity.nodeZ(),
                                                      cavity.triangles(), wallMaterial));
    std::vector<dem::RadiusGrowth> growths;
    for (std::size_t c = 0; c < request.chambers.size(); ++c) {
        dem::RadiusGrowthSettings g;
        g.law = "smoothStep";
        g.expansionCoefficient = 1.0 / shrink[c] - 1.0; // with T1 - T0 = 1: r grows to r / shrink
        g.initialTemperature = 0.0;
        g.finalTemperature = 1.0;
        g.startTime = 0.0;
        g.endTime = request.settling.growthTime;
        g.chamber = packingId(c);
        growths.emplace_back(g, sim.particles());
    }

    PackingResult result;
    const double n = static_cast<double>(sim.particles().size());
    const std::size_t stepsPerCheck = std::max<std::size_t>(1, static_cast<std::size_t>(1e-3 / dt));
    double nextReport = 0.0;
    while (sim.time() < request.settling.maxTime) {
        for (std::size_t s = 0; s < stepsPerCheck; ++s) {
            sim.step();
            for (const auto& g : growths)
                g.apply(sim.particles(), sim.time());
        }
        if (sim.time() > request.settling.growthTime)
            sim.setContactModel(contact);
        result.meanKineticEnergy = sim.particles().kineticEnergy() / n;
        if (sim.time() >= nextReport) {
            std::printf("  t = %.4f s  mean kinetic energy %.3e J\n", sim.time(), result.meanKineticEnergy);
            std::fflush(stdout);
            nextReport += 0.01;
        }
        if (sim.time() > request.settling.growthTime &&
            result.meanKineticEnergy < request.settling.kineticEnergyPerParticle) {
            result.settled = true;
            break;
        }
    }
    result.settlingTime = sim.time();

    // 3. Per chamber: count, solid fraction and largest overlap.
    const dem::ParticleData& p = sim.particles();
    for (std::size_t c = 0; c < request.chambers.size(); ++c) {
        ChamberSummary summary;
        summary.name = request.chambers[c].name;
        double volume = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.chamber[i] == packingId(c)) {
                ++summary.count;
                volume += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
            }
        summary.solidFraction = volume / cavities[c].volume();
        summary.storedEnergy = sim.contactElasticEnergy(packingId(c));
        result.chambers.push_back(summary);
    }
    const auto& list = sim.neighbourList();
    const auto chamberIndex = [](int id) { return static_cast<std::size_t>(id - 1); };
    for (std::size_t i = 0; i + 1 < list.rowStart().size(); ++i) {
        for (std::size_t k = list.rowStart()[i]; k < list.rowStart()[i + 1]; ++k) {
            const auto j = static_cast<std::size_t>(list.partner()[k]);
            const double overlap = p.radius[i] + p.radius[j] - norm(p.position(i) - p.position(j));
            auto& largest = result.chambers[chamberIndex(p.chamber[i])].largestOverlapRatio;
            largest = std::max(largest, overlap / std::min(p.radius[i], p.radius[j]));
            if (p.chamber[i] != p.chamber[j] && overlap > 0.0)
                std::printf("Warning: particles %zu and %zu of different chambers touch\n", i, j);
        }
        for (std::size_t w = 0; w < sim.triangulatedWallCount(); ++w)
            for (const auto& contact : sim.triangulatedWall(w).contactsOf(i)) {
                auto& largest = result.chambers[chamberIndex(p.chamber[i])].largestWallOverlapRatio;
                largest = std::max(largest, contact.overlap / p.radius[i]);
            }
    }
    result.particles = sim.particles();
    // The chamber each particle belongs to, as the solver names it (a gripper's fingers share it).
    for (int& id : result.particles.chamber) id = request.chambers[chamberIndex(id)].chamberId;
    return result;
}

std::optional<OverfillFinding> checkOverfill(const ChamberRequest& request, const ChamberSummary& settled,
                                             const SettlingRequest& settling)
{
    const double largest = std::max(settled.largestOverlapRatio, settled.largestWallOverlapRatio);
    const double limit = settling.maxOverlap.value_or(std::numeric_limits<double>::infinity());
    if (largest <= std::min(compressedBedOverlap, limit))
        return std::nullopt;
    const bool refused = largest > limit;
    // Removing a pair overlap takes half of it from each radius, a wall overlap all of it.
    const double shrink = 1.0 - std::max(0.5 * settled.largestOverlapRatio, settled.largestWallOverlapRatio);
    const double atRest = settled.solidFraction * shrink * shrink * shrink;
    std::string text = "the settled bed is still compressed: largest overlap " + shortNumber(settled.largestOverlapRatio) +
                       " of a radius between particles, " + shortNumber(settled.largestWallOverlapRatio) +
                       " against the walls";
    text += (refused ? ", above settling/maxOverlap " + shortNumber(limit)
                     : " (a bed at rest keeps below " + shortNumber(compressedBedOverlap) + ")") +
            ", storing " + shortNumber(settled.storedEnergy) + " J in its contacts. ";
    text += std::to_string(settled.count) + " particles of diameter up to " + shortNumber(request.diameter.largest) +
            " m (solid fraction " + shortNumber(settled.solidFraction) + ") " +
            (refused ? "do not fit this cavity at rest" : "fit this cavity only pressed together") +
            ": a cavity a few diameters wide holds fewer large particles than a wide one, because the layer along its"
            " walls is loose. Shrinking every particle until its largest overlap vanished would leave a solid fraction"
            " of " +
            shortNumber(atRest) + (refused ? ": ask for a lower solidFraction or count, or smaller particles (or raise"
                                             " maxOverlap, knowing that the bed will push the membrane out when the run"
                                             " starts)"
                                           : "; the bed will push the membrane out when the run starts (set"
                                             " settling/maxOverlap to refuse such a bed)");
    return OverfillFinding{refused, text};
}

} // namespace softgrain::packing
