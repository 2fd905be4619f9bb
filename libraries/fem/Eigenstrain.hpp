#pragma once
// Isotropic eigenstrain eps(t) applied multiplicatively: F = Fe F_theta, F_theta = (1 + eps) I.
// The stored energy per reference volume is J_theta W(Fe) with J_theta = (1 + eps)^3, so a free
// element shrinks or swells by (1 + eps) in every direction without stress.
#include "core/RampLaw.hpp"

namespace softgrain::fem {

// The ramp laws are core's one table (core/RampLaw.hpp), shared with the particles' radius growth.
using core::RampShape;
using core::rampLawByName;
using core::rampLaws;

struct EigenstrainHistory {
    RampShape shape;
    double finalStrain;     // eps at tau = 1
    double startTime = 0;   // tau = (t - startTime) / duration, clamped to [0, 1]
    double duration = 1;

    double strainAt(double time) const;
};

// The paper's shrinkage law eps_s = gamma (T1 - T0) tau with gamma = -0.01 /K, T1 - T0 = 30 K,
// tau the normalised time (model.md: the literal reading, tau = t in seconds, gives eps = -3).
EigenstrainHistory paperShrinkage(double duration, double gamma = -0.01, double temperatureRise = 30.0);

} // namespace softgrain::fem
