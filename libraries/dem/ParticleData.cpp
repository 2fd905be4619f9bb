#include "dem/ParticleData.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

namespace softgrain::dem {

std::size_t ParticleData::addSphere(const Vec3& position, double sphereRadius, int materialIndex,
                                    const MaterialTable& materials, int chamberId, const Vec3& velocity)
{
    if (!(sphereRadius > 0.0))
        throw std::invalid_argument("particle radius must be positive, got " + std::to_string(sphereRadius));
    if (materialIndex < 0 || static_cast<std::size_t>(materialIndex) >= materials.size())
        throw std::out_of_range("particle material index " + std::to_string(materialIndex) + " not in a table of " +
                                std::to_string(materials.size()) + " materials");
    const double sphereMass =
        materials[static_cast<std::size_t>(materialIndex)].density * 4.0 / 3.0 * std::numbers::pi * sphereRadius *
        sphereRadius * sphereRadius;
    x.push_back(position.x); y.push_back(position.y); z.push_back(position.z);
    vx.push_back(velocity.x); vy.push_back(velocity.y); vz.push_back(velocity.z);
    wx.push_back(0.0); wy.push_back(0.0); wz.push_back(0.0);
    fx.push_back(0.0); fy.push_back(0.0); fz.push_back(0.0);
    tx.push_back(0.0); ty.push_back(0.0); tz.push_back(0.0);
    radius.push_back(sphereRadius);
    mass.push_back(sphereMass);
    inertia.push_back(0.4 * sphereMass * sphereRadius * sphereRadius);
    material.push_back(materialIndex);
    chamber.push_back(chamberId);
    return size() - 1;
}

void ParticleData::reserve(std::size_t n)
{
    for (auto* array : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius, &mass, &inertia})
        array->reserve(n);
    material.reserve(n);
    chamber.reserve(n);
}

void ParticleData::clearForcesAndTorques()
{
    for (auto* array : {&fx, &fy, &fz, &tx, &ty, &tz})
        std::fill(array->begin(), array->end(), 0.0);
}

double ParticleData::kineticEnergy() const
{
    double energy = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        energy += 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]) +
                  0.5 * inertia[i] * (wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i]);
    return energy;
}

double ParticleData::largestRadius() const
{
    return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}

} // namespace softgrain::dem
