// tipDisplacement: the free end's displacement and the finger's bending angle over time.
//
// Description
//     For every selected time directory with a `membrane` file, measures against the reference
//     mesh constant/membrane.msh (docs/postProcessing.md):
//       delta_x, delta_y, delta_z  displacement of the tip face centre (the mean of the current
//                                  positions of the nodes of face group "tip"), m
//       phi_max                    the largest bending angle of the finger's axis, deg: the axis
//                                  is the polyline of the centroids of the nodes of each
//                                  reference z-layer; a segment's angle is measured against the
//                                  same segment in the reference (i.e. against -z)
//       phi_tip                    the angle of the last axis segment, at the free end, deg
//       phi_board                  the tip's own angle: the rotation of the finger's tip
//                                  direction by the best-fit rigid rotation of the tip face's
//                                  nodes, i.e. the rigid end board tied to them, deg
//     Writes postProcessing/tipDisplacement/<startTime>/tipDisplacement.dat (one row per time)
//     and axis.dat (the axis at the last time, for plotting the finger's shape), and prints the
//     last time's values as `name = value unit` lines.
//
// Usage
//     tipDisplacement [-case DIR] [-time LIST | -latestTime] [-overwrite]
#include <array>
#include <cstdio>

#include "core/Application.hpp"
#include "postProcessing/MembraneSeries.hpp"
#include "postProcessing/ResultTable.hpp"
#include "postProcessing/TipKinematics.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;

int main(int argc, char* argv[])
{
    const core::AppInfo info{"tipDisplacement",
                             "Tip displacement of the free end's centre and bending angle of the finger's axis at every selected time.",
                             {{"overwrite", "", "replace an existing postProcessing/tipDisplacement/<startTime>/ result"}},
                             true};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto mesh = readCaseMesh(theCase, {"tip"});
        const auto times = membraneTimes(theCase, args.selectTimes(theCase));
        const std::array<std::string, 2> files{"tipDisplacement.dat", "axis.dat"};
        const auto directory = resultDirectory(theCase, "tipDisplacement", times.front().name, files, args.found("overwrite"));

        const TipMeasurement tip(mesh);
        std::printf("Reference mesh: %zu nodes, %zu tip-face nodes, %zu axis layers\n\n", mesh.nodes.size(), mesh.nodesOf("tip").size(),
                    tip.axis().layerCount());

        ResultTable table({"tipDisplacement: tip face centre displacement and bending angle (docs/postProcessing.md)",
                           "delta = mean of the current tip-face node positions - the same in constant/membrane.msh",
                           "phi = angle of an axis segment (reference z-layer node centroids) to its reference direction",
                           "phi_board = the tip direction's rotation by the tip face's (end board's) best-fit rigid rotation"},
                          {{"time", "s"}, {"delta_x", "m"}, {"delta_y", "m"}, {"delta_z", "m"}, {"phi_max", "deg"}, {"phi_tip", "deg"},
                           {"phi_board", "deg"}});
        TipKinematics last;
        io::MembraneState lastState;
        for (const auto& t : times) {
            lastState = readMembraneAt(theCase, t, mesh);
            last = tip.measure(lastState.position);
            const std::array<double, 7> row{t.value,     last.displacement.x(), last.displacement.y(), last.displacement.z(),
                                            last.phiMax, last.phiTip,           last.phiBoard};
            table.addRow(row);
            std::printf("Time = %s  delta = (%.6g %.6g %.6g) m  phi_max = %.6g deg\n", t.name.c_str(), row[1], row[2], row[3], row[4]);
        }

        ResultTable axis({"tipDisplacement: the finger's axis at time " + times.back().name,
                          "one point per reference z-layer (centroid of its nodes), fixed end first"},
                         {{"z0", "m"}, {"x", "m"}, {"y", "m"}, {"z", "m"}, {"ux", "m"}, {"uy", "m"}, {"uz", "m"}});
        const auto points = tip.axis().points(lastState.position);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Eigen::Vector3d u = points[i] - tip.referenceAxis()[i];
            const std::array<double, 7> row{tip.axis().referenceZ()[i], points[i].x(), points[i].y(), points[i].z(), u.x(), u.y(), u.z()};
            axis.addRow(row);
        }
        table.write(directory / files[0]);
        axis.write(directory / files[1]);

        std::printf("\nAt time %s:\n", times.back().name.c_str());
        std::printf("delta_x = %.9g m\ndelta_y = %.9g m\ndelta_z = %.9g m\nphi_max = %.9g deg\nphi_tip = %.9g deg\nphi_board = %.9g deg\n",
                    last.displacement.x(), last.displacement.y(), last.displacement.z(), last.phiMax, last.phiTip, last.phiBoard);
        std::printf("\nWrote %s and %s\n", (directory / files[0]).string().c_str(), (directory / files[1]).string().c_str());
        return 0;
    });
}
