#pragma once
// The run's history at a fine interval, from the solver's own state (the time directories hold
// only the write times), every kCycles FEM steps, written whole and atomically at each write and
// at the end of the run to postProcessing/demFemSolver/<startTime>/:
//   tipHistory.dat    the tip's displacement and angles, measured as tipDisplacement measures them
//                     (postProcessing::TipMeasurement; its columns);
//   objectForce.dat   with an object (constant/objectProperties): its centre, the membrane's force
//                     on it, the contact's extent, and the force and contact area of each finger
//                     (holdingForce reads it).
#include <filesystem>
#include <optional>

#include "core/Case.hpp"
#include "coupling/CoupledSolver.hpp"
#include "mesh/HexMesh.hpp"
#include "postProcessing/ResultTable.hpp"
#include "postProcessing/TipKinematics.hpp"

namespace softgrain::solvers {

class RunHistory {
public:
    static constexpr std::int64_t kCycles = 20;

    // fingers: the parts the object's contact books its load to (CoupledSolver::objectLoad), for
    // the object's columns.
    RunHistory(const core::Case& theCase, const mesh::HexMesh& mesh, const std::string& startName, bool object, std::size_t fingers);

    // A row for the solver's state now (the loop calls it every kCycles cycles and at the end).
    void record(const coupling::CoupledSolver& solver);
    void write() const;

private:
    postProcessing::TipMeasurement measurement_;
    postProcessing::ResultTable table_;
    std::optional<postProcessing::ResultTable> objectTable_;
    std::filesystem::path file_, objectFile_;
    double lastTime_ = -1, lastObjectTime_ = -1;
};

} // namespace softgrain::solvers
