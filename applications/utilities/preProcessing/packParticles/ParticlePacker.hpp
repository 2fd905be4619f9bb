#pragma once
// Fills cavities with particles: random insertion without overlap at a reduced size, then DEM
// with the cavity walls fixed while the particles grow back to their size and settle (under
// gravity or by compression alone) until the kinetic energy falls below a threshold.
//
// Why shrink first: random sequential insertion jams near a solid fraction of 0.38, far below a
// settled bed (about 0.6); inserting at a fraction of about 0.25 always succeeds, and the growth
// then packs the particles as a real fill would.
#include "CavitySurface.hpp"
#include "PackingRequest.hpp"

#include "dem/ContactModel.hpp"
#include "dem/ParticleData.hpp"

#include <optional>
#include <string>
#include <vector>

namespace softgrain::packing {

// The counts each chamber gets; throws core::InputError for a request that cannot be met (a
// particle wider than the cavity, a count above random close packing) before any work is done.
std::vector<std::size_t> plannedCounts(const PackingRequest& request, const std::vector<CavitySurface>& cavities,
                                       const core::SourceLocation& where);

struct ChamberSummary {
    std::string name;
    std::size_t count = 0;
    double solidFraction = 0.0;      // particle volume / cavity volume
    double largestOverlapRatio = 0.0;     // largest particle-particle overlap / smaller radius
    double largestWallOverlapRatio = 0.0; // largest particle-wall overlap / radius
    double storedEnergy = 0.0;            // J, Hertz energy in the chamber's contacts (packing stiffness)
};

struct PackingResult {
    dem::ParticleData particles;
    std::vector<ChamberSummary> chambers;
    double settlingTime = 0.0;             // simulated, s
    double meanKineticEnergy = 0.0;        // J per particle at the end
    bool settled = false;                  // below the threshold before maxTime
};

PackingResult packParticles(const PackingRequest& request, const std::vector<CavitySurface>& cavities,
                            const std::vector<std::size_t>& counts, const dem::MaterialTable& materials,
                            const dem::ContactModel& contact);

// Above this largest overlap (of a radius) a settled bed is reported as compressed: it will push
// the membrane out when the run starts. What that costs (docs/dem.md, "An overfilled chamber"):
// 8 mm spheres at solid fraction 0.55 in the full-size finger settle with 0.054 and store 1.4 J,
// and the coupled run stopped 13 ms in on the membrane's energy balance; the default 6 mm at 0.55
// settles with 0.005 and stores 1.6e-3 J, against a final membrane strain energy of 0.39 J.
inline constexpr double compressedBedOverlap = 0.01;

struct OverfillFinding {
    bool refused = false; // above settling.maxOverlap (when given): the request does not fit at rest
    std::string message;  // what was found and what fits, for a warning or the refusal
};

// A settled chamber whose largest overlap (particles or walls) is above compressedBedOverlap
// (warning) or a given settling.maxOverlap (refusal); nothing for a bed at rest. The message gives the
// fraction left once every particle shrinks until its largest overlap vanishes, a lower bound of
// what fits at rest.
std::optional<OverfillFinding> checkOverfill(const ChamberRequest& request, const ChamberSummary& settled,
                                             const SettlingRequest& settling);

} // namespace softgrain::packing
