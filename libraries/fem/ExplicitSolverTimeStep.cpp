// ExplicitSolver's stable time step (element estimate, power iteration).
#include "fem/ExplicitSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <omp.h>

#include "fem/NodalAccess.hpp"

namespace softgrain::fem {

using namespace detail;

// ---------------------------------------------------------------- time step

double ExplicitSolver::elementTimeStepEstimate() const
{
    const double pWave = moduli_.pWave();
    const std::int64_t n = std::int64_t(mesh_.hexes.size());
    double smallest = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : smallest) num_threads(threadCount()) if (n >= kParallelThreshold)
    for (std::int64_t e = 0; e < n; ++e) {
        const Matrix38 xe = gather(state_.position, mesh_.hexes[e]);
        const double volume = hexVolume(xe);
        const double length = volume / largestFaceArea(xe);
        // The wave speed at the current density: the element keeps its mass as its volume
        // changes. With the reference density, a membrane shrunk by eps = -0.3 had its step
        // estimated at 0.7 of the start where the exact limit is 1/sqrt(0.7) of it, 1.7x too short;
        // an expanded one was estimated too long.
        // A folded cell (no volume left) has no stable step: 0, which the callers report as a
        // collapse (its density would be negative, its wave speed NaN, and the min would skip it).
        const double currentDensity = elementDensity_[e] * referenceVolume_[e] / volume;
        // Selective mass scaling slows the element's deformation modes by sqrt(1 + beta_e).
        const double slowing = selectiveBeta_.empty() ? 1.0 : std::sqrt(1.0 + selectiveBeta_[e]);
        smallest = std::min(smallest, volume > 0 ? slowing * length / std::sqrt(pWave / currentDensity) : 0.0);
    }
    return smallest;
}

ExplicitSolver::ElementHealth ExplicitSolver::mostCompressedElement() const
{
    ElementHealth worst;
    worst.volumeRatio = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < mesh_.hexes.size(); ++e) {
        const Matrix38 xe = gather(state_.position, mesh_.hexes[e]);
        const double ratio = hexVolume(xe) / referenceVolume_[e];
        if (ratio >= worst.volumeRatio) continue;
        worst.element = e;
        worst.volumeRatio = ratio;
        worst.meshCentre = gatherNodes(mesh_.nodes, mesh_.hexes[e]).rowwise().mean();
        for (int k = 0; k < 8; ++k) worst.nodes[k] = xe.col(k);
    }
    return worst;
}

double ExplicitSolver::smallestStressFreeVolumeRatio() const
{
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < results_.minJacobian.size(); ++e) {
        const double stretch = 1.0 + elementEigenstrain_[e];
        smallest = std::min(smallest, results_.minJacobian[e] / (stretch * stretch * stretch));
    }
    return smallest;
}

double ExplicitSolver::criticalTimeStep() const
{
    const double elementEstimate = elementTimeStepEstimate();
    // Calibrated again once the estimate has moved by a tenth either way: the estimate knows the
    // cells' shapes and masses but not how the material's tangent has changed (a St Venant-
    // Kirchhoff cube pulled to twice its length stiffens while its cells' density rises, and the
    // scaled estimate would come out above the exact limit).
    // Not on a folded mesh (estimate 0): its linearisation means nothing, and 0 is returned.
    const bool moved = calibratedCriticalStep_ > 0 && elementEstimate > 0 && std::abs(elementEstimate / calibrationElementEstimate_ - 1) > 0.1;
    if (calibratedCriticalStep_ == 0 || moved) {
        calibratedCriticalStep_ = criticalTimeStepByPowerIteration();
        calibrationElementEstimate_ = elementEstimate;
        ++calibrationCount_;
    }
    return calibratedCriticalStep_ * elementEstimate / calibrationElementEstimate_;
}

double ExplicitSolver::criticalTimeStepByPowerIteration(int iterations) const
{
    const std::size_t n = mass_.size();
    const NodalVectors& x0 = state_.position;
    // Characteristic length for the finite-difference step.
    double lengthScale = 0;
    for (std::size_t i = 0; i < n; ++i) lengthScale = std::max(lengthScale, (x0[i] - x0[0]).norm());
    NodalVectors u(n), xp(n), xm(n), fp(n), fm(n);
    NodalVectors zeroVelocity(n);
    // Deterministic start vector.
    for (std::size_t i = 0; i < n; ++i) {
        u.x[i] = std::sin(1.0 + 12.9898 * i);
        u.y[i] = std::sin(2.0 + 78.233 * i);
        u.z[i] = std::sin(3.0 + 37.719 * i);
    }
    // With selective mass scaling the iteration runs on M^-1 K with M the scaled mass, u <- M^-1 K u
    // (the consistent mass's solve, the reciprocal mass's H), and the quotient (Ku).M^-1(Ku) / u.Ku,
    // the Rayleigh quotient of K^1/2 M^-1 K^1/2. The nodes tied to a rigid body then move with it:
    // their share of K u accelerates the body (its mass and inertia) and they take its rigid
    // motion. (Taken as free nodes of their own lumped mass and no added mass, they made a mode of
    // their own at 1.4 times the unscaled step where the scaled elements allowed 5 times; held
    // still, as if the body were infinitely heavy, the limit came out too long on the 48 mm
    // finger, whose board is light: unstable at 0.9 of it.)
    const SelectiveMass* consistent = selectiveMass();
    const ReciprocalMass* reciprocal = reciprocalMass();
    const bool scaled = consistent || reciprocal;
    auto freeMask = [&](std::size_t i, int c) { return !(constrained_[i] & (1u << c)); };
    NodalVectors ku(n);
    double lambda = 0;
    for (int it = 0; it < iterations; ++it) {
        // Normalise in the lumped mass norm (the scaled masses' quotient needs no normalisation).
        double norm = 0;
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                if (!freeMask(i, c)) component(u, i, c) = 0;
                norm += mass_[i] * component(u, i, c) * component(u, i, c);
            }
        norm = std::sqrt(norm);
        const double h = 1e-7 * lengthScale;
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                component(u, i, c) /= norm;
                component(xp, i, c) = component(x0, i, c) + h * component(u, i, c);
                component(xm, i, c) = component(x0, i, c) - h * component(u, i, c);
            }
        auto rotations = state_.elementRotation;
        computeInternalForces(xp, zeroVelocity, rotations, fp, nullptr);
        rotations = state_.elementRotation;
        computeInternalForces(xm, zeroVelocity, rotations, fm, nullptr);
        // K u = (f(x + h u) - f(x - h u)) / 2h; Rayleigh quotient u.Ku (u is M-normalised).
        double uKu = 0;
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                const double k = (component(fp, i, c) - component(fm, i, c)) / (2 * h);
                uKu += component(u, i, c) * k;
                component(ku, i, c) = freeMask(i, c) ? k : 0.0;
                component(u, i, c) = k / mass_[i];
            }
        lambda = uKu;
        if (scaled) {
            // The first guess K u / m_lumped; a loose tolerance: the iteration only needs the direction.
            if (consistent) consistent->solve(ku, u, threadCount(), 1e-6);
            // The bodies' shares of K u: their force and moment about their centres.
            std::vector<std::array<Eigen::Vector3d, 2>> bodyShare(bodies_.size(), {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
            for (std::size_t b = 0; b < bodies_.size(); ++b)
                for (auto node : bodies_[b].nodes) {
                    bodyShare[b][0] += ku[node];
                    bodyShare[b][1] += (x0[node] - state_.rigidBodies[b].centre).cross(ku[node]);
                }
            if (reciprocal && bodiesInReciprocalMass()) {
                // With the bodies' motions in H, H moves the bodies and their nodes.
                NodalVectors generalized(reciprocal->size()), accelerations;
                for (std::size_t i = 0; i < n; ++i) generalized.set(i, bodyOfNode_[i] >= 0 ? Eigen::Vector3d::Zero() : ku[i]);
                for (std::size_t b = 0; b < bodies_.size(); ++b) {
                    generalized.set(reciprocal->bodyEntry(b), bodyShare[b][0]);
                    generalized.set(reciprocal->bodyEntry(b) + 1, bodyShare[b][1]);
                }
                reciprocal->accelerations(generalized, accelerations, threadCount(), bodyRotations());
                for (std::size_t i = 0; i < n; ++i) u.set(i, accelerations[i]);
            } else {
                if (reciprocal) reciprocal->accelerations(ku, u, threadCount());
                for (std::size_t b = 0; b < bodies_.size(); ++b) {   // the body's own mass and inertia
                    const TiedBody& body = bodies_[b];
                    const RigidBodyState& state = state_.rigidBodies[b];
                    const Eigen::Vector3d linear = bodyShare[b][0] / body.mass;
                    const Eigen::Vector3d angular = (state.rotation * body.inertia * state.rotation.transpose()).inverse() * bodyShare[b][1];
                    for (auto node : body.nodes) u.set(node, linear + angular.cross(x0[node] - state.centre));
                }
            }
            double kMk = 0;
            for (std::size_t i = 0; i < n; ++i) kMk += ku[i].dot(u[i]);
            lambda = kMk / uKu;
        }
    }
    return 2.0 / std::sqrt(lambda);
}

} // namespace softgrain::fem
