#pragma once
// Velocity-Verlet for translation and rotation of spheres (isotropic inertia, so the angular
// update needs no orientation): kick half a step, drift a full step, new forces, kick half.
#include "dem/ParticleData.hpp"
#include "dem/Vec3.hpp"

namespace softgrain::dem {

// v += dt/2 (F/m + g), w += dt/2 T/I, then x += dt v.
void kickAndDrift(ParticleData& particles, double dt, const Vec3& gravity);
// v += dt/2 (F/m + g), w += dt/2 T/I with the forces of the new positions.
void kick(ParticleData& particles, double dt, const Vec3& gravity);

} // namespace softgrain::dem
