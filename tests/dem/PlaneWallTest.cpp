// A moving plane must reach particles that were far from it when the candidate planes were
// found (the contact search is redone once the plane has moved half the skin).
#include "DemTestScenes.hpp"

#include <gtest/gtest.h>

namespace softgrain::dem {
namespace {

// Reference: momentum exchange with an infinitely massive wall. A resting elastic (e = 1)
// sphere hit by a plane moving at v leaves at 2 v. Tolerance: 1e-3 relative.
TEST(PlaneWall, MovingPlaneReachesADistantParticleAndBouncesItAtTwiceItsSpeed)
{
    const MaterialTable materials{test::particleMaterial()};
    const double radius = 2e-3, skin = 1e-4, speed = 2.0;
    ParticleData particles;
    particles.addSphere({0.0, 0.0, radius + 50.0 * skin}, radius, 0, materials); // 100 skins away
    DemSimulation sim(particles, materials, test::frictionlessHertz(1.0), {2e-7, skin, {}});
    sim.addPlaneWall(PlaneWall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0, {0.0, 0.0, speed}));
    sim.run(15000); // 3 ms: the plane travels 6 mm, past the particle's starting point
    EXPECT_NEAR(sim.particles().vz[0] / (2.0 * speed), 1.0, 1e-3);
    EXPECT_GT(sim.neighbourList().buildCount(), 10u);
}

} // namespace
} // namespace softgrain::dem
