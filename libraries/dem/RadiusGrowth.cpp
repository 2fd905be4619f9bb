#include "dem/RadiusGrowth.hpp"

#include <algorithm>
#include <stdexcept>

namespace softgrain::dem {

RadiusGrowth::RadiusGrowth(const RadiusGrowthSettings& settings, const ParticleData& particles)
    : settings_(settings), shape_(core::rampLawByName(settings.law))
{
    if (!(settings.endTime > settings.startTime))
        throw std::invalid_argument("radius growth: endTime must be after startTime");
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.chamber[i] == settings.chamber) {
            growing_.push_back(i);
            referenceRadius_.push_back(particles.radius[i]);
        }
}

double RadiusGrowth::normalisedTime(double time) const
{
    if (time <= settings_.startTime) return 0.0;   // the step law is 1 at tau = 0: nothing before the start
    const double tau = std::clamp((time - settings_.startTime) / (settings_.endTime - settings_.startTime), 0.0, 1.0);
    return shape_(tau);
}

double RadiusGrowth::strain(double time) const
{
    return settings_.expansionCoefficient * (settings_.finalTemperature - settings_.initialTemperature) *
           normalisedTime(time);
}

void RadiusGrowth::apply(ParticleData& p, double time) const
{
    const double scale = 1.0 + strain(time);
    for (std::size_t k = 0; k < growing_.size(); ++k) {
        const std::size_t i = growing_[k];
        p.radius[i] = referenceRadius_[k] * scale;
        p.inertia[i] = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
    }
}

} // namespace softgrain::dem
