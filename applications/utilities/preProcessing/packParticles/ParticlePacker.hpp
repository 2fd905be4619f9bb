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

} // namespace softgrain::packing
