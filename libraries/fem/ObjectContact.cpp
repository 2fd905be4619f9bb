#include "fem/ObjectContact.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "mesh/BoundaryFaces.hpp"

namespace softgrain::fem {

ObjectContact::ObjectContact(const mesh::HexMesh& mesh, std::span<const double> nodalMasses, const ObjectContactLaw& law, std::span<const int> nodePart)
    : law_(law)
{
    if (!nodePart.empty() && nodePart.size() != mesh.nodes.size()) throw std::invalid_argument("object contact: one part per mesh node");
    if (!(law.normalStiffness > 0)) throw std::invalid_argument("object contact: the normal stiffness must be positive");
    if (!(law.friction >= 0) || !(law.dampingRatio >= 0)) throw std::invalid_argument("object contact: friction and damping must be >= 0");
    if (nodalMasses.size() != mesh.nodes.size()) throw std::invalid_argument("object contact: one mass per mesh node");
    std::unordered_map<std::int32_t, std::size_t> index;
    for (const mesh::Quad& q : mesh::boundaryFaces(mesh)) {
        const auto at = [&](int k) { return Eigen::Vector3d(mesh.nodes.x[q[k]], mesh.nodes.y[q[k]], mesh.nodes.z[q[k]]); };
        const double area = 0.5 * (at(2) - at(0)).cross(at(3) - at(1)).norm();   // a bilinear quad's
        for (const auto n : q) {
            const auto [it, inserted] = index.try_emplace(n, node_.size());
            if (inserted) {
                node_.push_back(n);
                area_.push_back(0.0);
            }
            area_[it->second] += 0.25 * area;
        }
    }
    mass_.reserve(node_.size());
    for (const auto n : node_) mass_.push_back(nodalMasses[static_cast<std::size_t>(n)]);
    slip_.assign(node_.size(), Eigen::Vector3d::Zero());
    part_.assign(node_.size(), 0);
    for (std::size_t k = 0; k < node_.size() && !nodePart.empty(); ++k) {
        part_[k] = nodePart[static_cast<std::size_t>(node_[k])];
        if (part_[k] < 0) throw std::invalid_argument("object contact: a part index must be >= 0");
        partCount_ = std::max(partCount_, static_cast<std::size_t>(part_[k]) + 1);
    }
}

void ObjectContact::restoreSprings(std::vector<Eigen::Vector3d> springs)
{
    if (springs.size() != slip_.size())
        throw std::runtime_error("object contact: the restart state has " + std::to_string(springs.size()) + " tangential springs, the membrane's boundary "
                                 + std::to_string(slip_.size()) + " nodes");
    slip_ = std::move(springs);
}

ObjectLoad ObjectContact::apply(const RigidObject& object, const NodalVectors& x, const NodalVectors& v, double dt, NodalVectors& nodeForces)
{
    ObjectLoad load;
    load.parts.resize(partCount_);
    load.centre = object.state.centre;
    const double reach = object.geometry.boundingRadius();
    for (std::size_t k = 0; k < node_.size(); ++k) {
        const auto n = static_cast<std::size_t>(node_[k]);
        const Eigen::Vector3d position = x[n];
        Eigen::Vector3d& slip = slip_[k];
        if ((position - object.state.centre).squaredNorm() > reach * reach) {
            slip.setZero();
            continue;
        }
        const SurfaceDistance surface = object.distanceTo(position);
        if (surface.distance >= 0) {
            slip.setZero();
            continue;
        }
        const double depth = -surface.distance;
        if (depth > law_.maxPenetration) {
            std::ostringstream text;
            text << "membrane node " << n << " at (" << position.x() << ", " << position.y() << ", " << position.z() << ") m is " << depth
                 << " m inside the object, deeper than the contact's " << law_.maxPenetration
                 << " m: it has passed through the object's surface (tunnelling); shorten the step or stiffen the contact";
            throw std::runtime_error(text.str());
        }
        const Eigen::Vector3d& normal = surface.normal;   // out of the object: pushes the node out
        const double stiffness = law_.normalStiffness * area_[k];
        const Eigen::Vector3d relative = v[n] - object.velocityAt(position);
        const double normalSpeed = relative.dot(normal);   // < 0: approaching
        const double damping = 2.0 * law_.dampingRatio * std::sqrt(stiffness * mass_[k]);
        const double normalForce = std::max(stiffness * depth - damping * normalSpeed, 0.0);
        // The spring turned into the current tangent plane, its length kept, then advanced.
        const double length = slip.norm();
        slip -= slip.dot(normal) * normal;
        if (const double turned = slip.norm(); turned > 0) slip *= length / turned;
        slip += dt * (relative - normalSpeed * normal);
        Eigen::Vector3d tangential = -stiffness * slip;
        const double cap = law_.friction * normalForce;
        if (tangential.squaredNorm() > cap * cap) {
            tangential *= cap / tangential.norm();
            slip = tangential / -stiffness;
        } else {
            ++load.sticking;
        }
        const Eigen::Vector3d force = normalForce * normal + tangential;
        nodeForces.add(n, force);
        load.force -= force;
        load.torque -= (position - object.state.centre).cross(force);
        ++load.contacts;
        load.area += area_[k];
        load.normalForce += normalForce;
        load.largestPenetration = std::max(load.largestPenetration, depth);
        PartContact& part = load.parts[static_cast<std::size_t>(part_[k])];
        part.force -= force;
        ++part.contacts;
        part.area += area_[k];
        part.normalForce += normalForce;
    }
    return load;
}

double ObjectContact::stepLimit() const
{
    // Central differences with viscous damping: dt < (2 / omega) (sqrt(1 + zeta^2) - zeta).
    const double zeta = law_.dampingRatio, dampingFactor = std::sqrt(1 + zeta * zeta) - zeta;
    double limit = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < node_.size(); ++k)
        if (mass_[k] > 0 && area_[k] > 0) limit = std::min(limit, 2.0 * dampingFactor / std::sqrt(law_.normalStiffness * area_[k] / mass_[k]));
    return limit;
}

} // namespace softgrain::fem
