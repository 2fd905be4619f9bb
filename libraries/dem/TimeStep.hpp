#pragma once
// Stable time-step estimates for Hertz contact and a check of a chosen step.
//
// Rayleigh: the time a Rayleigh wave needs to cross a particle, pi r sqrt(rho/G) /
// (0.1631 nu + 0.8766) (Li, Xu & Thornton 2005); DEM practice keeps dt below 0.2 of it.
// Hertz: the duration of a head-on impact at the largest expected speed,
// t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5); Verlet integration needs some tens of steps per contact.
//
// checkTimeStep warns above 0.2 of the Rayleigh step or 1/20 of the Hertz contact time and
// refuses (throws std::invalid_argument) above the full Rayleigh step or 1/5 of the contact time,
// where a contact spans too few steps to resolve the force at all.
#include "dem/Material.hpp"
#include "dem/ParticleData.hpp"

#include <optional>
#include <string>

namespace softgrain::dem {

[[nodiscard]] double rayleighTimeStep(double radius, const Material& material);
// Smallest Rayleigh step over the particles.
[[nodiscard]] double rayleighTimeStep(const ParticleData& particles, const MaterialTable& materials);
[[nodiscard]] double hertzContactTime(double effectiveMass, double effectiveRadius, double effectiveModulus,
                                      double impactSpeed);
// Contact time of the two smallest, softest particles meeting head-on at impactSpeed.
[[nodiscard]] double hertzContactTime(const ParticleData& particles, const MaterialTable& materials,
                                      double impactSpeed);

struct TimeStepLimits {
    double warnRayleighFraction = 0.2;
    double refuseRayleighFraction = 1.0;
    double warnContactFraction = 1.0 / 20.0;
    double refuseContactFraction = 1.0 / 5.0;
};

struct TimeStepAssessment {
    double rayleighFraction = 0.0; // dt / Rayleigh step
    double contactFraction = 0.0;  // dt / Hertz contact time
    std::optional<std::string> warning;
};

// Throws std::invalid_argument with both fractions when dt is refused.
TimeStepAssessment checkTimeStep(double dt, const ParticleData& particles, const MaterialTable& materials,
                                 double largestImpactSpeed, const TimeStepLimits& limits = {});

} // namespace softgrain::dem
