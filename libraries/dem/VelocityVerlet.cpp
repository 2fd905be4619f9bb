#include "dem/Parallel.hpp"
#include "dem/VelocityVerlet.hpp"

namespace softgrain::dem {

void kick(ParticleData& p, double dt, const Vec3& g)
{
    const double half = 0.5 * dt;
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= minimumParallelSize)
    for (std::size_t i = 0; i < n; ++i) {
        const double inverseMass = 1.0 / p.mass[i];
        const double inverseInertia = 1.0 / p.inertia[i];
        p.vx[i] += half * (p.fx[i] * inverseMass + g.x);
        p.vy[i] += half * (p.fy[i] * inverseMass + g.y);
        p.vz[i] += half * (p.fz[i] * inverseMass + g.z);
        p.wx[i] += half * p.tx[i] * inverseInertia;
        p.wy[i] += half * p.ty[i] * inverseInertia;
        p.wz[i] += half * p.tz[i] * inverseInertia;
    }
}

void kickAndDrift(ParticleData& p, double dt, const Vec3& g)
{
    kick(p, dt, g);
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= minimumParallelSize)
    for (std::size_t i = 0; i < n; ++i) {
        p.x[i] += dt * p.vx[i];
        p.y[i] += dt * p.vy[i];
        p.z[i] += dt * p.vz[i];
    }
}

} // namespace softgrain::dem
