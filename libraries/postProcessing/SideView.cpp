#include "postProcessing/SideView.hpp"

#include <Eigen/Geometry>

#include "postProcessing/ResultTable.hpp"

namespace softgrain::postProcessing {

std::string sideViewEdges(const mesh::HexMesh& mesh, const mesh::NodeCoordinates& positions, const std::string& group)
{
    std::string text;
    const auto found = mesh.faceGroups.find(group);
    if (found == mesh.faceGroups.end()) return text;
    for (const auto& quad : found->second.faces) {
        const auto at = [&](const mesh::NodeCoordinates& nodes, int k) { return nodes[static_cast<std::size_t>(quad[k])]; };
        const Eigen::Vector3d normal = (at(mesh.nodes, 2) - at(mesh.nodes, 0)).cross(at(mesh.nodes, 3) - at(mesh.nodes, 1)).normalized();
        if (std::abs(normal.y()) < 0.9) continue;
        for (int k = 0; k < 4; ++k) {
            for (const int corner : {k, (k + 1) % 4}) {
                const Eigen::Vector3d p = at(positions, corner);
                text.append(formatNumber(p.x())).append(" ").append(formatNumber(p.z())).append("\n");
            }
            text.append("\n");
        }
    }
    return text;
}

std::string sideViewParticles(const dem::ParticleData& particles)
{
    std::string text;
    for (std::size_t i = 0; i < particles.size(); ++i)
        text.append(formatNumber(particles.x[i]))
            .append(" ")
            .append(formatNumber(particles.z[i]))
            .append(" ")
            .append(formatNumber(particles.radius[i]))
            .append(" ")
            .append(std::to_string(particles.chamber[i]))
            .append("\n");
    return text;
}

} // namespace softgrain::postProcessing
