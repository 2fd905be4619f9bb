#pragma once
// The particle-particle contact of the force sweep: the kinematics of a pair (i, j) read from the
// struct-of-arrays state, and its Hertz-Mindlin response. The first particle of a row is loaded
// once for all its pairs (RowParticle); only the partner is read per pair. The call is forced
// inline: the sweep calls it from two places (its own rows and the pairs that cross a thread's
// block), and an out-of-line call reloads every array address per pair.
#include "dem/ContactKernel.hpp"
#include "dem/EffectiveProperties.hpp"
#include "dem/ParticleData.hpp"
#include "dem/Vec3.hpp"

#include <cmath>
#include <cstddef>

namespace softgrain::dem {

struct RowParticle {
    Vec3 position, velocity, angularVelocity;
    double radius = 0.0, mass = 0.0;
    int material = 0;
};

struct PairResult {
    Vec3 force;        // on the first particle; the second gets minus it
    Vec3 torqueFirst;  // on the first particle
    Vec3 torqueSecond; // on the second particle
};

template <class Damping, class Tangential, class Rolling>
class PairContact {
public:
    PairContact(const ParticleData& p, const PairElasticityTable& elasticity, const Damping& damping,
                const Tangential& tangential, const Rolling& rolling, double dt)
        : x_(p.x.data()), y_(p.y.data()), z_(p.z.data()), vx_(p.vx.data()), vy_(p.vy.data()), vz_(p.vz.data()),
          wx_(p.wx.data()), wy_(p.wy.data()), wz_(p.wz.data()), radius_(p.radius.data()), mass_(p.mass.data()),
          material_(p.material.data()), elasticity_(elasticity), damping_(damping), tangential_(tangential),
          rolling_(rolling), dt_(dt)
    {
    }

    [[nodiscard]] RowParticle row(std::size_t i) const
    {
        return {{x_[i], y_[i], z_[i]}, {vx_[i], vy_[i], vz_[i]}, {wx_[i], wy_[i], wz_[i]},
                radius_[i], mass_[i], material_[i]};
    }

    // The pair (a, j): false when it does not touch (its spring, if any, is then cleared).
    [[gnu::always_inline]] inline bool operator()(const RowParticle& a, std::size_t j, Vec3& shear,
                                                  PairResult& out) const
    {
        const double dx = a.position.x - x_[j], dy = a.position.y - y_[j], dz = a.position.z - z_[j];
        const double radiusJ = radius_[j];
        const double reach = a.radius + radiusJ;
        const double distance2 = dx * dx + dy * dy + dz * dz;
        if (distance2 >= reach * reach) {
            // Most pairs of the list do not touch, and their springs are already zero: reading
            // is cheaper than writing back a line.
            if (shear.x != 0.0 || shear.y != 0.0 || shear.z != 0.0)
                shear = {};
            return false;
        }
        const double distance = std::sqrt(distance2);
        ContactPoint c;
        c.normal = Vec3{dx, dy, dz} * (1.0 / distance);
        c.overlap = reach - distance;
        // Lever arms to the middle of the overlap: they add up to the centre distance, so the
        // pair conserves angular momentum.
        const double armI = a.radius - 0.5 * c.overlap, armJ = radiusJ - 0.5 * c.overlap;
        const Vec3 wj{wx_[j], wy_[j], wz_[j]};
        c.relativeVelocity = (a.velocity - armI * cross(a.angularVelocity, c.normal)) -
                             (Vec3{vx_[j], vy_[j], vz_[j]} + armJ * cross(wj, c.normal));
        c.relativeAngularVelocity = a.angularVelocity - wj;
        c.effectiveRadius = reducedValue(a.radius, radiusJ);
        c.effectiveMass = reducedValue(a.mass, mass_[j]);
        const ContactResponse r =
            hertzMindlin(damping_, tangential_, rolling_, elasticity_(a.material, material_[j]), c, shear, dt_);
        out.force = r.force;
        const Vec3 normalCrossTangential = cross(c.normal, r.tangentialForce);
        out.torqueFirst = -armI * normalCrossTangential + r.rollingTorque;
        out.torqueSecond = -armJ * normalCrossTangential - r.rollingTorque;
        return true;
    }

private:
    const double *x_, *y_, *z_, *vx_, *vy_, *vz_, *wx_, *wy_, *wz_, *radius_, *mass_;
    const int* material_;
    const PairElasticityTable& elasticity_;
    Damping damping_;
    Tangential tangential_;
    Rolling rolling_;
    double dt_;
};

} // namespace softgrain::dem
