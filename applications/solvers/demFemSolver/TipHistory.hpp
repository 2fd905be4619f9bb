#pragma once
// The tip's displacement and angles over the whole run at a fine interval, from the solver's own
// state (the time directories hold only the write times): every kCycles FEM steps, measured as
// tipDisplacement measures them (postProcessing::TipMeasurement), and written, whole and
// atomically, at each write and at the end of the run to
// postProcessing/demFemSolver/<startTime>/tipHistory.dat (the columns of tipDisplacement.dat).
#include <filesystem>

#include "core/Case.hpp"
#include "coupling/CoupledSolver.hpp"
#include "mesh/HexMesh.hpp"
#include "postProcessing/ResultTable.hpp"
#include "postProcessing/TipKinematics.hpp"

namespace softgrain::solvers {

class TipHistory {
public:
    static constexpr std::int64_t kCycles = 20;

    TipHistory(const core::Case& theCase, const mesh::HexMesh& mesh, const std::string& startName);

    // A row for the solver's state now (the loop calls it every kCycles cycles and at the end).
    void record(const coupling::CoupledSolver& solver);
    void write() const;

private:
    postProcessing::TipMeasurement measurement_;
    postProcessing::ResultTable table_;
    std::filesystem::path file_;
    double lastTime_ = -1;
};

} // namespace softgrain::solvers
