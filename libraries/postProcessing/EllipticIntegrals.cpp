#include "postProcessing/EllipticIntegrals.hpp"

#include <algorithm>
#include <cmath>

namespace softgrain::postProcessing {

double carlsonRF(double x, double y, double z)
{
    constexpr double tolerance = 0.0025;   // error ~ tolerance^6 / 4: below 1e-16
    double dx, dy, dz, mean;
    for (;;) {
        const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
        const double lambda = sx * (sy + sz) + sy * sz;
        x = 0.25 * (x + lambda);
        y = 0.25 * (y + lambda);
        z = 0.25 * (z + lambda);
        mean = (x + y + z) / 3.0;
        dx = (mean - x) / mean;
        dy = (mean - y) / mean;
        dz = (mean - z) / mean;
        if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) < tolerance) break;
    }
    const double e2 = dx * dy - dz * dz, e3 = dx * dy * dz;
    return (1.0 + (e2 / 24.0 - 0.1 - 3.0 * e3 / 44.0) * e2 + e3 / 14.0) / std::sqrt(mean);
}

double carlsonRD(double x, double y, double z)
{
    constexpr double tolerance = 0.0015;
    constexpr double c1 = 3.0 / 14.0, c2 = 1.0 / 6.0, c3 = 9.0 / 22.0, c4 = 3.0 / 26.0, c5 = 0.25 * c3, c6 = 1.5 * c4;
    double sum = 0.0, factor = 1.0, dx, dy, dz, mean;
    for (;;) {
        const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
        const double lambda = sx * (sy + sz) + sy * sz;
        sum += factor / (sz * (z + lambda));
        factor *= 0.25;
        x = 0.25 * (x + lambda);
        y = 0.25 * (y + lambda);
        z = 0.25 * (z + lambda);
        mean = 0.2 * (x + y + 3.0 * z);
        dx = (mean - x) / mean;
        dy = (mean - y) / mean;
        dz = (mean - z) / mean;
        if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) < tolerance) break;
    }
    const double ea = dx * dy, eb = dz * dz, ec = ea - eb, ed = ea - 6.0 * eb, ee = ed + ec + ec;
    return 3.0 * sum +
           factor * (1.0 + ed * (-c1 + c5 * ed - c6 * dz * ee) + dz * (c2 * ee + dz * (-c3 * ec + dz * c4 * ea))) / (mean * std::sqrt(mean));
}

double ellipticF(double phi, double k)
{
    const double s = std::sin(phi), c = std::cos(phi);
    return s * carlsonRF(c * c, 1.0 - k * k * s * s, 1.0);
}

double ellipticE(double phi, double k)
{
    const double s = std::sin(phi), c = std::cos(phi), q = 1.0 - k * k * s * s;
    return s * carlsonRF(c * c, q, 1.0) - k * k * s * s * s * carlsonRD(c * c, q, 1.0) / 3.0;
}

} // namespace softgrain::postProcessing
