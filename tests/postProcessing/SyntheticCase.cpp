#include "SyntheticCase.hpp"

#include <cstdlib>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "io/StateFiles.hpp"
#include "mesh/MshReader.hpp"
#include "ScratchDirectory.hpp"

namespace softgrain::postProcessing::synthetic {

std::filesystem::path makeMeshedCase(const std::string& name, const std::string& dictText)
{
    const auto dir = softgrain::testSupport::scratchDirectory("postProcessing_" + name);
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system" / "gripperMeshDict") << "FoamFile { object gripperMeshDict; }\n" << dictText;
    const auto result = runApplication(GRIPPER_MESH_EXE, dir);
    if (result.exitCode != 0) throw std::runtime_error("gripperMesh failed:\n" + result.log);
    return dir;
}

mesh::HexMesh readReferenceMesh(const std::filesystem::path& caseDir) { return mesh::readMsh(caseDir / "constant" / "membrane.msh"); }

void writeMovedMembrane(const std::filesystem::path& caseDir, const std::string& timeName, const mesh::HexMesh& reference,
                        const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& motion)
{
    io::MembraneState state;
    for (std::size_t i = 0; i < reference.nodes.size(); ++i) {
        state.position.push_back(motion(reference.nodes[i]));
        state.velocity.push_back(Eigen::Vector3d::Zero());
    }
    std::filesystem::create_directories(caseDir / timeName);
    io::writeMembrane(caseDir / timeName / "membrane", state);
}

RunResult runApplication(const std::string& executable, const std::filesystem::path& caseDir, const std::string& arguments)
{
    const auto logFile = caseDir / ("log.test." + std::filesystem::path(executable).filename().string());
    const std::string command = executable + " -case " + caseDir.string() + " " + arguments + " > " + logFile.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(logFile);
    return {WEXITSTATUS(status), {std::istreambuf_iterator<char>(in), {}}};
}

std::function<Eigen::Vector3d(const Eigen::Vector3d&)> rigidMotion(double angleDegrees, const Eigen::Vector3d& pivot,
                                                                    const Eigen::Vector3d& translation)
{
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(angleDegrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return [=](const Eigen::Vector3d& p) -> Eigen::Vector3d { return rotation * (p - pivot) + pivot + translation; };
}

} // namespace softgrain::postProcessing::synthetic
