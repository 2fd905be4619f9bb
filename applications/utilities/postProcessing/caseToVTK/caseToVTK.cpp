// caseToVTK: a case's time directories as ParaView series.
//
// Description
//     For every selected time directory writes, under VTK/ (binary, zlib-compressed, atomic):
//       membrane_<time>.vtu   the deformed hexahedral membrane (when <time>/membrane exists):
//                             point data displacement, velocity; cell data volumeRatio (J = V/V0),
//                             greenLagrangeStrain (9 components, at the element centre) and
//                             vonMisesStrain (its von Mises equivalent; no stress is stored in a
//                             time directory, so none is written)
//       endBoard_<time>.vtu   the free-end face (group "tip") where the rigid end board is tied
//       particles_<time>.vtp  the particles (when <time>/particles exists): point data radius
//                             (for glyphs), velocity, angularVelocity, mass, chamber, material
//     and one series per piece: VTK/membrane.pvd, VTK/endBoard.pvd, VTK/particles.pvd, listing
//     the selected times. VTK/ is derived output: files of the same name are replaced (each
//     atomically), like OpenFOAM's foamToVTK; nothing under postProcessing/ is touched.
//
// Usage
//     caseToVTK [-case DIR] [-time LIST | -latestTime]
#include <cstdio>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/Application.hpp"
#include "core/InputError.hpp"
#include "io/StateFiles.hpp"
#include "io/VtkWriters.hpp"
#include "postProcessing/ElementStrain.hpp"
#include "postProcessing/MembraneSeries.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;

namespace {

io::DataArray vectorField(const std::string& name, const mesh::NodeCoordinates& v)
{
    io::DataArray array{name, 3, {}};
    array.values.reserve(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i) array.values.insert(array.values.end(), {v.x[i], v.y[i], v.z[i]});
    return array;
}

io::DataArray particleVector(const std::string& name, const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z)
{
    io::DataArray array{name, 3, {}};
    array.values.reserve(3 * x.size());
    for (std::size_t i = 0; i < x.size(); ++i) array.values.insert(array.values.end(), {x[i], y[i], z[i]});
    return array;
}

template <class T>
io::DataArray scalarField(const std::string& name, const std::vector<T>& values)
{
    return {name, 1, std::vector<double>(values.begin(), values.end())};
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"caseToVTK", "Writes the membrane, end board and particles of each selected time as VTK files and .pvd series.", {}, true};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto mesh = readCaseMesh(theCase, {"tip"});
        const auto times = args.selectTimes(theCase);
        const auto vtk = theCase.root() / "VTK";
        const auto& tipFaces = mesh.faceGroups.at("tip").faces;

        std::vector<io::SeriesEntry> membraneSeries, endBoardSeries, particleSeries;
        for (const auto& t : times) {
            const auto dir = theCase.time(t.name);
            std::printf("Time = %s:", t.name.c_str());
            if (std::filesystem::exists(dir / "membrane")) {
                const auto state = io::readMembrane(dir / "membrane", mesh.nodes.size());
                mesh::NodeCoordinates displacement;
                for (std::size_t i = 0; i < mesh.nodes.size(); ++i) displacement.push_back(state.position[i] - mesh.nodes[i]);
                const auto strain = elementStrains(mesh, state.position);
                const std::vector<io::DataArray> pointData{vectorField("displacement", displacement), vectorField("velocity", state.velocity)};
                const std::vector<io::DataArray> cellData{scalarField("volumeRatio", strain.volumeRatio),
                                                          {"greenLagrangeStrain", 9, strain.greenLagrange},
                                                          scalarField("vonMisesStrain", strain.vonMisesStrain)};
                const std::string membraneFile = "membrane_" + t.name + ".vtu", endBoardFile = "endBoard_" + t.name + ".vtu";
                io::writeHexMeshVtu(vtk / membraneFile, state.position, mesh.hexes, pointData, cellData);
                io::writeQuadsVtu(vtk / endBoardFile, state.position, tipFaces);
                membraneSeries.push_back({t.value, membraneFile});
                endBoardSeries.push_back({t.value, endBoardFile});
                std::printf(" %s %s", membraneFile.c_str(), endBoardFile.c_str());
            }
            if (std::filesystem::exists(dir / "particles")) {
                // Material indices are written as they are; checking them against
                // constant/materialProperties is the solver's job, not the viewer's.
                const auto p = io::readParticles(dir / "particles", std::numeric_limits<std::size_t>::max());
                const std::vector<io::DataArray> pointData{scalarField("radius", p.radius), particleVector("velocity", p.vx, p.vy, p.vz),
                                                           particleVector("angularVelocity", p.wx, p.wy, p.wz), scalarField("mass", p.mass),
                                                           scalarField("chamber", p.chamber), scalarField("material", p.material)};
                const std::string particleFile = "particles_" + t.name + ".vtp";
                io::writeParticlesVtp(vtk / particleFile, p.x, p.y, p.z, pointData);
                particleSeries.push_back({t.value, particleFile});
                std::printf(" %s (%zu particles)", particleFile.c_str(), p.size());
            }
            std::printf("\n");
        }
        if (membraneSeries.empty() && particleSeries.empty())
            throw core::InputError({theCase.root().string(), 0}, "", "none of the selected time directories holds a membrane or particles file");

        std::printf("\n");
        for (const auto& [name, series] : {std::pair{"membrane.pvd", &membraneSeries}, std::pair{"endBoard.pvd", &endBoardSeries},
                                           std::pair{"particles.pvd", &particleSeries}}) {
            if (series->empty()) continue;
            io::writePvd(vtk / name, *series);
            std::printf("Wrote VTK/%s (%zu times)\n", name, series->size());
        }
        return 0;
    });
}
