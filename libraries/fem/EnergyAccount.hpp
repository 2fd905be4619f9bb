#pragma once
// The energy account, updated every step at the integer time level t_n.
#include <algorithm>
#include <cmath>

namespace softgrain::fem {

struct EnergyAccount {
    double internal = 0;             // stored strain energy, sum of V0 W(F)
    double hourglass = 0;            // stored hourglass energy (stiffness control)
    double kinetic = 0;              // nodes and rigid bodies
    double externalWork = 0;         // loads, coupling forces, prescribed-motion reactions
    double eigenstrainWork = 0;      // energy put in by changing the eigenstrain at fixed F
    double damping = 0;              // dissipated by mass damping and kinetic damping
    double hourglassDissipation = 0; // dissipated by viscous hourglass control
    double initial = 0;              // internal + kinetic at the start

    double balanceError() const
    {
        return internal + hourglass + kinetic + damping + hourglassDissipation - externalWork - eigenstrainWork - initial;
    }
    // The scale the balance error is measured against.
    double scale() const
    {
        return std::max({std::abs(internal) + hourglass, kinetic, std::abs(externalWork), std::abs(eigenstrainWork),
                         damping + hourglassDissipation});
    }
    double relativeBalanceError() const
    {
        const double s = scale();
        return s > 0 ? std::abs(balanceError()) / s : 0.0;
    }
};

} // namespace softgrain::fem
