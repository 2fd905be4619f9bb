#pragma once
// Everything a DEM run carries from step to step, for a restart that continues bit for bit:
// particles with the forces of the last evaluation (the next step's first half-kick uses them),
// the simulated time, and every tangential spring (particle pairs, planes, triangulated walls).
#include <cstdint>
#include <vector>

#include "dem/ParticleData.hpp"
#include "dem/TriangulatedWall.hpp"
#include "dem/Vec3.hpp"

namespace softgrain::dem {

struct PairSpring {
    std::int32_t first = 0, second = 0;   // first < second
    Vec3 shear;
};

struct DemState {
    ParticleData particles;
    double time = 0;
    std::vector<PairSpring> pairSprings;                            // the non-zero ones
    std::vector<std::vector<Vec3>> planeShear;                      // [plane][particle]
    std::vector<std::uint32_t> planeTouching;                       // [particle], bit per plane
    std::vector<std::vector<std::vector<WallContact>>> wallContacts;   // [wall][particle]
};

} // namespace softgrain::dem
