#include "coupling/ContactReaction.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace softgrain::coupling {

ContactReaction::ContactReaction(std::span<const std::int32_t> wallToMeshNode)
    : meshNode_(wallToMeshNode.begin(), wallToMeshNode.end()), sumX_(meshNode_.size(), 0.0), sumY_(meshNode_.size(), 0.0),
      sumZ_(meshNode_.size(), 0.0)
{
}

void ContactReaction::addSubStep(const dem::TriangulatedWall& wall)
{
    if (wall.nodeCount() != meshNode_.size())
        throw std::invalid_argument("ContactReaction: the wall has " + std::to_string(wall.nodeCount()) + " nodes, the map " +
                                    std::to_string(meshNode_.size()));
    const auto fx = wall.nodeForceX(), fy = wall.nodeForceY(), fz = wall.nodeForceZ();
    for (std::size_t i = 0; i < meshNode_.size(); ++i) {
        sumX_[i] += fx[i];
        sumY_[i] += fy[i];
        sumZ_[i] += fz[i];
    }
    ++subSteps_;
}

void ContactReaction::loadMembrane(fem::ExplicitSolver& fem)
{
    if (subSteps_ == 0) return;
    auto& f = fem.nextStepLoads();
    const double mean = 1.0 / subSteps_;
    for (std::size_t i = 0; i < meshNode_.size(); ++i) {
        const auto n = static_cast<std::size_t>(meshNode_[i]);
        f.x[n] += sumX_[i] * mean;
        f.y[n] += sumY_[i] * mean;
        f.z[n] += sumZ_[i] * mean;
    }
    std::fill(sumX_.begin(), sumX_.end(), 0.0);
    std::fill(sumY_.begin(), sumY_.end(), 0.0);
    std::fill(sumZ_.begin(), sumZ_.end(), 0.0);
    subSteps_ = 0;
}

} // namespace softgrain::coupling
