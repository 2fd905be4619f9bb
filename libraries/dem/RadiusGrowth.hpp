#pragma once
// Radius growth of the particles of one chamber, for the expansion mode: the paper's
// eps_e = alpha (T1 - T0) tau with tau the normalised time (model.md), r = r0 (1 + eps_e).
// The law is any of core's ramp laws by name (core/RampLaw.hpp: linear, smoothStep, step), the
// same table as the membrane's eigenstrain.
//
// Mass handling: the mass is kept constant (the material swells, it does not gain matter), so
// the density falls as 1/(1+eps_e)^3; the inertia follows the radius, I = 2/5 m r^2.
#include "core/RampLaw.hpp"
#include "dem/ParticleData.hpp"

#include <string>
#include <vector>

namespace softgrain::dem {

struct RadiusGrowthSettings {
    std::string law = "linear";
    double expansionCoefficient = 0.01; // alpha, 1/K
    double initialTemperature = 300.0;  // T0, K
    double finalTemperature = 330.0;    // T1, K
    double startTime = 0.0;             // s, tau = 0
    double endTime = 1.0;               // s, tau = 1
    int chamber = 0;                    // particles with this chamber id grow
};

class RadiusGrowth {
public:
    // Records the reference radii r0 of the growing particles; throws on an unknown law.
    RadiusGrowth(const RadiusGrowthSettings& settings, const ParticleData& particles);

    [[nodiscard]] double normalisedTime(double time) const;
    [[nodiscard]] double strain(double time) const; // eps_e
    // Sets r = r0 (1 + eps_e(time)) and I = 2/5 m r^2 for the growing particles.
    void apply(ParticleData& particles, double time) const;

private:
    RadiusGrowthSettings settings_;
    core::RampShape shape_;
    std::vector<std::size_t> growing_;
    std::vector<double> referenceRadius_;
};

} // namespace softgrain::dem
