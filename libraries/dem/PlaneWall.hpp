#pragma once
// An infinite plane wall: particles live on the side its unit normal points to. It may translate
// with a constant velocity (advance moves it).
#include "dem/Vec3.hpp"

#include <cmath>
#include <stdexcept>

namespace softgrain::dem {

struct PlaneWall {
    Vec3 point;    // any point on the plane
    Vec3 normal;   // unit normal, towards the particles
    Vec3 velocity; // translation velocity, m/s
    int material = 0;

    PlaneWall(const Vec3& pointOnPlane, const Vec3& towardsParticles, int materialIndex, const Vec3& wallVelocity = {})
        : point(pointOnPlane), velocity(wallVelocity), material(materialIndex)
    {
        const double length = norm(towardsParticles);
        if (!(length > 0.0))
            throw std::invalid_argument("plane wall: normal must be non-zero");
        normal = (1.0 / length) * towardsParticles;
    }

    [[nodiscard]] double signedDistance(const Vec3& p) const { return dot(p - point, normal); }
    void advance(double dt) { point += dt * velocity; }
};

} // namespace softgrain::dem
