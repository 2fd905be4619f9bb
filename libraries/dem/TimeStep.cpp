#include "dem/TimeStep.hpp"

#include "dem/EffectiveProperties.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace softgrain::dem {

double rayleighTimeStep(double radius, const Material& m)
{
    return std::numbers::pi * radius * std::sqrt(m.density / m.shearModulus()) / (0.1631 * m.poissonRatio + 0.8766);
}

double rayleighTimeStep(const ParticleData& p, const MaterialTable& materials)
{
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
        smallest = std::min(smallest, rayleighTimeStep(p.radius[i], materials[static_cast<std::size_t>(p.material[i])]));
    return smallest;
}

double hertzContactTime(double effectiveMass, double effectiveRadius, double effectiveModulus, double impactSpeed)
{
    return 2.868 * std::pow(effectiveMass * effectiveMass /
                                (effectiveRadius * effectiveModulus * effectiveModulus * impactSpeed),
                            0.2);
}

double hertzContactTime(const ParticleData& p, const MaterialTable& materials, double impactSpeed)
{
    // The contact time grows with mass and radius, so the smallest particle against itself
    // (per material) bounds it from below.
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& m = materials[static_cast<std::size_t>(p.material[i])];
        const double modulus = pairElasticity(m, m).effectiveModulus;
        shortest = std::min(shortest, hertzContactTime(0.5 * p.mass[i], 0.5 * p.radius[i], modulus, impactSpeed));
    }
    return shortest;
}

TimeStepAssessment checkTimeStep(double dt, const ParticleData& particles, const MaterialTable& materials,
                                 double largestImpactSpeed, const TimeStepLimits& limits)
{
    if (!(dt > 0.0))
        throw std::invalid_argument("time step must be positive");
    TimeStepAssessment a;
    a.rayleighFraction = dt / rayleighTimeStep(particles, materials);
    a.contactFraction = dt / hertzContactTime(particles, materials, largestImpactSpeed);
    std::ostringstream text;
    text << "time step " << dt << " s is " << a.rayleighFraction << " of the Rayleigh step and " << a.contactFraction
         << " of the Hertz contact time at " << largestImpactSpeed << " m/s";
    if (a.rayleighFraction > limits.refuseRayleighFraction || a.contactFraction > limits.refuseContactFraction) {
        text << "; refused above " << limits.refuseRayleighFraction << " of the Rayleigh step or "
             << limits.refuseContactFraction << " of the contact time: reduce it";
        throw std::invalid_argument(text.str());
    }
    if (a.rayleighFraction > limits.warnRayleighFraction || a.contactFraction > limits.warnContactFraction) {
        text << "; above the safe " << limits.warnRayleighFraction << " of the Rayleigh step or "
             << limits.warnContactFraction << " of the contact time";
        a.warning = text.str();
    }
    return a;
}

} // namespace softgrain::dem
