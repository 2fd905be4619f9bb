#pragma once
// Incomplete elliptic integrals of the first and second kind, by Carlson's symmetric forms
// (B. C. Carlson, "Numerical computation of real or complex elliptic integrals", Numer. Algorithms
// 10, 1995): duplication until the arguments agree to a few parts in 1e3, then a fifth-order
// series, which leaves a relative error near 1e-16.
namespace softgrain::postProcessing {

double carlsonRF(double x, double y, double z);
double carlsonRD(double x, double y, double z);

// F(phi | k) = int_0^phi dt / sqrt(1 - k^2 sin^2 t), for 0 <= k < 1.
double ellipticF(double phi, double k);
// E(phi | k) = int_0^phi sqrt(1 - k^2 sin^2 t) dt.
double ellipticE(double phi, double k);

} // namespace softgrain::postProcessing
