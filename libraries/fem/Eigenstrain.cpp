#include "fem/Eigenstrain.hpp"

#include <algorithm>

namespace softgrain::fem {

double EigenstrainHistory::strainAt(double time) const
{
    if (time <= startTime) return 0.0;
    const double tau = std::clamp((time - startTime) / duration, 0.0, 1.0);
    return finalStrain * shape(tau);
}

EigenstrainHistory paperShrinkage(double duration, double gamma, double temperatureRise)
{
    return {rampLawByName("linear"), gamma * temperatureRise, 0.0, duration};
}

} // namespace softgrain::fem
