#pragma once
// What system/packParticlesDict asks for, as plain values, checked before any work.
#include "core/Dictionary.hpp"
#include "dem/Material.hpp"
#include "dem/Vec3.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace softgrain::packing {

struct DiameterDistribution {
    double smallest = 0.0; // m; equal to largest for a single size
    double largest = 0.0;
    [[nodiscard]] double meanVolume() const; // of a sphere with diameter uniform in [smallest, largest]
};

struct ChamberRequest {
    std::string name;               // face group of constant/membrane.msh, e.g. chamber1
    int chamberId = 0;              // the number in the name: what 0/particles calls it
    int material = 0;               // index into the particle materials
    DiameterDistribution diameter;
    std::optional<std::size_t> count;
    std::optional<double> solidFraction;
    // `count sameAs chamber2;`: as many particles as that chamber gets (the paper's reading,
    // docs/model.md "Two readings of the fill"): resolved by plannedCounts.
    std::optional<std::string> countSameAs;
    std::uint64_t seed = 1;
};

enum class SettlingMode { gravity, compression };

struct SettlingRequest {
    SettlingMode mode = SettlingMode::gravity;
    dem::Vec3 gravity{0.0, 0.0, -9.81};
    double insertionSolidFraction = 0.25; // particles are inserted shrunk to this fraction, then grown
    double growthTime = 0.02;             // s
    double kineticEnergyPerParticle = 1e-11; // J: settled below this mean
    double maxTime = 0.5;                 // s of settling before giving up
    double timeStepFraction = 0.2;        // of the Rayleigh step
    // Largest overlap (of a radius) a settled bed may keep, if given: a bed still compressed past
    // it was asked for more particles than its cavity holds at rest and is refused. Not given, a
    // compressed bed is only reported (docs/dem.md, "An overfilled chamber").
    std::optional<double> maxOverlap;
};

struct PackingRequest {
    std::vector<ChamberRequest> chambers;
    SettlingRequest settling;
};

// Highest solid fraction a random packing of spheres reaches (random close packing).
inline constexpr double randomClosePacking = 0.64;

// The volume ratio J = V0 / V at which a bed of this solid fraction reaches random close packing
// when its chamber shrinks around it: a chamber cannot shrink further without squeezing it.
inline double jammingVolumeRatio(double solidFraction) { return randomClosePacking / solidFraction; }

// A number for a message: 4 significant digits ("0.7", "7.2e-05").
std::string shortNumber(double value);

// Reads and checks the dictionary; chamber sub-dictionaries are those named chamber<N>.
PackingRequest readPackingRequest(const core::Dictionary& dict, const dem::MaterialTable& materials);

} // namespace softgrain::packing
