#pragma once
// Particle state as struct-of-arrays: the force and integration loops stream over one quantity
// at a time, so each component lives in its own contiguous array.
#include "dem/Material.hpp"
#include "dem/Vec3.hpp"

#include <cstddef>
#include <vector>

namespace softgrain::dem {

struct ParticleData {
    std::vector<double> x, y, z;    // centre position, m
    std::vector<double> vx, vy, vz; // translational velocity, m/s
    std::vector<double> wx, wy, wz; // angular velocity, rad/s
    std::vector<double> fx, fy, fz; // force accumulated in the current step, N
    std::vector<double> tx, ty, tz; // torque accumulated in the current step, N m
    std::vector<double> radius;     // m
    std::vector<double> mass;       // kg
    std::vector<double> inertia;    // moment of inertia about any axis through the centre (sphere), kg m^2
    std::vector<int> material;      // index into the MaterialTable
    std::vector<int> chamber;       // which chamber of the finger holds the particle (0 if none)

    [[nodiscard]] std::size_t size() const { return x.size(); }

    // Appends a solid sphere of the material's density: m = rho 4/3 pi r^3, I = 2/5 m r^2.
    // Returns its index.
    std::size_t addSphere(const Vec3& position, double sphereRadius, int materialIndex,
                          const MaterialTable& materials, int chamberId = 0, const Vec3& velocity = {});

    void reserve(std::size_t n);
    void clearForcesAndTorques();

    [[nodiscard]] Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
    [[nodiscard]] Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
    [[nodiscard]] Vec3 angularVelocity(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }
    [[nodiscard]] Vec3 force(std::size_t i) const { return {fx[i], fy[i], fz[i]}; }
    [[nodiscard]] Vec3 torque(std::size_t i) const { return {tx[i], ty[i], tz[i]}; }
    void setVelocity(std::size_t i, const Vec3& v) { vx[i] = v.x; vy[i] = v.y; vz[i] = v.z; }
    void setAngularVelocity(std::size_t i, const Vec3& w) { wx[i] = w.x; wy[i] = w.y; wz[i] = w.z; }
    void setPosition(std::size_t i, const Vec3& p) { x[i] = p.x; y[i] = p.y; z[i] = p.z; }

    [[nodiscard]] double kineticEnergy() const; // translational + rotational, J
    [[nodiscard]] double largestRadius() const;
};

} // namespace softgrain::dem
