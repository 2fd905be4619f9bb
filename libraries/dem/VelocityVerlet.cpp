#include "dem/Parallel.hpp"
#include "dem/VelocityVerlet.hpp"

#include <span>

namespace softgrain::dem {

// Each iteration touches only particle i, so the loops are free of dependencies: `simd` lets the
// compiler vectorise although the arrays could alias as far as it knows.
void kick(ParticleData& p, double dt, const Vec3& g)
{
    const double half = 0.5 * dt;
    const std::size_t n = p.size();
    const std::span<double> vx = p.vx, vy = p.vy, vz = p.vz, wx = p.wx, wy = p.wy, wz = p.wz;
    const std::span<const double> fx = p.fx, fy = p.fy, fz = p.fz, tx = p.tx, ty = p.ty, tz = p.tz;
    const std::span<const double> mass = p.mass, inertia = p.inertia;
#pragma omp parallel for simd schedule(static) if (n >= minimumParallelSize)
    for (std::size_t i = 0; i < n; ++i) {
        const double halfOverMass = half / mass[i], halfOverInertia = half / inertia[i];
        vx[i] += halfOverMass * fx[i] + half * g.x;
        vy[i] += halfOverMass * fy[i] + half * g.y;
        vz[i] += halfOverMass * fz[i] + half * g.z;
        wx[i] += halfOverInertia * tx[i];
        wy[i] += halfOverInertia * ty[i];
        wz[i] += halfOverInertia * tz[i];
    }
}

void kickAndDrift(ParticleData& p, double dt, const Vec3& g)
{
    const double half = 0.5 * dt;
    const std::size_t n = p.size();
    const std::span<double> x = p.x, y = p.y, z = p.z, vx = p.vx, vy = p.vy, vz = p.vz, wx = p.wx, wy = p.wy,
                            wz = p.wz;
    const std::span<const double> fx = p.fx, fy = p.fy, fz = p.fz, tx = p.tx, ty = p.ty, tz = p.tz;
    const std::span<const double> mass = p.mass, inertia = p.inertia;
#pragma omp parallel for simd schedule(static) if (n >= minimumParallelSize)
    for (std::size_t i = 0; i < n; ++i) {
        const double halfOverMass = half / mass[i], halfOverInertia = half / inertia[i];
        vx[i] += halfOverMass * fx[i] + half * g.x;
        vy[i] += halfOverMass * fy[i] + half * g.y;
        vz[i] += halfOverMass * fz[i] + half * g.z;
        wx[i] += halfOverInertia * tx[i];
        wy[i] += halfOverInertia * ty[i];
        wz[i] += halfOverInertia * tz[i];
        x[i] += dt * vx[i];
        y[i] += dt * vy[i];
        z[i] += dt * vz[i];
    }
}

} // namespace softgrain::dem
