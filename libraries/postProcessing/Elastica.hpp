#pragma once
// Large deflection of a cantilever under a tip load that stays perpendicular to the cantilever's
// initial axis (Bisshopp & Drucker, Q. Appl. Math. 3, 1945), the "elastica integrals" of the
// paper's Eqs. 3-4.
//
// With theta(s) the slope, EI theta'' = -P cos theta, theta(0) = 0, theta'(L) = 0. The
// substitution 1 + sin theta = 2 k^2 sin^2 t, k^2 = (1 + sin theta_L)/2, gives
//   sqrt(P L^2 / EI) = K(k) - F(t1 | k),                     sin t1 = 1 / (k sqrt 2)
//   deflection (perpendicular to the initial axis) / L = 1 - 2 (E(k) - E(t1 | k)) / sqrt(P L^2/EI)
//   projection on the initial axis / L              = sqrt(2 sin theta_L) / sqrt(P L^2/EI)
// The tip slope stays below 90 degrees for every finite load.
namespace softgrain::postProcessing {

struct TipLoadElastica {
    double loadParameter = 0;   // P L^2 / EI
    double tipAngle = 0;        // theta_L, rad
    double deflection = 0;      // tip deflection perpendicular to the initial axis, / L
    double projection = 0;      // tip position along the initial axis, / L (1 - shortening)
};

// The shape for a given tip slope theta_L in [0, pi/2).
TipLoadElastica elasticaForTipAngle(double tipAngle);
// The shape for a given load parameter P L^2/EI >= 0 (the tip slope found by bisection).
TipLoadElastica elasticaForLoad(double loadParameter);

} // namespace softgrain::postProcessing
