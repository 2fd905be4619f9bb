#pragma once
// Test cases made without a solver: gripperMesh meshes a temporary case, then time directories
// are written with io::writeMembrane holding a known motion of the reference mesh.
#include <filesystem>
#include <functional>
#include <string>

#include <Eigen/Core>

#include "mesh/HexMesh.hpp"

namespace softgrain::postProcessing::synthetic {

// A fresh case under the temporary directory with system/gripperMeshDict = dictText, meshed by
// gripperMesh. Throws std::runtime_error when gripperMesh fails.
std::filesystem::path makeMeshedCase(const std::string& name, const std::string& dictText);

mesh::HexMesh readReferenceMesh(const std::filesystem::path& caseDir);

// Writes <caseDir>/<timeName>/membrane with every reference node moved by `motion` (velocities 0).
void writeMovedMembrane(const std::filesystem::path& caseDir, const std::string& timeName, const mesh::HexMesh& reference,
                        const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& motion);

struct RunResult {
    int exitCode;
    std::string log;   // stdout and stderr together
};
RunResult runApplication(const std::string& executable, const std::filesystem::path& caseDir, const std::string& arguments = "");

// p -> R_y(angle) (p - pivot) + pivot + translation: a rigid rotation about an axis parallel to y
// (the finger bends in the x-z plane) and a translation.
std::function<Eigen::Vector3d(const Eigen::Vector3d&)> rigidMotion(double angleDegrees, const Eigen::Vector3d& pivot,
                                                                    const Eigen::Vector3d& translation);

} // namespace softgrain::postProcessing::synthetic
