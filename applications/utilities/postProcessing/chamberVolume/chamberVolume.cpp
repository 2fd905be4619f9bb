// chamberVolume: the volume of each cavity and the volume ratio J over time.
//
// Description
//     For every selected time directory with a `membrane` file, computes the volume enclosed by
//     each cavity's deformed surface (face groups chamber1, chamber2; one for a single-chamber
//     finger) by the divergence theorem, exact for the bilinear faces of the mesh. The faces'
//     normals point into the cavity (out of the material), so the volume is minus the flux.
//     J_k = V_k,initial / V_k(t), where V_initial is the cavity of the undeformed reference mesh
//     constant/membrane.msh (the paper's "before actuation"); J > 1 when the chamber shrinks.
//     Writes postProcessing/chamberVolume/<startTime>/chamberVolume.dat and prints the last
//     time's values as `name = value unit` lines.
//
// Usage
//     chamberVolume [-case DIR] [-time LIST | -latestTime] [-overwrite]
#include <array>
#include <cstdio>

#include "core/Application.hpp"
#include "postProcessing/ChamberVolume.hpp"
#include "postProcessing/MembraneSeries.hpp"
#include "postProcessing/ResultTable.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;

int main(int argc, char* argv[])
{
    const core::AppInfo info{"chamberVolume",
                             "Volume of each cavity (divergence theorem over its deformed surface) and J = V_initial/V at every selected time.",
                             {{"overwrite", "", "replace an existing postProcessing/chamberVolume/<startTime>/ result"}},
                             true};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto mesh = readCaseMesh(theCase, {"chamber1"});
        const auto chambers = chamberGroups(mesh);
        const auto times = membraneTimes(theCase, args.selectTimes(theCase));
        const std::array<std::string, 1> files{"chamberVolume.dat"};
        const auto directory = resultDirectory(theCase, "chamberVolume", times.front().name, files, args.found("overwrite"));

        std::vector<double> initial;
        std::vector<Column> columns{{"time", "s"}};
        for (const auto& name : chambers) {
            initial.push_back(cavityVolume(mesh.nodes, mesh.faceGroups.at(name).faces));
            std::printf("%s: %zu faces, initial volume %.9e m^3\n", name.c_str(), mesh.faceGroups.at(name).faces.size(), initial.back());
        }
        // Names appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
        const auto numbered = [](char letter, std::size_t k) { return std::string(1, letter).append(std::to_string(k + 1)); };
        for (std::size_t k = 0; k < chambers.size(); ++k) columns.push_back({numbered('V', k), "m^3"});
        for (std::size_t k = 0; k < chambers.size(); ++k) columns.push_back({numbered('J', k), "-"});
        ResultTable table({"chamberVolume: cavity volumes by the divergence theorem over the deformed cavity surfaces",
                           "J = V_initial / V, V_initial from the reference mesh constant/membrane.msh"},
                          columns);

        std::vector<double> row;
        for (const auto& t : times) {
            const auto state = readMembraneAt(theCase, t, mesh);
            row.assign(1, t.value);
            for (const auto& name : chambers) row.push_back(cavityVolume(state.position, mesh.faceGroups.at(name).faces));
            for (std::size_t k = 0; k < chambers.size(); ++k) row.push_back(initial[k] / row[1 + k]);
            table.addRow(row);
            std::printf("Time = %s ", t.name.c_str());
            for (std::size_t k = 0; k < chambers.size(); ++k) std::printf(" V%zu = %.6e m^3  J%zu = %.6g", k + 1, row[1 + k], k + 1, row[1 + chambers.size() + k]);
            std::printf("\n");
        }
        table.write(directory / files[0]);

        std::printf("\nAt time %s:\n", times.back().name.c_str());
        for (std::size_t k = 0; k < chambers.size(); ++k) std::printf("V%zu = %.9e m^3\n", k + 1, row[1 + k]);
        for (std::size_t k = 0; k < chambers.size(); ++k) std::printf("J%zu = %.9g\n", k + 1, row[1 + chambers.size() + k]);
        std::printf("\nWrote %s\n", (directory / files[0]).string().c_str());
        return 0;
    });
}
