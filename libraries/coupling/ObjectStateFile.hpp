#pragma once
// The grasped object's state as a binary file, <time>/object.state, so that a restart continues
// bit for bit: its pose and half-step velocities and the contact's tangential springs.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fem/RigidBody.hpp"

namespace softgrain::coupling {

struct ObjectState {
    fem::RigidBodyState body;
    std::vector<Eigen::Vector3d> springs;   // fem::ObjectContact::springs()
};

void writeObjectState(const std::filesystem::path& file, const ObjectState& state);
// Throws core::InputError for a missing, truncated or foreign file.
ObjectState readObjectState(const std::filesystem::path& file);

} // namespace softgrain::coupling
