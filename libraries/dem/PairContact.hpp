#pragma once
// The particle-particle contact of the force sweep: the kinematics of a pair (i, j) and its
// Hertz-Mindlin response. The sweep reads the particles from packed records (SweepParticles),
// which hold the stepping state (DemSimulation::particles() writes the struct-of-arrays
// ParticleData from them when asked): a partner j is a gather, and the (x, y, z, r) of the
// overlap test are then one cache line instead of four (the velocities, mass and material of a
// touching partner one more instead of eight). The first
// particle of a row is loaded once for all its pairs (RowParticle). The call is forced inline:
// the sweep calls it from two places (its own rows and the pairs that cross a thread's block),
// and an out-of-line call reloads every array address per pair.
#include "dem/ContactKernel.hpp"
#include "dem/EffectiveProperties.hpp"
#include "dem/ParticleData.hpp"
#include "dem/Vec3.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace softgrain::dem {

// What the overlap test of a pair reads.
struct alignas(32) PackedPosition {
    double x = 0.0, y = 0.0, z = 0.0, radius = 0.0;
};
// What the force of a touching pair reads besides the positions.
struct alignas(64) PackedMotion {
    double vx = 0.0, vy = 0.0, vz = 0.0, mass = 0.0, wx = 0.0, wy = 0.0, wz = 0.0;
    int material = 0;
};
// The sums a particle receives as the second particle of earlier rows' pairs.
struct alignas(64) PackedLoad {
    Vec3 force, torque;
};

struct SweepParticles {
    std::vector<PackedPosition> position;
    std::vector<PackedMotion> motion;
    std::vector<PackedLoad> load;

    void resize(std::size_t n)
    {
        position.resize(n);
        motion.resize(n);
        load.resize(n);
    }
};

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
    PairContact(const SweepParticles& p, const PairElasticityTable& elasticity, const Damping& damping,
                const Tangential& tangential, const Rolling& rolling, double springStep)
        : position_(p.position.data()), motion_(p.motion.data()), elasticity_(elasticity),
          law_{damping, tangential, rolling, springStep}
    {
    }

    [[nodiscard]] RowParticle row(std::size_t i) const
    {
        const PackedPosition& q = position_[i];
        const PackedMotion& m = motion_[i];
        return {{q.x, q.y, q.z}, {m.vx, m.vy, m.vz}, {m.wx, m.wy, m.wz}, q.radius, m.mass, m.material};
    }

    // The pair (a, j): false when it does not touch (its spring, if any, is then cleared).
    [[gnu::always_inline]] inline bool operator()(const RowParticle& a, std::size_t j, Vec3& shear,
                                                  PairResult& out) const
    {
        const PackedPosition& q = position_[j];
        const double dx = a.position.x - q.x, dy = a.position.y - q.y, dz = a.position.z - q.z;
        const double radiusJ = q.radius;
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
        const PackedMotion& m = motion_[j];
        const Vec3 wj{m.wx, m.wy, m.wz};
        c.relativeVelocity = (a.velocity - armI * cross(a.angularVelocity, c.normal)) -
                             (Vec3{m.vx, m.vy, m.vz} + armJ * cross(wj, c.normal));
        c.relativeAngularVelocity = a.angularVelocity - wj;
        // R* = r_i r_j / (r_i + r_j) and m* likewise, with one division for both.
        const double radiusSum = a.radius + radiusJ, massSum = a.mass + m.mass;
        const double inverseSums = 1.0 / (radiusSum * massSum);
        c.effectiveRadius = a.radius * radiusJ * massSum * inverseSums;
        c.effectiveMass = a.mass * m.mass * radiusSum * inverseSums;
        const ContactResponse r = law_(elasticity_(a.material, m.material), c, shear);
        out.force = r.force;
        const Vec3 normalCrossTangential = cross(c.normal, r.tangentialForce);
        out.torqueFirst = -armI * normalCrossTangential + r.rollingTorque;
        out.torqueSecond = -armJ * normalCrossTangential - r.rollingTorque;
        return true;
    }

private:
    const PackedPosition* position_;
    const PackedMotion* motion_;
    const PairElasticityTable& elasticity_;
    BoundContactLaw<Damping, Tangential, Rolling> law_;
};

} // namespace softgrain::dem
