// ExplicitSolver: the central-difference step, rigid bodies, health checks, restart.
#include "fem/ExplicitSolver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <omp.h>

#include "fem/NodalAccess.hpp"
#include "fem/ParallelReduce.hpp"

namespace softgrain::fem {

using namespace detail;

namespace {
constexpr std::int64_t kEnergyCheckFirstStep = 10;   // checkEnergy's first checked step

} // namespace

// ---------------------------------------------------------------- the step

// The velocity update's sums over the nodes, each named; deterministicSum adds them as an array in
// a fixed order, so that the result does not depend on the thread count.
struct ExplicitSolver::NodeSums {
    double externalWork = 0;          // of the external forces over [t_(n-1), t_n] (trapezoidal)
    double dampingDissipation = 0;    // minus the damping forces' work over the same interval
    double outOfBalanceSquared = 0;   // |fext - fint|^2 on the free components
    double appliedSquared = 0;        // |fext|^2 on the free components
    double kineticProduct = 0;        // 1/2 v_(n-1/2) M v_(n+1/2): the kinetic energy at t_n
    double stoppableKinetic = 0;      // the same over the components kinetic damping may stop
    double stiffnessQuotient = 0;     // dx.K dx of the last increment (Underwood)
    double massQuotient = 0;          // dx.M dx of the same increment
    double reactionSquared = 0;       // |fint|^2 on the prescribed components: the reactions

    static constexpr std::size_t kCount = 9;
    std::array<double, kCount> toArray() const
    {
        return {externalWork, dampingDissipation, outOfBalanceSquared, appliedSquared, kineticProduct,
                stoppableKinetic, stiffnessQuotient, massQuotient, reactionSquared};
    }
    static NodeSums fromArray(const std::array<double, kCount>& a) { return {a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]}; }
};

void ExplicitSolver::checkElements(double dt) const
{
    std::size_t worst = 0;
    for (std::size_t e = 1; e < results_.minJacobian.size(); ++e)
        if (!(results_.minJacobian[e] >= results_.minJacobian[worst])) worst = e;
    const double J = results_.minJacobian[worst];
    if (J > 0) return;
    std::ostringstream msg;
    msg << "inverted element " << worst << " (det F = " << J << ") at step " << state_.stepCount << ", t = " << state_.time << " s";
    // An unstable step grows the highest modes several-fold per step, so it often folds an
    // element before the balance error crosses its tolerance: report it as what it is.
    const EnergyAccount& e = state_.energy;
    const bool growing = e.scale() >= energyFloor_ &&
                         (e.relativeBalanceError() > 0.1 * options_.energyBalanceTolerance || kineticGrowth_ > 4.0);
    if (growing) {
        msg << " while the energy was growing out of balance (balance error " << 100 * e.relativeBalanceError()
            << "%, kinetic energy x" << kineticGrowth_ << " in one step). The time step " << dt
            << " s is likely above the stability limit";
        // On a folded mesh the estimate is meaningless (an inverted element has no positive
        // critical step), so it is quoted only when it is one.
        const double estimate = criticalTimeStep();
        if (std::isfinite(estimate) && estimate > 0)
            msg << " (estimate " << estimate << " s)";
        msg << ": use stableTimeStep()";
        throw InstabilityError(msg.str());
    }
    msg << ": the mesh folded; reduce the load rate or the time step, or refine the mesh";
    throw InvertedElementError(msg.str());
}

void ExplicitSolver::checkEnergy(double dt) const
{
    const EnergyAccount& e = state_.energy;
    const double values[] = {e.internal, e.hourglass, e.kinetic, e.externalWork, e.eigenstrainWork, e.damping};
    const bool finite = std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); });
    // With selective mass scaling, not over the first steps of a run: a load that starts at full
    // rate (the tests' 10 ms ramps at the scaled mass's step of 0.12 ms, five times the lumped one)
    // is booked there with an error of 5 to 7 % of the then tiny energies, which the later steps
    // absorb (0.1 to 0.9 % from step 15 on). An unstable step grows its highest modes several-fold
    // per step, so the checks from step 10 on still catch it (and the element check every step).
    const bool startingUp = massIsScaled() && state_.stepCount < kEnergyCheckFirstStep;
    if (finite && (startingUp || e.scale() < energyFloor_ || e.relativeBalanceError() <= options_.energyBalanceTolerance)) return;
    std::ostringstream msg;
    msg << "unstable run stopped at step " << state_.stepCount << ", t = " << state_.time << " s: ";
    if (!finite)
        msg << "an energy is not finite (NaN or infinity)";
    else
        msg << "energy balance error " << e.balanceError() << " J is " << 100 * e.relativeBalanceError() << "% of the energy scale "
            << e.scale() << " J (tolerance " << 100 * options_.energyBalanceTolerance << "%)";
    msg << "; kinetic " << e.kinetic << " J, internal " << e.internal << " J, external work " << e.externalWork << " J. ";
    // The step is the likely cause only when it is not well below the estimated limit: a coupled
    // run stopped here at 0.56 of the estimate (8 mm particles striking the membrane early in the
    // ramp), where "above the stability limit" would send the user to the wrong knob.
    const double estimate = criticalTimeStep();
    if (std::isfinite(estimate) && estimate > 0 && dt < 0.9 * estimate)
        msg << "The time step " << dt << " s is below the estimated stability limit (" << estimate
            << " s), so the step is probably not the cause: the loads changed faster than the membrane's energy account"
               " follows (impacts of heavy particles, a snap-through of the wall, a load applied too fast); a longer"
               " actuationTime or more membraneDamping";
    else
        msg << "The time step " << dt << " s is likely above the stability limit (estimate " << estimate << " s): use stableTimeStep()";
    throw InstabilityError(msg.str());
}

double ExplicitSolver::advanceRigidBodies(double dtAverage, double dt, bool first, double& kineticAtStep)
{
    kineticAtStep = 0;
    double kinetic = 0;
    const double alpha = dampingCoefficient();
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const TiedBody& body = bodies_[b];
        RigidBodyState& s = state_.rigidBodies[b];
        Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
        Eigen::Vector3d applied = Eigen::Vector3d::Zero();
        Eigen::Vector3d internalForce = Eigen::Vector3d::Zero(), internalTorque = Eigen::Vector3d::Zero();
        for (auto n : body.nodes) {
            const Eigen::Vector3d f = externalForce_[n] - internalForce_[n];
            const Eigen::Vector3d arm = state_.position[n] - s.centre;
            force += f;
            applied += externalForce_[n];
            torque += arm.cross(f);
            internalForce += internalForce_[n];
            internalTorque += arm.cross(internalForce_[n]);
        }
        // Underwood's quotient, rigid-body part: increment times change of the internal force.
        if (!first) {
            const Eigen::Vector3d move = state_.previousStep * s.velocity, turn = state_.previousStep * s.angularVelocity;
            bodyStiffnessQuotient_ += move.dot(internalForce - s.previousInternalForce) + turn.dot(internalTorque - s.previousInternalTorque);
            bodyMassQuotient_ += body.mass * move.squaredNorm() + turn.dot(s.rotation * body.inertia * s.rotation.transpose() * turn);
        }
        s.previousInternalForce = internalForce;
        s.previousInternalTorque = internalTorque;
        // The body's net force is its out-of-balance in a quasi-static run.
        bodyOutOfBalance_ += force.squaredNorm();
        bodyExternal_ += applied.squaredNorm();
        const Eigen::Matrix3d inertiaWorld = s.rotation * body.inertia * s.rotation.transpose();
        const double damp = 0.5 * alpha * dtAverage;
        // v_(n-1/2), kept before the update: the kinetic product and the damping's midpoint need it.
        const Eigen::Vector3d oldVelocity = s.velocity, oldAngular = s.angularVelocity;
        if (bodiesInReciprocalMass()) {
            // The accelerations are H's, and the momenta, kept in two tied nodes' entries, are
            // updated as the nodes' are: M ((1 + damp) v_(n+1/2) - (1 - damp) v_(n-1/2)) = dt f,
            // the angular one by the moment without the gyroscopic part (d(J w)/dt = moment).
            const std::size_t entry = reciprocalMass()->bodyEntry(b);
            const auto [linearSlot, angularSlot] = bodyMomentumNodes(b);
            const Eigen::Vector3d oldMomentum = state_.momentum[linearSlot], oldAngularMomentum = state_.momentum[angularSlot];
            s.velocity = ((1 - damp) * s.velocity + dtAverage * generalizedAcceleration_[entry]) / (1 + damp);
            s.angularVelocity = ((1 - damp) * s.angularVelocity + dtAverage * generalizedAcceleration_[entry + 1]) / (1 + damp);
            const Eigen::Vector3d momentum = ((1 - damp) * oldMomentum + dtAverage * force) / (1 + damp);
            const Eigen::Vector3d angularMomentum = ((1 - damp) * oldAngularMomentum + dtAverage * torque) / (1 + damp);
            state_.momentum.set(linearSlot, momentum);
            state_.momentum.set(angularSlot, angularMomentum);
            const Eigen::Vector3d vBefore = first ? (2.0 * oldVelocity - s.velocity).eval() : oldVelocity;
            const Eigen::Vector3d wBefore = first ? (2.0 * oldAngular - s.angularVelocity).eval() : oldAngular;
            kineticAtStep += 0.5 * vBefore.dot(momentum) + 0.5 * wBefore.dot(angularMomentum);
            bodyDissipation_ += alpha * dtAverage * 0.25 *
                                ((oldVelocity + s.velocity).dot(oldMomentum + momentum) + (oldAngular + s.angularVelocity).dot(oldAngularMomentum + angularMomentum));
            s.centre += dt * s.velocity;
            s.rotation = rotationFromVector(dt * s.angularVelocity) * s.rotation;
            kinetic += 0.5 * s.velocity.dot(momentum) + 0.5 * s.angularVelocity.dot(angularMomentum);
            continue;
        }
        s.velocity = ((1 - damp) * s.velocity + dtAverage * force / body.mass) / (1 + damp);
        s.angularVelocity = ((1 - damp) * s.angularVelocity + dtAverage * inertiaWorld.inverse() * (torque - gyroscopicMoment(b))) / (1 + damp);
        const Eigen::Vector3d vBefore = first ? (2.0 * oldVelocity - s.velocity).eval() : oldVelocity;
        const Eigen::Vector3d wBefore = first ? (2.0 * oldAngular - s.angularVelocity).eval() : oldAngular;
        kineticAtStep += 0.5 * body.mass * vBefore.dot(s.velocity) + 0.5 * wBefore.dot(inertiaWorld * s.angularVelocity);
        // Damping dissipation of the body, midpoint rule (the nodes use the exact trapezoidal form).
        const Eigen::Vector3d vMid = 0.5 * (oldVelocity + s.velocity), wMid = 0.5 * (oldAngular + s.angularVelocity);
        bodyDissipation_ += alpha * dtAverage * (body.mass * vMid.squaredNorm() + wMid.dot(inertiaWorld * wMid));
        s.centre += dt * s.velocity;
        s.rotation = rotationFromVector(dt * s.angularVelocity) * s.rotation;
        kinetic += 0.5 * body.mass * s.velocity.squaredNorm() + 0.5 * s.angularVelocity.dot(inertiaWorld * s.angularVelocity);
    }
    return kinetic;
}

double ExplicitSolver::bodyKineticStoppable(const std::vector<RigidBodyState>& atStart) const
{
    // 1/2 v_(n-1/2) M v_(n+1/2) of the rigid bodies (state_ holds the new half-step velocities).
    double kinetic = 0;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const RigidBodyState& before = atStart[b];
        const RigidBodyState& after = state_.rigidBodies[b];
        if (bodiesInReciprocalMass()) {   // the momenta at t_(n+1/2), from the update
            const auto [linearSlot, angularSlot] = bodyMomentumNodes(b);
            kinetic += 0.5 * before.velocity.dot(state_.momentum[linearSlot]) + 0.5 * before.angularVelocity.dot(state_.momentum[angularSlot]);
            continue;
        }
        const Eigen::Matrix3d inertiaWorld = before.rotation * bodies_[b].inertia * before.rotation.transpose();
        kinetic += 0.5 * bodies_[b].mass * before.velocity.dot(after.velocity) +
                   0.5 * before.angularVelocity.dot(inertiaWorld * after.angularVelocity);
    }
    return kinetic;
}

void ExplicitSolver::step(double dt)
{
    if (!(dt > 0)) throw std::invalid_argument("ExplicitSolver::step: the time step must be positive");
    const double t = state_.time;
    const int threads = threadCount();
    const bool first = state_.stepCount == 0;
    const StepTimes times{.dt = dt,
                          .dtAverage = first ? 0.5 * dt : 0.5 * (state_.previousStep + dt),
                          .dtPrevious = first ? 0.0 : state_.previousStep,
                          .first = first};

    // 1. Eigenstrain, internal forces and external loads at t_n.
    setElementEigenstrain(t);
    computeInternalForces(state_.position, state_.velocity, state_.elementRotation, internalForce_, &results_);
    checkElements(dt);
    assembleExternalForces(t);
    const double alpha = dampingCoefficient();

    // 2. The prescribed components' reactions (into fext), the accelerations of a scaled mass,
    //    and the velocities at t_(n+1/2) with the sums of the energy account and the residual.
    const std::vector<double> prescribedVelocity = prescribeComponents(times, alpha);
    if (massIsScaled()) scaledMassAccelerations(threads);
    const NodeSums sums = advanceVelocities(times, alpha, threads);
    for (std::size_t k = 0; k < constraints_.size(); ++k)
        component(state_.velocity, constraints_[k].node, constraints_[k].component) = prescribedVelocity[k];

    // 3. Rigid bodies (their nodes' forces go to them).
    const std::vector<RigidBodyState> bodiesAtStart = state_.rigidBodies;
    double bodyKineticAtStep = 0;
    bodyOutOfBalance_ = bodyExternal_ = bodyStiffnessQuotient_ = bodyMassQuotient_ = 0;
    double kineticHalf = advanceRigidBodies(times.dtAverage, dt, first, bodyKineticAtStep);
    if (options_.adaptiveDamping) adaptDamping(sums.stiffnessQuotient + bodyStiffnessQuotient_, sums.massQuotient + bodyMassQuotient_, dt);
    outOfBalance_ = std::sqrt(sums.outOfBalanceSquared + bodyOutOfBalance_);
    externalNorm_ = std::sqrt(sums.appliedSquared + bodyExternal_);
    reactionNorm_ = std::sqrt(sums.reactionSquared);
    kineticHalf += halfStepKineticEnergy(threads);

    // 4. Kinetic damping (dynamic relaxation, Cundall): at a peak of the kinetic energy the
    //    structure is near a static equilibrium; all free motion is stopped there.
    const double dissipated = sums.dampingDissipation + state_.pendingDissipation + bodyDissipation_;
    bodyDissipation_ = 0;
    state_.pendingDissipation = 0;
    // Stopping the motion changes the integrator's energy by minus the kinetic product
    // 1/2 v_(n-1/2) M v_(n+1/2), which is negative when high modes dominate near the step limit:
    // stop only when it removes energy, or the damping would pump the highest modes.
    const double stoppable = sums.stoppableKinetic + bodyKineticStoppable(bodiesAtStart);
    if (options_.kineticDamping && !first && kineticHalf < state_.previousKinetic && stoppable > 0) {
        // The kinetic energy of t_n is still on the books at t_n; from t_(n+1) on it is dissipated.
        state_.pendingDissipation = stoppable;
        kineticHalf = 0;
        stopFreeMotion(bodiesAtStart);
    }

    // 5. Positions at t_(n+1), the energy account at t_n, and what the next step starts from.
    advancePositions(dt, threads);
    bookEnergy(sums, dissipated, bodyKineticAtStep, times, threads);
    keepForNextStep(dt, kineticHalf);
    checkEnergy(dt);
}

std::vector<double> ExplicitSolver::prescribeComponents(const StepTimes& times, double alpha)
{
    // The work of the external forces over [t_(n-1), t_n] is booked with these reactions in fext.
    const double t = state_.time, dt = times.dt;
    const NodalVectors& x = state_.position;
    const NodalVectors& v = state_.velocity;
    std::vector<double> prescribedVelocity(constraints_.size());
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
        const Constraint& c = constraints_[k];
        const double reference = c.component == 0 ? mesh_.nodes.x[c.node] : (c.component == 1 ? mesh_.nodes.y[c.node] : mesh_.nodes.z[c.node]);
        const double current = component(x, c.node, c.component);
        const double target = c.displacement ? reference + (*c.displacement)(t + dt) : current;
        const double vOld = component(v, c.node, c.component);
        const double vNew = (target - current) / dt;
        prescribedVelocity[k] = vNew;
        const double m = mass_[c.node];
        // The reaction R that satisfies m (vNew - vOld)/dt_avg = fext + R - fint - alpha m v_avg.
        component(externalForce_, c.node, c.component) = m * (vNew - vOld) / times.dtAverage + alpha * m * 0.5 * (vNew + vOld) +
                                                         component(internalForce_, c.node, c.component);
    }
    return prescribedVelocity;
}

void ExplicitSolver::scaledMassAccelerations(int threads)
{
    // By the consistent mass's solve (the last step's as the first guess) or the reciprocal
    // mass's products; the momenta M v_(n-1/2) are carried from the last step (computed from the
    // velocities at a start or a restart that has none).
    const std::size_t nNodes = mass_.size();
    const NodalVectors& fint = internalForce_;
    const NodalVectors& fext = externalForce_;
    const bool bodies = bodiesInReciprocalMass();
    const std::size_t size = bodies ? reciprocalMass()->size() : nNodes;
    if (residualForce_.size() != size) residualForce_ = NodalVectors(size);
#pragma omp parallel for schedule(static) num_threads(threads) if (nNodes >= 8 * kParallelThreshold)
    for (std::int64_t i = 0; i < std::int64_t(nNodes); ++i)
        residualForce_.set(i, bodyOfNode_[i] >= 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(fext[i] - fint[i]));
    if (state_.acceleration.size() != nNodes) state_.acceleration = NodalVectors(nNodes);
    if (const SelectiveMass* consistent = selectiveMass()) {
        massSolveIterations_ += consistent->solve(residualForce_, state_.acceleration, threads);
        ++massSolves_;
    } else if (bodies) {
        // The bodies' loads after the nodes' forces; H gives the bodies' accelerations too.
        for (std::size_t b = 0; b < bodies_.size(); ++b) {
            const auto [force, moment] = bodyLoad(b);
            residualForce_.set(reciprocalMass()->bodyEntry(b), force);
            residualForce_.set(reciprocalMass()->bodyEntry(b) + 1, moment - gyroscopicMoment(b));
        }
        reciprocalMass()->accelerations(residualForce_, generalizedAcceleration_, threads, bodyRotations());
    } else {
        reciprocalMass()->accelerations(residualForce_, state_.acceleration, threads);
    }
    if (state_.momentum.size() != nNodes) momentumOf(state_.velocity, state_.momentum);
}

ExplicitSolver::NodeSums ExplicitSolver::advanceVelocities(const StepTimes& times, double alpha, int threads)
{
    // Kinetic energy at t_n as 1/2 v_(n-1/2) M v_(n+1/2): with it the discrete energy of central
    // differences is exactly conserved for a linear system at any stable step (the product of the
    // half-step velocities is the integrator's own invariant), so a balance error means instability
    // or nonlinearity, not the high-frequency noise a sudden load excites near the limit.
    // With selective mass scaling every mass-weighted term below is M's, not the lumped diagonal's.
    const std::size_t nNodes = mass_.size();
    const bool first = times.first;
    const double dtAverage = times.dtAverage, dtPrevious = times.dtPrevious;
    const double damp = 0.5 * alpha * dtAverage;
    const bool sms = massIsScaled();
    NodalVectors& v = state_.velocity;
    NodalVectors& momentum = state_.momentum;
    const NodalVectors& scaledAcceleration = bodiesInReciprocalMass() ? generalizedAcceleration_ : state_.acceleration;
    const NodalVectors& fint = internalForce_;
    const NodalVectors& fext = externalForce_;
    const NodalVectors& fprev = state_.previousExternalForce;
    const NodalVectors& fintPrevious = state_.previousInternalForce;
    const NodalVectors& dampingPrevious = state_.previousDampingForce;
    NodalVectors& dampingNow = dampingForce_;
    return NodeSums::fromArray(deterministicSum<NodeSums::kCount>(nNodes, threads, [&](std::size_t i) {
        const Eigen::Vector3d old = v[i];
        const double work = 0.5 * dtPrevious * (fprev[i] + fext[i]).dot(old);
        if (bodyOfNode_[i] >= 0) return NodeSums{.externalWork = work}.toArray();
        const double m = mass_[i];
        Eigen::Vector3d residual = fext[i] - fint[i];
        Eigen::Vector3d applied = fext[i];
        double reactionSquared = 0;   // a prescribed component's reaction: the force it takes to hold it
        for (int c = 0; c < 3; ++c)
            if (constrained_[i] & (1u << c)) {
                reactionSquared += fint[i](c) * fint[i](c);
                residual(c) = applied(c) = 0.0;
            }
        const Eigen::Vector3d accel = sms ? scaledAcceleration[i] : Eigen::Vector3d((fext[i] - fint[i]) / m);
        const Eigen::Vector3d updated = ((1 - damp) * old + dtAverage * accel) / (1 + damp);
        v.x[i] = updated.x();
        v.y[i] = updated.y();
        v.z[i] = updated.z();
        // M v at both half steps. With selective scaling, M v_(n+1/2) follows from the update
        // M ((1 + damp) v_(n+1/2) - (1 - damp) v_(n-1/2)) = dt (fext - fint), node by node (on a
        // prescribed component it is m times the prescribed velocity, as the lumped one).
        const Eigen::Vector3d momentumOld = sms ? momentum[i] : Eigen::Vector3d(m * old);
        const Eigen::Vector3d momentumNew =
            sms ? Eigen::Vector3d(((1 - damp) * momentumOld + dtAverage * (fext[i] - fint[i])) / (1 + damp)) : Eigen::Vector3d(m * updated);
        if (sms) momentum.set(i, momentumNew);
        // The damping force -alpha M v_n, v_n = (v_(n-1/2) + v_(n+1/2)) / 2, is what the update above
        // applied; its work is booked like the external forces' (trapezoidal over [t_(n-1), t_n]).
        const Eigen::Vector3d dampingForce = sms ? Eigen::Vector3d(-alpha * 0.5 * (momentumOld + momentumNew))
                                                 : Eigen::Vector3d(-alpha * m * 0.5 * (old + updated));
        const double dampingWork = 0.5 * dtPrevious * (dampingPrevious[i] + dampingForce).dot(old);
        dampingNow.x[i] = dampingForce.x();
        dampingNow.y[i] = dampingForce.y();
        dampingNow.z[i] = dampingForce.z();
        // At the first step v_(-1/2) is the fictitious 2 v_0 - v_(1/2) of the half-step start.
        const Eigen::Vector3d before = first ? (2.0 * old - updated).eval() : old;
        const Eigen::Vector3d products = sms ? Eigen::Vector3d(0.5 * before.cwiseProduct(momentumNew)) : Eigen::Vector3d(0.5 * m * before.cwiseProduct(updated));
        double freeKinetic = 0;   // of the components kinetic damping may stop
        for (int c = 0; c < 3; ++c)
            if (!(constrained_[i] & (1u << c))) freeKinetic += products(c);
        // Underwood's Rayleigh quotient of the last increment: dx.K dx ~ dx.(fint_n - fint_(n-1)).
        const Eigen::Vector3d increment = dtPrevious * old;
        const Eigen::Vector3d stiffnessTimesIncrement = fint[i] - fintPrevious[i];
        return NodeSums{.externalWork = work,
                        .dampingDissipation = -dampingWork,
                        .outOfBalanceSquared = residual.squaredNorm(),
                        .appliedSquared = applied.squaredNorm(),
                        .kineticProduct = products.sum(),
                        .stoppableKinetic = freeKinetic,
                        .stiffnessQuotient = increment.dot(stiffnessTimesIncrement),
                        .massQuotient = sms ? dtPrevious * increment.dot(momentumOld) : m * increment.squaredNorm(),
                        .reactionSquared = reactionSquared}
            .toArray();
    }));
}

void ExplicitSolver::adaptDamping(double stiffnessQuotient, double massQuotient, double dt)
{
    // Critical damping 2 omega of the mode the structure now moves in (late in a relaxation, the
    // slowest one), used from the next step on. A quotient above (2/dt)^2 is no mode of the mesh
    // (the forces changed for another reason, e.g. a jump in eigenstrain or load) and is ignored.
    if (massQuotient > 0 && stiffnessQuotient > 0) {
        const double omegaSquared = stiffnessQuotient / massQuotient;
        if (omegaSquared * dt * dt < 4.0) state_.adaptiveDamping = 2.0 * std::sqrt(omegaSquared);
    }
}

double ExplicitSolver::halfStepKineticEnergy(int threads) const
{
    const NodalVectors& v = state_.velocity;
    const NodalVectors& momentum = state_.momentum;
    const bool sms = massIsScaled();
    return deterministicSum<1>(mass_.size(), threads, [&](std::size_t i) {
        if (bodyOfNode_[i] >= 0) return std::array<double, 1>{0.0};
        if (sms) return std::array<double, 1>{0.5 * (v.x[i] * momentum.x[i] + v.y[i] * momentum.y[i] + v.z[i] * momentum.z[i])};
        return std::array<double, 1>{0.5 * mass_[i] * (v.x[i] * v.x[i] + v.y[i] * v.y[i] + v.z[i] * v.z[i])};
    })[0];
}

void ExplicitSolver::stopFreeMotion(const std::vector<RigidBodyState>& bodiesAtStart)
{
    const bool sms = massIsScaled();
    NodalVectors& v = state_.velocity;
    NodalVectors& momentum = state_.momentum;
    for (std::size_t i = 0; i < mass_.size(); ++i) {
        if (bodyOfNode_[i] >= 0) continue;
        for (int c = 0; c < 3; ++c)
            if (!(constrained_[i] & (1u << c))) {
                component(v, i, c) = 0.0;
                if (sms) component(momentum, i, c) = 0.0;
            }
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        state_.rigidBodies[b] = bodiesAtStart[b];
        state_.rigidBodies[b].velocity.setZero();
        state_.rigidBodies[b].angularVelocity.setZero();
        if (bodiesInReciprocalMass())
            for (const auto slot : bodyMomentumNodes(b)) state_.momentum.set(slot, Eigen::Vector3d::Zero());
    }
}

void ExplicitSolver::advancePositions(double dt, int threads)
{
    const std::size_t nNodes = mass_.size();
    NodalVectors& x = state_.position;
    NodalVectors& v = state_.velocity;
    // With a scaled mass M x beside x, as sum dt p over the steps (the residual windows' M dx,
    // relativeOutOfBalance): three multiply-adds per node.
    const bool scaled = massIsScaled();
    if (scaled && momentumDisplacement_.size() != nNodes) momentumDisplacement_ = NodalVectors(nNodes);
    NodalVectors& q = momentumDisplacement_;
    const NodalVectors& p = state_.momentum;
#pragma omp parallel for schedule(static) num_threads(threads) if (nNodes >= 8 * kParallelThreshold)
    for (std::int64_t i = 0; i < std::int64_t(nNodes); ++i) {
        if (bodyOfNode_[i] >= 0) continue;
        x.x[i] += dt * v.x[i];
        x.y[i] += dt * v.y[i];
        x.z[i] += dt * v.z[i];
        if (scaled) {
            q.x[i] += dt * p.x[i];
            q.y[i] += dt * p.y[i];
            q.z[i] += dt * p.z[i];
        }
    }
    // A rigid body's nodes follow its pose; their velocities are the ones that take them there.
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const TiedBody& body = bodies_[b];
        const RigidBodyState& s = state_.rigidBodies[b];
        for (std::size_t k = 0; k < body.nodes.size(); ++k) {
            const auto n = body.nodes[k];
            const Eigen::Vector3d moved = s.centre + s.rotation * body.offsets[k];
            v.x[n] = (moved.x() - x.x[n]) / dt;
            v.y[n] = (moved.y() - x.y[n]) / dt;
            v.z[n] = (moved.z() - x.z[n]) / dt;
            x.x[n] = moved.x();
            x.y[n] = moved.y();
            x.z[n] = moved.z();
        }
    }
}

void ExplicitSolver::bookEnergy(const NodeSums& sums, double dissipated, double bodyKineticAtStep, const StepTimes& times, int threads)
{
    EnergyAccount& energy = state_.energy;
    const std::array<double, 4> elementSums = deterministicSum<4>(mesh_.hexes.size(), threads, [&](std::size_t e) {
        const double eigenWork = 0.5 * (state_.eigenstrainSensitivity[e] + results_.eigenstrainSensitivity[e]) *
                                 (elementEigenstrain_[e] - state_.previousEigenstrain[e]);
        return std::array<double, 4>{results_.strainEnergy[e], results_.hourglassEnergy[e], results_.hourglassPower[e], eigenWork};
    });
    energy.internal = elementSums[0];
    energy.hourglass = elementSums[1];
    energy.hourglassDissipation += elementSums[2] * times.dtAverage;
    energy.eigenstrainWork += elementSums[3];
    energy.externalWork += sums.externalWork;
    energy.damping += dissipated;
    const double previousStepKinetic = energy.kinetic;
    energy.kinetic = sums.kineticProduct + bodyKineticAtStep;
    kineticGrowth_ = std::abs(previousStepKinetic) > 0 ? std::abs(energy.kinetic / previousStepKinetic) : 0.0;
    if (times.first) energy.initial = energy.internal + energy.hourglass + energy.kinetic;
}

void ExplicitSolver::keepForNextStep(double dt, double kineticHalf)
{
    std::swap(state_.previousDampingForce, dampingForce_);
    state_.previousInternalForce.x = internalForce_.x;
    state_.previousInternalForce.y = internalForce_.y;
    state_.previousInternalForce.z = internalForce_.z;
    state_.previousExternalForce.x = externalForce_.x;
    state_.previousExternalForce.y = externalForce_.y;
    state_.previousExternalForce.z = externalForce_.z;
    state_.eigenstrainSensitivity = results_.eigenstrainSensitivity;
    state_.previousEigenstrain = elementEigenstrain_;
    state_.previousKinetic = kineticHalf;
    state_.previousStep = dt;
    state_.time += dt;
    ++state_.stepCount;
    nextStepLoads_.setZero();
}

void ExplicitSolver::setElementEigenstrain(double time)
{
    for (std::size_t e = 0; e < elementEigenstrain_.size(); ++e) {
        const int h = eigenstrainOfElement_[e];
        elementEigenstrain_[e] = h >= 0 ? eigenstrainHistories_[h].strainAt(time) : 0.0;
    }
}

SolverState ExplicitSolver::saveState() const
{
    SolverState saved = state_;
    saved.calibratedCriticalStep = calibratedCriticalStep_;
    saved.calibrationElementEstimate = calibrationElementEstimate_;
    saved.calibrationModel = calibratedCriticalStep_ > 0 ? modelFingerprint() : 0;
    return saved;
}

std::uint64_t ExplicitSolver::modelFingerprint() const
{
    // FNV-1a over what the linearised mesh's highest frequency depends on besides the current
    // configuration: the lumped masses (density and mass scaling), which components are held,
    // which nodes are tied to rigid bodies, the material's moduli and the element formulation.
    std::uint64_t hash = 14695981039346656037ull;
    const auto add = [&hash](const void* data, std::size_t bytes) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ b[i]) * 1099511628211ull;
    };
    add(mass_.data(), mass_.size() * sizeof(double));
    add(selectiveBeta_.data(), selectiveBeta_.size() * sizeof(double));
    for (const int v : {static_cast<int>(options_.selectiveMassMethod), options_.reciprocalSmoothingPasses}) add(&v, sizeof v);
    // (Absent by default: the fingerprints of earlier states hold.)
    if (options_.reciprocalMeans == ReciprocalMass::Means::overWholeElement) add("whole-element means", 19);
    if (options_.reciprocalMeans == ReciprocalMass::Means::withBoardMotion) add("board-motion means", 18);
    add(constrained_.data(), constrained_.size());
    add(bodyOfNode_.data(), bodyOfNode_.size() * sizeof(std::int32_t));
    for (const double v : {moduli_.young, moduli_.poisson, moduli_.shear, moduli_.bulk, options_.hourglass.coefficient}) add(&v, sizeof v);
    for (const int v : {static_cast<int>(options_.formulation), static_cast<int>(options_.hourglass.type), static_cast<int>(material_.index())})
        add(&v, sizeof v);
    return hash;
}

void ExplicitSolver::restoreState(const SolverState& state)
{
    if (state.position.size() != mass_.size() || state.elementRotation.size() != mesh_.hexes.size() ||
        state.rigidBodies.size() != bodies_.size())
        throw std::invalid_argument("restoreState: the state belongs to a different model");
    state_ = state;
    // Force histories a restart file may not carry: missing ones start from zero, which costs one
    // step of exactness in the damping-work and adaptive-damping books, nothing in the motion.
    const std::size_t n = mass_.size();
    for (NodalVectors* v : {&state_.previousExternalForce, &state_.previousInternalForce, &state_.previousDampingForce})
        if (v->size() != n) *v = NodalVectors(n);
    const bool carriesEigenstrain = state_.previousEigenstrain.size() == mesh_.hexes.size();
    for (auto* v : {&state_.eigenstrainSensitivity, &state_.previousEigenstrain})
        if (v->size() != mesh_.hexes.size()) v->assign(mesh_.hexes.size(), 0.0);
    // The eigenstrain of the last force evaluation, as the uninterrupted solver holds it: the
    // power iteration linearises the mesh with it (with none, a shrunk membrane was linearised
    // as if compressed by its eigenstrain, and its step came out 1.25x the exact limit).
    if (carriesEigenstrain)
        elementEigenstrain_ = state_.previousEigenstrain;
    else
        setElementEigenstrain(state_.time);
    // The saved calibration, if it was made for this model; a restart into an edited case (other
    // constraints, mass scaling or material) calibrates again.
    const bool calibrationHolds = std::isfinite(state.calibratedCriticalStep) && state.calibratedCriticalStep > 0 &&
                                  std::isfinite(state.calibrationElementEstimate) && state.calibrationElementEstimate > 0 &&
                                  state.calibrationModel == modelFingerprint();
    calibratedCriticalStep_ = calibrationHolds ? state.calibratedCriticalStep : 0;
    calibrationElementEstimate_ = calibrationHolds ? state.calibrationElementEstimate : 0;
    // Momenta saved for another model may be another mass's (another scaling, or the board's
    // momenta where this mass keeps none): the first step computes them from the velocities.
    if (state.calibrationModel != 0 && state.calibrationModel != modelFingerprint()) state_.momentum = NodalVectors();
    // The residual windows belong to the state replaced: the next mark starts them from this one
    // (a window marked before the restore, with the old state's momenta and no M dx since, read a
    // mean residual too small until its second mark).
    residualWindow_ = ResidualWindow();
    newerResidualWindow_ = ResidualWindow();
    momentumDisplacement_ = NodalVectors();
}

} // namespace softgrain::fem
