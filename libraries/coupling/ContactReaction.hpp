#pragma once
// The coupling force: the particles' reaction on the membrane over one coupling cycle, the mean
// over the DEM sub-steps of the membrane wall's node reactions, handed to the membrane as its load
// for the next step. This object is the force's one owner between the two codes: dem's
// TriangulatedWall computes each sub-step's node reactions (and overwrites them at the next),
// fem receives the mean for one step only (ExplicitSolver::nextStepLoads, cleared by its step).
//
// Velocity Verlet changes a particle's half-step momentum by dt times the force at the start of
// each step, so that force's reaction is the one summed (addSubStep before each DEM step): the
// membrane then receives exactly the impulse the particles lose.
#include <cstdint>
#include <span>
#include <vector>

#include "dem/TriangulatedWall.hpp"
#include "fem/ExplicitSolver.hpp"

namespace softgrain::coupling {

class ContactReaction {
public:
    // wallToMeshNode: the membrane wall's node -> the mesh node it lies on (MembraneWall::meshNodes).
    explicit ContactReaction(std::span<const std::int32_t> wallToMeshNode);

    // The reactions of the forces the next DEM sub-step starts from.
    void addSubStep(const dem::TriangulatedWall& wall);
    // Their mean over the sub-steps since the last call, added to the membrane's next-step loads;
    // the sums start again.
    void loadMembrane(fem::ExplicitSolver& fem);
    [[nodiscard]] int subSteps() const { return subSteps_; }

private:
    std::vector<std::int32_t> meshNode_;
    std::vector<double> sumX_, sumY_, sumZ_; // per wall node, over the cycle's sub-steps so far
    int subSteps_ = 0;
};

} // namespace softgrain::coupling
