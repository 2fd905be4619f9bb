#include "postProcessing/BenderTheory.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "postProcessing/Elastica.hpp"

namespace softgrain::postProcessing {
namespace {

void check(const BenderLayers& l)
{
    for (const double v : {l.h1, l.h2, l.E1, l.E2, l.depth, l.length})
        if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument("benderTheory: thicknesses, moduli, depth and length must be positive");
}

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

} // namespace

double timoshenkoCurvature(const BenderLayers& l, double mismatchStrain)
{
    check(l);
    const double h = l.h1 + l.h2;
    const double i1 = l.h1 * l.h1 * l.h1 / 12.0, i2 = l.h2 * l.h2 * l.h2 / 12.0;   // per unit depth: b cancels
    const double denominator = h / 2.0 + 2.0 * (l.E1 * i1 + l.E2 * i2) / h * (1.0 / (l.E1 * l.h1) + 1.0 / (l.E2 * l.h2));
    return mismatchStrain / denominator;
}

double compositeBendingStiffness(const BenderLayers& l)
{
    check(l);
    // Layer 1 occupies [0, h1], layer 2 [h1, h1 + h2]; parallel-axis theorem about the neutral axis.
    const double c1 = l.h1 / 2.0, c2 = l.h1 + l.h2 / 2.0;
    const double a1 = l.E1 * l.h1, a2 = l.E2 * l.h2;
    const double neutral = (a1 * c1 + a2 * c2) / (a1 + a2);
    return l.depth * (l.E1 * l.h1 * l.h1 * l.h1 / 12.0 + a1 * (c1 - neutral) * (c1 - neutral) + l.E2 * l.h2 * l.h2 * l.h2 / 12.0 +
                      a2 * (c2 - neutral) * (c2 - neutral));
}

ArcTip constantCurvatureArc(double curvature, double length)
{
    const double angle = curvature * length;
    // (1 - cos a)/k = 2 sin^2(a/2)/k and L - sin(a)/k, written to stay accurate as k -> 0.
    if (std::abs(angle) < 1e-4) {
        const double a2 = angle * angle;
        return {length * angle / 2.0 * (1.0 - a2 / 12.0), length * a2 / 6.0 * (1.0 - a2 / 20.0)};
    }
    const double half = std::sin(angle / 2.0);
    return {2.0 * half * half / curvature, length - std::sin(angle) / curvature};
}

BenderPrediction predictBender(const BenderLayers& l, double mismatchStrain)
{
    BenderPrediction p;
    p.curvature = timoshenkoCurvature(l, mismatchStrain);
    p.phiMax = degrees(p.curvature * l.length);
    const auto arc = constantCurvatureArc(p.curvature, l.length);
    p.arcDeltaX = arc.deltaX;
    p.arcDeltaZ = arc.deltaZ;

    const double h = l.h1 + l.h2;
    const double i1 = l.depth * l.h1 * l.h1 * l.h1 / 12.0, i2 = l.depth * l.h2 * l.h2 * l.h2 / 12.0;
    p.layerForce = 2.0 * (l.E1 * i1 + l.E2 * i2) / h * std::abs(p.curvature);
    p.bendingStiffness = compositeBendingStiffness(l);
    p.loadParameter = p.layerForce * l.length * l.length / p.bendingStiffness;
    const auto shape = elasticaForLoad(p.loadParameter);
    const double sign = p.curvature < 0 ? -1.0 : 1.0;
    p.elasticaTipAngle = sign * degrees(shape.tipAngle);
    p.elasticaDeltaX = sign * shape.deflection * l.length;
    p.elasticaDeltaZ = (1.0 - shape.projection) * l.length;
    return p;
}

} // namespace softgrain::postProcessing
