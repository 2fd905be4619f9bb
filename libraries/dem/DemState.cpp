#include "dem/DemSimulation.hpp"

#include <stdexcept>

namespace softgrain::dem {

DemState DemSimulation::saveState() const
{
    DemState s;
    s.particles = particles();
    s.time = time_;
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    const auto history = neighbours_.contactHistory();
    for (std::size_t i = 0; i + 1 < rowStart.size(); ++i)
        for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k)
            if (squaredNorm(history[k]) > 0.0) s.pairSprings.push_back({static_cast<std::int32_t>(i), partner[k], history[k]});
    s.planeShear = planeShear_;
    s.planeTouching = planeTouching_;
    for (const auto& mesh : meshes_) {
        auto& contacts = s.wallContacts.emplace_back(particles_.size());
        for (std::size_t i = 0; i < particles_.size(); ++i) {
            const auto c = mesh.wall.contactsOf(i);
            contacts[i].assign(c.begin(), c.end());
        }
    }
    return s;
}

void DemSimulation::restoreState(const DemState& s)
{
    if (s.wallContacts.size() != meshes_.size() || s.planeShear.size() != planes_.size())
        throw std::invalid_argument("DEM restoreState: the state has " + std::to_string(s.wallContacts.size()) + " triangulated and "
                                    + std::to_string(s.planeShear.size()) + " plane walls, this simulation " + std::to_string(meshes_.size())
                                    + " and " + std::to_string(planes_.size()));
    particles_ = s.particles;
    particlesCurrent_ = true;
    packedCurrent_ = false; // packed again, forces included, by the next step
    time_ = s.time;
    // A fresh contact search over the restored positions; the springs then go back beside their
    // pairs and wall features, so no force jumps at the restart step.
    neighbours_ = NeighbourList(settings_.skin);
    updateContactSearch();
    const auto rowStart = neighbours_.rowStart();
    const auto partner = neighbours_.partner();
    auto history = neighbours_.contactHistory();
    for (const auto& spring : s.pairSprings) {
        const auto i = static_cast<std::size_t>(spring.first);
        bool placed = false;
        for (std::size_t k = rowStart[i]; k < rowStart[i + 1] && !placed; ++k)
            if (partner[k] == spring.second) { history[k] = spring.shear; placed = true; }
        if (!placed)
            throw std::invalid_argument("DEM restoreState: particles " + std::to_string(spring.first) + " and " + std::to_string(spring.second)
                                        + " have a tangential spring but are not neighbours: the state does not match its particles");
    }
    if (!s.planeShear.empty()) planeShear_ = s.planeShear;
    if (!s.planeTouching.empty()) planeTouching_ = s.planeTouching;
    for (std::size_t m = 0; m < meshes_.size(); ++m) {
        meshes_[m].wall.restoreContacts(s.wallContacts[m]);
        meshes_[m].wall.accumulateNodeReactions();
    }
    // The restored forces are those of this state: the next step starts from them, exactly as
    // the uninterrupted run would have.
    forcesCurrent_ = true;
}

void TriangulatedWall::restoreContacts(const std::vector<std::vector<WallContact>>& contacts)
{
    if (contacts.size() != contacts_.size())
        throw std::invalid_argument("triangulated wall: restoreContacts for " + std::to_string(contacts.size()) + " particles, the wall has "
                                    + std::to_string(contacts_.size()));
    for (const auto& list : contacts)
        for (const auto& c : list)
            if (c.triangle < 0 || static_cast<std::size_t>(c.triangle) >= triangles_.size())
                throw std::invalid_argument("triangulated wall: a restored contact refers to triangle " + std::to_string(c.triangle));
    contacts_ = contacts;
}

} // namespace softgrain::dem
