// holdingForce: how hard a gripper holds its object, from a pull test.
//
// Description
//     Reads the object's history that demFemSolver writes with constant/objectProperties
//     (postProcessing/demFemSolver/<startTime>/objectForce.dat, restarts joined in time order) and
//     the pull from objectProperties: a prescribed object pulled at prescribed/velocity from
//     prescribed/startTime, or a free one released at releaseTime under its weight and pulled by
//     the ramped load `pull`. Along the pull direction e it reports (docs/postProcessing.md,
//     "holdingForce"):
//       holdingForce      the peak of the fingers' resisting force R = -F . e from the pull on, N
//       slipDisplacement  the pull displacement u = (c - c_pull) . e at that peak, m
//       driftBeforePull   how far a free object moved along the pull between its release and
//                         the pull's start, m (moving against the pull, squeezed up into the
//                         grip, is negative), and whether it was held (less than 1 % of its size
//                         along the pull; "undecided" when a free fall over that time would move
//                         it less than 4 times as much)
//       the contact area and normal force at the pull's start, and each finger's share of the
//       grip and of the peak.
//     Writes postProcessing/holdingForce/<startTime>/holdingForce.dat (the pull's force against
//     displacement, finger by finger) and prints `name = value unit` lines.
//
// Usage
//     holdingForce [-case DIR] [-overwrite]
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/Application.hpp"
#include "coupling/CaseSettings.hpp"
#include "postProcessing/HoldingForce.hpp"
#include "postProcessing/ResultTable.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;

namespace {

// Every objectForce.dat under postProcessing/demFemSolver, in the order of their start times, each
// up to the next one's start (a restart continues the record from its own start).
ParsedTable readObjectHistory(const core::Case& theCase, std::filesystem::path& first)
{
    std::map<double, std::filesystem::path> files;
    const auto root = theCase.root() / "postProcessing" / "demFemSolver";
    if (std::filesystem::is_directory(root))
        for (const auto& d : std::filesystem::directory_iterator(root))
            if (std::filesystem::exists(d.path() / "objectForce.dat")) files[std::stod(d.path().filename().string())] = d.path() / "objectForce.dat";
    if (files.empty())
        throw core::InputError({(root / "0" / "objectForce.dat").string(), 0}, "",
                               "no object history: run demFemSolver on a case with constant/objectProperties first");
    first = files.begin()->second;
    ParsedTable joined;
    for (auto it = files.begin(); it != files.end(); ++it) {
        ParsedTable part = readTable(it->second);
        if (joined.columns.empty()) joined.columns = part.columns;
        const auto next = std::next(it);
        for (auto& row : part.rows)
            if (next == files.end() || row[0] < next->first) joined.rows.push_back(std::move(row));
    }
    return joined;
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"holdingForce", "The holding force of a grasp's pull test from the object's force history.",
                             {{"overwrite", "", "replace an existing postProcessing/holdingForce/<startTime>/ result"}},
                             false};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());

        // 1. The pull, from constant/objectProperties.
        const auto settings = coupling::readCaseSettings(theCase, core::Messages::quiet());
        if (!settings.object)
            throw core::InputError({theCase.constant("objectProperties").string(), 0}, "", "the case has no object to hold (constant/objectProperties)");
        const fem::RigidObject& object = settings.object->object;
        PullTest test;
        if (object.motion == fem::ObjectMotion::prescribed) {
            test.direction = object.prescribed.value;
            test.pullStart = test.releaseTime = object.prescribed.startTime;
        } else {
            const bool pulled = object.pull.value.squaredNorm() > 0;
            test.direction = pulled ? object.pull.value : object.gravity;
            test.releaseTime = object.releaseTime;
            test.pullStart = pulled ? std::max(object.pull.startTime, object.releaseTime) : object.releaseTime;
        }
        if (!(test.direction.norm() > 0))
            throw core::InputError({theCase.constant("objectProperties").string(), 0}, "",
                                   "no pull to measure: expected a prescribed velocity, a pull force or gravity on the object");
        test.direction.normalize();
        test.heldTolerance = 0.01 * object.geometry.boundingRadius();
        std::printf("Pull along (%g %g %g) from t = %g s; released at %g s\n", test.direction.x(), test.direction.y(), test.direction.z(), test.pullStart,
                    test.releaseTime);

        // 2. The record, and the pull read from it.
        std::filesystem::path file;
        const ParsedTable history = readObjectHistory(theCase, file);
        const HoldingResult r = analysePull(history, file, test);

        // 3. The force against displacement.
        std::vector<Column> columns{{"time", "s"}, {"displacement", "m"}, {"resistingForce", "N"}, {"contacts", "-"}, {"area", "m^2"}, {"normalForce", "N"}};
        for (std::size_t k = 1; k <= r.gripAtPull.size(); ++k) columns.push_back({"finger" + std::to_string(k) + "_resistingForce", "N"});
        ResultTable table({"holdingForce: the pull test (docs/postProcessing.md)",
                           "displacement u = (c - c_pull) . e along the pull e; resistingForce R = -F . e, F the membrane's contact force on the object"},
                          columns);
        for (const auto& row : r.curve) table.addRow(row);
        const std::array<std::string, 1> files{"holdingForce.dat"};
        const auto directory = resultDirectory(theCase, "holdingForce", file.parent_path().filename().string(), files, args.found("overwrite"));
        table.write(directory / files[0]);

        std::printf("\nGrip at the pull's start (t = %g s): contact area %.4g mm^2, normal force %.4g N\n", test.pullStart, 1e6 * r.contactAreaAtPull,
                    r.normalForceAtPull);
        for (std::size_t k = 0; k < r.gripAtPull.size(); ++k)
            std::printf("  finger %zu: area %.4g mm^2, normal force %.4g N; at the peak: resisting %.4g N, area %.4g mm^2\n", k + 1, 1e6 * r.gripAtPull[k].area,
                        r.gripAtPull[k].normalForce, r.gripAtPeak[k].resistingForce, 1e6 * r.gripAtPeak[k].area);
        // Held means something only if an unheld object would have moved visibly in that time.
        const double freeFall = 0.5 * object.gravity.norm() * (test.pullStart - test.releaseTime) * (test.pullStart - test.releaseTime);
        const bool decided = object.motion == fem::ObjectMotion::free && freeFall >= 4 * test.heldTolerance;
        std::printf("\nholdingForce = %.9g N\nslipDisplacement = %.9g m\npeakTime = %.9g s\ndriftBeforePull = %.9g m\nmoveBeforePull = %.9g m\nheldBeforePull = %s\n",
                    r.holdingForce, r.slipDisplacement, r.peakTime, r.driftBeforePull, r.moveBeforePull,
                    !decided ? "undecided" : r.heldBeforePull ? "yes" : "no");
        if (!decided)
            std::printf("(held: undecided: from the release to the pull a free fall moves the object %.3g m, less than 4 times the %.3g m tolerance)\n",
                        freeFall, test.heldTolerance);
        std::printf("\nWrote %s\n", (directory / files[0]).string().c_str());
        return 0;
    });
}
