#include "postProcessing/Elastica.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "postProcessing/EllipticIntegrals.hpp"

namespace softgrain::postProcessing {

TipLoadElastica elasticaForTipAngle(double tipAngle)
{
    if (!(tipAngle >= 0.0 && tipAngle < std::numbers::pi / 2))
        throw std::invalid_argument("elastica: the tip slope of a perpendicular tip load lies in [0, 90) degrees");
    if (tipAngle == 0.0) return {0.0, 0.0, 0.0, 1.0};
    const double k = std::sqrt(0.5 * (1.0 + std::sin(tipAngle)));
    const double t1 = std::asin(1.0 / (k * std::numbers::sqrt2));
    const double halfPi = std::numbers::pi / 2;
    const double root = ellipticF(halfPi, k) - ellipticF(t1, k);   // sqrt(P L^2 / EI)
    const double deflection = 1.0 - 2.0 * (ellipticE(halfPi, k) - ellipticE(t1, k)) / root;
    return {root * root, tipAngle, deflection, std::sqrt(2.0 * std::sin(tipAngle)) / root};
}

TipLoadElastica elasticaForLoad(double loadParameter)
{
    if (!(loadParameter >= 0.0) || !std::isfinite(loadParameter)) throw std::invalid_argument("elastica: the load parameter must be >= 0");
    if (loadParameter == 0.0) return elasticaForTipAngle(0.0);
    // The load parameter grows monotonically with the tip slope, without bound towards 90 degrees.
    double low = 0.0, high = std::numbers::pi / 2;
    for (int i = 0; i < 200 && high - low > 1e-15; ++i) {
        const double mid = 0.5 * (low + high);
        (elasticaForTipAngle(mid).loadParameter < loadParameter ? low : high) = mid;
    }
    auto result = elasticaForTipAngle(0.5 * (low + high));
    result.loadParameter = loadParameter;
    return result;
}

} // namespace softgrain::postProcessing
