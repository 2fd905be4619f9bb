#pragma once
// The particle-wall contact of the force sweep, for planes and triangulated (membrane) walls
// alike: the Hertz-Mindlin response of a particle pressed `overlap` into a wall moving at
// wallVelocity, added to the particle's load. The counterpart of PairContact.hpp for walls; forced
// inline, as the sweep calls it per contact.
//
// The contact point is on the wall surface and the wall is a sphere of infinite radius, so
// R* = r. A fixed wall is infinitely heavy, m* = m; a membrane is not: its nodes are lighter than
// a large particle, and damping calibrated on the particle's mass alone, applied to them, is more
// than their step can integrate (c dt / m_node above 2: an 8 mm particle on 2 mm membrane elements
// inverted one). So m* = m / (1 + m mobility), the wall's mobility at the contact point
// (TriangulatedWall::mobilityAt; 0 for a plane).
#include "dem/ContactKernel.hpp"
#include "dem/EffectiveProperties.hpp"
#include "dem/PairContact.hpp"
#include "dem/Vec3.hpp"

#include <algorithm>

namespace softgrain::dem {

// Where a wall meets a particle, and how the wall moves there.
struct WallTouch {
    Vec3 normal;          // unit, from the wall towards the particle
    double overlap = 0.0; // delta > 0
    Vec3 wallVelocity;    // of the wall's surface at the contact point
    int wallMaterial = 0;
    double wallMobility = 0.0; // 1/kg: the wall's acceleration per unit point force (0: immovable)
};

template <class Damping, class Tangential, class Rolling>
class WallContactResponse {
public:
    WallContactResponse(const PairElasticityTable& elasticity, const Damping& damping, const Tangential& tangential,
                        const Rolling& rolling, double springStep)
        : elasticity_(elasticity), law_{damping, tangential, rolling, springStep}
    {
    }

    // Adds the contact's force and torque to the particle's load; returns the force on the particle
    // (the wall gets minus it). shear: the contact's tangential spring, advanced.
    [[gnu::always_inline]] inline Vec3 operator()(const RowParticle& a, const WallTouch& touch, Vec3& shear,
                                                  PackedLoad& load) const
    {
        ContactPoint c;
        c.normal = touch.normal;
        c.overlap = touch.overlap;
        const double arm = std::max(a.radius - touch.overlap, 0.0);
        c.relativeVelocity = a.velocity - arm * cross(a.angularVelocity, touch.normal) - touch.wallVelocity;
        c.relativeAngularVelocity = a.angularVelocity;
        c.effectiveRadius = a.radius;
        c.effectiveMass = a.mass / (1.0 + a.mass * touch.wallMobility);
        const ContactResponse response = law_(elasticity_(a.material, touch.wallMaterial), c, shear);
        load.force += response.force;
        load.torque += -arm * cross(touch.normal, response.tangentialForce) + response.rollingTorque;
        return response.force;
    }

private:
    const PairElasticityTable& elasticity_;
    BoundContactLaw<Damping, Tangential, Rolling> law_;
};

} // namespace softgrain::dem
