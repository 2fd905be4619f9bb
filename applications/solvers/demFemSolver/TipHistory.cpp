#include "TipHistory.hpp"

#include <array>

namespace softgrain::solvers {

TipHistory::TipHistory(const core::Case& theCase, const mesh::HexMesh& mesh, const std::string& startName)
    : measurement_(mesh),
      table_({"demFemSolver: the tip over the run, every " + std::to_string(kCycles) + " FEM steps (measured as tipDisplacement measures it; docs/postProcessing.md)",
              "delta = mean of the current tip-face node positions - the same in constant/membrane.msh"},
             {{"time", "s"}, {"delta_x", "m"}, {"delta_y", "m"}, {"delta_z", "m"}, {"phi_max", "deg"}, {"phi_tip", "deg"}, {"phi_board", "deg"}}),
      file_(theCase.root() / "postProcessing" / "demFemSolver" / startName / "tipHistory.dat")
{
}

void TipHistory::record(const coupling::CoupledSolver& solver)
{
    if (solver.time() <= lastTime_) return;   // the end of the run can fall on a recorded cycle
    lastTime_ = solver.time();
    const auto& p = solver.fem().positions();
    const mesh::NodeCoordinates positions{p.x, p.y, p.z};
    const auto tip = measurement_.measure(positions);
    const std::array<double, 7> row{solver.time(), tip.displacement.x(), tip.displacement.y(), tip.displacement.z(), tip.phiMax, tip.phiTip, tip.phiBoard};
    table_.addRow(row);
}

void TipHistory::write() const
{
    std::filesystem::create_directories(file_.parent_path());
    table_.write(file_);
}

} // namespace softgrain::solvers
