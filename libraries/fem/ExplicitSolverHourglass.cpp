// ExplicitSolver's hourglass measure: how far the one-point element's hourglass modes have grown, measured
// against the physical stabilisation whatever control the run uses (for the coupled solver's
// health check: with hourglass control off, those modes cost nothing and grow unseen).
#include "fem/ExplicitSolver.hpp"

#include "fem/NodalAccess.hpp"

namespace softgrain::fem {

using namespace detail;

double ExplicitSolver::physicalHourglassEnergy() const
{
    if (options_.formulation != Formulation::onePointHourglass) return 0.0;
    // At the configuration of the last force evaluation (t_n), where energy() has the strain
    // energy it is compared with: a step leaves the positions at t_(n+1) already, and a load that
    // comes suddenly (a particle's first impact on the membrane) would otherwise show a step's
    // worth of hourglass energy against no strain energy at all.
    const bool physical = options_.hourglass.type == HourglassType::stiffness && options_.hourglass.coefficient == 1.0;
    if (physical) return state_.energy.hourglass;
    const HourglassControl reference{HourglassType::stiffness, 1.0};
    const double dt = state_.previousStep; // x_n = x_(n+1) - dt v_(n+1/2), tied and constrained nodes included
    double energy = 0;
    for (std::size_t e = 0; e < mesh_.hexes.size(); ++e) {
        const mesh::Hex& hex = mesh_.hexes[e];
        // The element data at physical stiffness, rebuilt from the reference mesh (this runs at
        // health checks only, not every step).
        const OnePointElement el = makeOnePointElement(gatherNodes(mesh_.nodes, hex), moduli_, elementDensity_[e], reference);
        const Matrix38 x = gather(state_.position, hex) - dt * gather(state_.velocity, hex);
        // The co-rotated frame, from the run's tracked one converged further (the viscous
        // control does not track one).
        Eigen::Quaterniond rotation = state_.elementRotation[e];
        const Eigen::Matrix3d R = trackRotation(x * el.gradient.transpose(), rotation, 20);
        const Eigen::Matrix<double, 3, 4> q = el.localAxes.transpose() * R.transpose() * (x * el.hourglassVectors.transpose());
        Eigen::Matrix<double, 3, 4> generalised;
        energy += hourglassStiffnessEnergy(el, q, generalised);
    }
    return energy;
}

} // namespace softgrain::fem
