#include "coupling/MembraneWall.hpp"

#include <stdexcept>
#include <unordered_map>

namespace softgrain::coupling {

MembraneWall::MembraneWall(const mesh::HexMesh& mesh, const std::vector<std::string>& faceGroups, int wallMaterial)
    : material_(wallMaterial)
{
    std::unordered_map<std::int32_t, int> wallNode;
    const auto local = [&](std::int32_t node) {
        const auto [it, inserted] = wallNode.try_emplace(node, static_cast<int>(meshNode_.size()));
        if (inserted) meshNode_.push_back(node);
        return it->second;
    };
    for (const auto& name : faceGroups) {
        const auto group = mesh.faceGroups.find(name);
        if (group == mesh.faceGroups.end()) throw std::invalid_argument("the mesh has no face group '" + name + "'");
        // The faces point out of the material, into the cavity: towards the particles, which is
        // the side the wall pushes them to.
        for (const auto& q : group->second.faces) {
            const int a = local(q[0]), b = local(q[1]), c = local(q[2]), d = local(q[3]);
            triangles_.push_back({a, b, c});
            triangles_.push_back({a, c, d});
        }
    }
    const std::size_t n = meshNode_.size();
    for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_}) v->assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        x_[i] = mesh.nodes.x[meshNode_[i]];
        y_[i] = mesh.nodes.y[meshNode_[i]];
        z_[i] = mesh.nodes.z[meshNode_[i]];
    }
}

dem::TriangulatedWall MembraneWall::makeWall(const fem::ExplicitSolver& fem) const
{
    dem::TriangulatedWall wall(x_, y_, z_, triangles_, material_);
    // The mass a contact on each node moves (lumped, or with selective mass scaling the point-load
    // mass; mass scaling included): the contacts' reduced mass and their step limit.
    const auto m = fem.pointLoadMasses();
    std::vector<double> mass;
    mass.reserve(meshNode_.size());
    for (const auto n : meshNode_) mass.push_back(m[static_cast<std::size_t>(n)]);
    wall.setNodeMasses(mass);
    return wall;
}

void MembraneWall::updateWall(dem::TriangulatedWall& wall, const fem::ExplicitSolver& fem)
{
    const auto& x = fem.positions();
    const auto& v = fem.velocities();
    for (std::size_t i = 0; i < meshNode_.size(); ++i) {
        const auto n = static_cast<std::size_t>(meshNode_[i]);
        x_[i] = x.x[n]; y_[i] = x.y[n]; z_[i] = x.z[n];
        vx_[i] = v.x[n]; vy_[i] = v.y[n]; vz_[i] = v.z[n];
    }
    wall.setNodePositions(x_, y_, z_);
    wall.setNodeVelocities(vx_, vy_, vz_);
}

} // namespace softgrain::coupling
