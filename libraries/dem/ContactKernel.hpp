#pragma once
// The per-contact Hertz-Mindlin force, shared by particle-particle and particle-wall contacts.
// Templated on the sub-models so that the force loops, which dispatch once per sweep, get a
// fully inlined kernel.
#include "dem/ContactModel.hpp"
#include "dem/EffectiveProperties.hpp"
#include "dem/Vec3.hpp"

#include <cmath>
#include <type_traits>

namespace softgrain::dem {

// Kinematics of one contact as seen from particle i.
struct ContactPoint {
    Vec3 normal;                  // unit, from the other body towards particle i
    double overlap = 0.0;         // delta > 0
    double effectiveRadius = 0.0; // R*
    double effectiveMass = 0.0;   // m*
    Vec3 relativeVelocity;        // velocity of i's material point at the contact minus the other's
    Vec3 relativeAngularVelocity; // w_i - w_other (rolling resistance only)
};

struct ContactResponse {
    Vec3 force;           // total force on i (normal + tangential), acting at the contact point
    Vec3 tangentialForce; // its tangential part, for the torque
    Vec3 rollingTorque;   // extra torque on i from rolling resistance
    double normalForce = 0.0; // signed normal component (elastic + damping)
};

// Rotates the stored tangential displacement into the current tangent plane keeping its length
// (the contact frame turns with the pair), so that a rigid rotation of the pair does not
// change the spring force.
// Projecting out the normal part s_n = s.n shortens the spring to |s|^2 (1 - x), x = s_n^2 / |s|^2,
// and the rescaling by (1 - x)^(-1/2) restores it. The frame turns by a tiny angle per step, so x
// is tiny; then the series 1 + x/2 + 3x^2/8 is exact to round-off (next term 5x^3/16 < 3.2e-16
// for x < 1e-5) and needs no square root. 1/|s|^2 depends on the stored spring only, not on this
// step's normal, so it is computed while the pair's distance is (off the contact's longest chain
// of dependent operations: distance root, normal, projection, rescaling, Coulomb test).
inline void rotateIntoTangentPlane(Vec3& shear, const Vec3& normal)
{
    const double lengthBefore2 = squaredNorm(shear);
    if (lengthBefore2 == 0.0)
        return;
    const double inverseLengthBefore2 = 1.0 / lengthBefore2;
    const double normalPart = dot(shear, normal);
    shear -= normalPart * normal;
    const double x = normalPart * normalPart * inverseLengthBefore2;
    if (x < 1e-5) {
        shear *= 1.0 + x * (0.5 + 0.375 * x);
        return;
    }
    const double lengthAfter2 = squaredNorm(shear);
    if (lengthAfter2 > 0.0)
        shear *= std::sqrt(lengthBefore2 / lengthAfter2);
}

template <class Damping, class Tangential, class Rolling>
[[nodiscard]] inline ContactResponse hertzMindlin(const Damping& damping, const Tangential& tangential,
                                                  const Rolling& rolling, const PairElasticity& elasticity,
                                                  const ContactPoint& c, Vec3& shear, double springStep)
{
    // springStep: the time the tangential spring advances over, the step's dt in a step's force
    // pass and 0 in an evaluation outside a step (DemSimulation::computeForces).
    ContactResponse r;
    const double contactRadius = std::sqrt(c.effectiveRadius * c.overlap); // a = sqrt(R* delta)
    const double normalStiffness = 2.0 * elasticity.effectiveModulus * contactRadius; // S_n
    const double normalVelocity = dot(c.relativeVelocity, c.normal); // < 0 while approaching
    const double elasticNormal = 2.0 / 3.0 * normalStiffness * c.overlap; // 4/3 E* sqrt(R*) delta^1.5
    const double normalDamping = damping.normalCoefficient(normalStiffness, c.effectiveMass);
    r.normalForce = elasticNormal - normalDamping * normalVelocity;
    r.force = r.normalForce * c.normal;

    if constexpr (std::is_same_v<Tangential, MindlinTangential>) {
        const double tangentialStiffness = 8.0 * elasticity.effectiveShearModulus * contactRadius; // S_t
        const Vec3 tangentialVelocity = c.relativeVelocity - normalVelocity * c.normal;
        rotateIntoTangentPlane(shear, c.normal);
        shear += springStep * tangentialVelocity;
        Vec3 elasticTangential = -tangentialStiffness * shear;
        const double coulombLimit = tangential.friction * std::abs(r.normalForce);
        const double elasticTangential2 = squaredNorm(elasticTangential);
        if (elasticTangential2 > coulombLimit * coulombLimit) {
            // Sliding: cap at the Coulomb limit and shorten the spring to match (LIGGGHTS'
            // tangential_history); the dissipation is in the slip, so no extra damping.
            elasticTangential *= coulombLimit / std::sqrt(elasticTangential2);
            shear = (-1.0 / tangentialStiffness) * elasticTangential;
            r.tangentialForce = elasticTangential;
        } else {
            r.tangentialForce = elasticTangential -
                                damping.tangentialCoefficient(normalDamping, elasticity.tangentialStiffnessRatioRoot,
                                                              c.effectiveMass) *
                                    tangentialVelocity;
        }
        r.force += r.tangentialForce;
    } else {
        (void)tangential;
        (void)shear;
        (void)springStep;
    }

    if constexpr (std::is_same_v<Rolling, ConstantTorqueRolling>) {
        const Vec3 rollingVelocity = c.relativeAngularVelocity - dot(c.relativeAngularVelocity, c.normal) * c.normal;
        const double speed = norm(rollingVelocity);
        if (speed > 0.0)
            r.rollingTorque =
                (-rolling.rollingFriction * c.effectiveRadius * std::abs(r.normalForce) / speed) * rollingVelocity;
    } else {
        (void)rolling;
    }
    return r;
}

// The sub-models of one sweep bound to the time the tangential springs advance over (the step's
// dt in a step's force pass, 0 in an evaluation outside a step): what the pair and the wall
// contacts of the sweep call.
template <class Damping, class Tangential, class Rolling>
struct BoundContactLaw {
    Damping damping;
    Tangential tangential;
    Rolling rolling;
    double springStep = 0.0;

    [[gnu::always_inline]] inline ContactResponse operator()(const PairElasticity& elasticity, const ContactPoint& c,
                                                             Vec3& shear) const
    {
        return hertzMindlin(damping, tangential, rolling, elasticity, c, shear, springStep);
    }
};

// Calls body(damping, tangential, rolling) with the concrete sub-models held by the model.
template <class Body>
decltype(auto) withSubModels(const ContactModel& model, Body&& body)
{
    return std::visit(
        [&](const auto& damping) -> decltype(auto) {
            return std::visit(
                [&](const auto& tangential) -> decltype(auto) {
                    return std::visit([&](const auto& rolling) -> decltype(auto) {
                        return body(damping, tangential, rolling);
                    }, model.rolling);
                },
                model.tangential);
        },
        model.damping);
}

} // namespace softgrain::dem
