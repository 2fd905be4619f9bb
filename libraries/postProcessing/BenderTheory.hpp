#pragma once
// The analytical two-layer bender of the paper's Eqs. 1-5 (model.md), the designer's first
// estimate before a coupled run.
//
// The two chambers, with what fills them, are the two layers of a bimetal strip (Timoshenko
// 1925) of thicknesses h1, h2 (default a1, a2), moduli E1, E2 and depth b. A mismatch strain
// dl = eps1 - eps2 bends it with the curvature (Eq. 1; I_k = b h_k^3 / 12)
//   1/rho = dl / ( (h1+h2)/2 + 2 (E1 I1 + E2 I2)/(h1+h2) (1/(E1 h1 b) + 1/(E2 h2 b)) )
// (b cancels). Sign: dl > 0 (chamber 1, at the smaller x, longer) makes chamber 1 the convex
// side, so the finger bends towards +x.
//
// Outputs:
// - phi_max = 180 L / (pi rho) (Eq. 5), the tip angle of the bent finger.
// - The constant-curvature arc: a uniform mismatch is a uniform bending moment, so the arc is the
//   exact shape of the free strip: delta_x = (1 - cos(L/rho)) rho, delta_z = L - rho sin(L/rho).
// - Our reading of Eq. 2, "the equivalent force": Timoshenko's layer force, the axial force each
//   layer carries, F = 2 (E1 I1 + E2 I2) / ((h1+h2) rho). Applied as a perpendicular tip load on
//   the composite strip (bending stiffness EI about its neutral axis), it gives the elastica
//   tip (Eqs. 3-4, Elastica.hpp). model.md does not give Eq. 2's exact form: this is a reading,
//   and the arc above is the exact pure-moment answer beside it.
// Displacements follow tipDisplacement's convention: delta = current - reference tip position,
// the finger hanging along -z, so delta_z > 0 as the tip rises.
namespace softgrain::postProcessing {

struct BenderLayers {
    double h1 = 0, h2 = 0;   // layer thicknesses in the bending direction, m
    double E1 = 0, E2 = 0;   // layer moduli, Pa
    double depth = 0;        // b, m
    double length = 0;       // L, m
};

struct BenderPrediction {
    double curvature = 0;          // 1/rho, 1/m, signed (> 0 bends towards +x)
    double phiMax = 0;             // deg, signed like the curvature
    double arcDeltaX = 0, arcDeltaZ = 0;   // m
    double layerForce = 0;         // F, N (magnitude)
    double bendingStiffness = 0;   // EI of the composite section, N m^2
    double loadParameter = 0;      // F L^2 / EI
    double elasticaTipAngle = 0;   // deg, signed
    double elasticaDeltaX = 0, elasticaDeltaZ = 0;   // m
};

// Eq. 1: the signed curvature for a mismatch strain dl = eps1 - eps2.
double timoshenkoCurvature(const BenderLayers& layers, double mismatchStrain);
// EI of the two-layer section about its (modulus-weighted) neutral axis.
double compositeBendingStiffness(const BenderLayers& layers);

struct ArcTip {
    double deltaX, deltaZ;
};
// Tip displacement of a cantilever of length L hanging along -z bent to a constant signed
// curvature (exact; the straight limit is handled without cancellation).
ArcTip constantCurvatureArc(double curvature, double length);

// Throws std::invalid_argument for a non-positive thickness, modulus, depth or length.
BenderPrediction predictBender(const BenderLayers& layers, double mismatchStrain);

} // namespace softgrain::postProcessing
