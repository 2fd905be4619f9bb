#include "RunHistory.hpp"

#include <array>
#include <string>
#include <vector>

namespace softgrain::solvers {

namespace {

postProcessing::ResultTable objectTable(std::size_t fingers)
{
    std::vector<postProcessing::Column> columns{{"time", "s"},       {"centre_x", "m"}, {"centre_y", "m"},   {"centre_z", "m"},
                                                {"force_x", "N"},    {"force_y", "N"},  {"force_z", "N"},    {"contacts", "-"},
                                                {"sticking", "-"},   {"area", "m^2"},   {"normalForce", "N"}, {"penetration", "m"},
                                                {"applied_x", "N"},  {"applied_y", "N"}, {"applied_z", "N"}};
    for (std::size_t k = 1; k <= fingers; ++k)
        for (const char* what : {"force_x", "force_y", "force_z", "area", "normalForce"})
            columns.push_back({"finger" + std::to_string(k) + "_" + what, std::string(what) == "area" ? "m^2" : "N"});
    return postProcessing::ResultTable({"demFemSolver: the object over the run, every " + std::to_string(RunHistory::kCycles) + " FEM steps",
                                        "force: the membrane's contact force on the object (its weight excluded); contacts, sticking: membrane "
                                        "nodes touching it, and of them those below the Coulomb limit; area: their tributary area; "
                                        "penetration: the deepest node; applied: the load besides the contacts (weight and pull, once released); "
                                        "fingerK_*: the contact by finger (the mesh's separate parts)"},
                                       std::move(columns));
}

} // namespace

RunHistory::RunHistory(const core::Case& theCase, const mesh::HexMesh& mesh, const std::string& startName, bool object, std::size_t fingers)
    : measurement_(mesh),
      table_({"demFemSolver: the tip over the run, every " + std::to_string(kCycles) + " FEM steps (measured as tipDisplacement measures it; docs/postProcessing.md)",
              "delta = mean of the current tip-face node positions - the same in constant/membrane.msh"},
             {{"time", "s"}, {"delta_x", "m"}, {"delta_y", "m"}, {"delta_z", "m"}, {"phi_max", "deg"}, {"phi_tip", "deg"}, {"phi_board", "deg"}}),
      file_(theCase.root() / "postProcessing" / "demFemSolver" / startName / "tipHistory.dat"),
      objectFile_(file_.parent_path() / "objectForce.dat")
{
    if (object) objectTable_ = objectTable(fingers);
}

void RunHistory::record(const coupling::CoupledSolver& solver)
{
    if (solver.time() <= lastTime_) return;   // the end of the run can fall on a recorded cycle
    lastTime_ = solver.time();
    const auto& p = solver.fem().positions();
    const mesh::NodeCoordinates positions{p.x, p.y, p.z};
    const auto tip = measurement_.measure(positions);
    const std::array<double, 7> row{solver.time(), tip.displacement.x(), tip.displacement.y(), tip.displacement.z(), tip.phiMax, tip.phiTip, tip.phiBoard};
    table_.addRow(row);
    // The object's row at the time its load was evaluated (the last cycle's start), with the centre
    // it had then; none before this solver's first cycle (a restart has no load yet at its start).
    if (!objectTable_ || !(solver.objectLoadTime() > lastObjectTime_)) return;
    lastObjectTime_ = solver.objectLoadTime();
    const auto& object = *solver.object();
    const auto& load = solver.objectLoad();
    std::vector<double> objectRow{solver.objectLoadTime(),
                                  load.centre.x(),
                                  load.centre.y(),
                                  load.centre.z(),
                                  load.force.x(),
                                  load.force.y(),
                                  load.force.z(),
                                  static_cast<double>(load.contacts),
                                  static_cast<double>(load.sticking),
                                  load.area,
                                  load.normalForce,
                                  load.largestPenetration};
    const Eigen::Vector3d applied = object.appliedLoad(solver.objectLoadTime());
    objectRow.insert(objectRow.end(), {applied.x(), applied.y(), applied.z()});
    for (const auto& finger : load.parts)
        objectRow.insert(objectRow.end(), {finger.force.x(), finger.force.y(), finger.force.z(), finger.area, finger.normalForce});
    objectTable_->addRow(objectRow);
}

void RunHistory::write() const
{
    std::filesystem::create_directories(file_.parent_path());
    table_.write(file_);
    if (objectTable_) objectTable_->write(objectFile_);
}

} // namespace softgrain::solvers
