// caseToVTK: a case's time directories as ParaView series.
//
// Description
//     For every selected time directory writes, under VTK/ (binary, zlib-compressed, atomic):
//       membrane_<time>.vtu   the deformed hexahedral membrane (when <time>/membrane exists):
//                             point data displacement, velocity; cell data volumeRatio (J = V/V0),
//                             greenLagrangeStrain (9 components, at the element centre) and
//                             vonMisesStrain (its von Mises equivalent); and, for a solver case
//                             (constant/ and system/ dictionaries present), cauchyStress (9
//                             components) and vonMisesStress from the elastic part of F
//                             (the eigenstrain removed) and the membrane material
//       endBoard_<time>.vtu   the free-end face (group "tip") where the rigid end board is tied
//       particles_<time>.vtp  the particles (when <time>/particles exists): point data radius
//                             (for glyphs), velocity, angularVelocity, mass, chamber, material,
//                             contactCount (touching particles and membrane contacts) and, when
//                             the solver's <time>/dem.state is there, force
//       object_<time>.vtp     the grasped object's surface at its pose (constant/objectProperties;
//                             the pose of <time>/object.state, the initial one at time 0)
//     and one series per piece: VTK/membrane.pvd, VTK/endBoard.pvd, VTK/particles.pvd,
//     VTK/object.pvd, listing
//     the selected times. VTK/ is derived output: files of the same name are replaced (each
//     atomically), like OpenFOAM's foamToVTK; nothing under postProcessing/ is touched.
//
// Usage
//     caseToVTK [-case DIR] [-time LIST | -latestTime]
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <variant>
#include <vector>

#include "coupling/CaseSettings.hpp"
#include "coupling/DemStateFile.hpp"
#include "coupling/ObjectStateFile.hpp"
#include "fem/Eigenstrain.hpp"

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

// The object's surface at a pose.
io::ObjectSurface objectSurface(const fem::ObjectGeometry& g, const fem::RigidBodyState& pose)
{
    io::ObjectSurface s;
    s.shape = g.shape == fem::ObjectShape::sphere     ? io::ObjectSurface::Shape::sphere
              : g.shape == fem::ObjectShape::cylinder ? io::ObjectSurface::Shape::cylinder
                                                      : io::ObjectSurface::Shape::box;
    s.radius = g.radius;
    s.length = g.length;
    for (int i = 0; i < 3; ++i) {
        s.size[i] = g.size[i];
        s.centre[i] = pose.centre[i];
        for (int j = 0; j < 3; ++j) s.rotation[3 * i + j] = pose.rotation(i, j);
    }
    return s;
}

} // namespace

// Cauchy stress of every element at the centre, from the elastic part Fe = F / (1 + eps(t)) of
// the deformation (the eigenstrain itself is stress-free): only when the case holds the solver's
// dictionaries, which name the membrane material and the actuation.
std::optional<coupling::CaseSettings> solverSettings(const core::Case& theCase)
{
    for (const char* file : {"constant/materialProperties", "constant/actuationProperties", "constant/contactProperties", "system/controlDict"})
        if (!std::filesystem::exists(theCase.root() / file)) return std::nullopt;
    return coupling::readCaseSettings(theCase);
}

double eigenstrainAt(const coupling::CaseSettings& s, double time)
{
    if (s.actuation.mode != coupling::ActuationMode::shrinkage) return 0.0;
    const auto shape = fem::rampLawByName(s.actuation.law);
    return s.actuation.finalStrain * shape(std::clamp(time / s.actuation.actuationTime, 0.0, 1.0));
}

std::pair<std::vector<double>, std::vector<double>> elementStresses(const mesh::HexMesh& mesh, const mesh::NodeCoordinates& current,
                                                                    const fem::Material& material, double eigenstrain)
{
    std::vector<double> cauchy, vonMises;
    for (const auto& hex : mesh.hexes) {
        const Eigen::Matrix3d F = centreDeformationGradient(mesh.nodes, current, hex) / (1.0 + eigenstrain);
        const Eigen::Matrix3d P = std::visit([&](const auto& m) { return fem::stressAndEnergy(m, F).firstPiola; }, material);
        const Eigen::Matrix3d sigma = P * F.transpose() / F.determinant();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) cauchy.push_back(sigma(i, j));
        const Eigen::Matrix3d deviator = sigma - sigma.trace() / 3.0 * Eigen::Matrix3d::Identity();
        vonMises.push_back(std::sqrt(1.5 * deviator.cwiseProduct(deviator).sum()));
    }
    return {cauchy, vonMises};
}

// Touching particle pairs per particle, by sweep and prune along x.
std::vector<double> pairContactCounts(const dem::ParticleData& p)
{
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.x[a] < p.x[b]; });
    const double largest = p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
    std::vector<double> count(p.size(), 0.0);
    for (std::size_t a = 0; a < order.size(); ++a)
        for (std::size_t b = a + 1; b < order.size() && p.x[order[b]] - p.x[order[a]] < p.radius[order[a]] + largest; ++b) {
            const auto i = order[a], j = order[b];
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j], reach = p.radius[i] + p.radius[j];
            if (dx * dx + dy * dy + dz * dz < reach * reach) { count[i] += 1; count[j] += 1; }
        }
    return count;
}

int main(int argc, char* argv[])
{
    const core::AppInfo info{"caseToVTK", "Writes the membrane, end board and particles of each selected time as VTK files and .pvd series.", {}, true};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto mesh = readCaseMesh(theCase, {"tip"});
        const auto times = args.selectTimes(theCase);
        const auto vtk = theCase.root() / "VTK";
        const auto& tipFaces = mesh.faceGroups.at("tip").faces;
        const auto settings = solverSettings(theCase);

        std::vector<io::SeriesEntry> membraneSeries, endBoardSeries, particleSeries, objectSeries;
        for (const auto& t : times) {
            const auto dir = theCase.time(t.name);
            std::printf("Time = %s:", t.name.c_str());
            if (std::filesystem::exists(dir / "membrane")) {
                const auto state = io::readMembrane(dir / "membrane", mesh.nodes.size());
                mesh::NodeCoordinates displacement;
                for (std::size_t i = 0; i < mesh.nodes.size(); ++i) displacement.push_back(state.position[i] - mesh.nodes[i]);
                const auto strain = elementStrains(mesh, state.position);
                const std::vector<io::DataArray> pointData{vectorField("displacement", displacement), vectorField("velocity", state.velocity)};
                std::vector<io::DataArray> cellData{scalarField("volumeRatio", strain.volumeRatio),
                                                    {"greenLagrangeStrain", 9, strain.greenLagrange},
                                                    scalarField("vonMisesStrain", strain.vonMisesStrain)};
                if (settings) {
                    auto [cauchy, vonMises] = elementStresses(mesh, state.position, settings->membrane.material, eigenstrainAt(*settings, t.value));
                    cellData.push_back({"cauchyStress", 9, std::move(cauchy)});
                    cellData.push_back(scalarField("vonMisesStress", vonMises));
                }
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
                std::vector<io::DataArray> pointData{scalarField("radius", p.radius), particleVector("velocity", p.vx, p.vy, p.vz),
                                                     particleVector("angularVelocity", p.wx, p.wy, p.wz), scalarField("mass", p.mass),
                                                     scalarField("chamber", p.chamber), scalarField("material", p.material)};
                // Forces and contacts come from the solver's restart state, when there is one.
                std::vector<double> contacts = pairContactCounts(p);
                if (std::filesystem::exists(dir / "dem.state")) {
                    const auto state = coupling::readDemState(dir / "dem.state");
                    if (state.particles.size() == p.size()) {
                        pointData.push_back(particleVector("force", state.particles.fx, state.particles.fy, state.particles.fz));
                        for (const auto& wall : state.wallContacts)
                            for (std::size_t i = 0; i < p.size(); ++i) contacts[i] += static_cast<double>(wall[i].size());
                    }
                }
                pointData.push_back(scalarField("contactCount", contacts));
                const std::string particleFile = "particles_" + t.name + ".vtp";
                io::writeParticlesVtp(vtk / particleFile, p.x, p.y, p.z, pointData);
                particleSeries.push_back({t.value, particleFile});
                std::printf(" %s (%zu particles)", particleFile.c_str(), p.size());
            }
            if (settings && settings->object && (t.value == 0 || std::filesystem::exists(dir / "object.state"))) {
                const auto& object = settings->object->object;
                const fem::RigidBodyState pose = t.value == 0 && !std::filesystem::exists(dir / "object.state") ? object.state
                                                                                                                 : coupling::readObjectState(dir / "object.state").body;
                const std::string objectFile = "object_" + t.name + ".vtp";
                io::writeObjectVtp(vtk / objectFile, objectSurface(object.geometry, pose));
                objectSeries.push_back({t.value, objectFile});
                std::printf(" %s", objectFile.c_str());
            }
            std::printf("\n");
        }
        if (membraneSeries.empty() && particleSeries.empty())
            throw core::InputError({theCase.root().string(), 0}, "", "none of the selected time directories holds a membrane or particles file");

        std::printf("\n");
        for (const auto& [name, series] : {std::pair{"membrane.pvd", &membraneSeries}, std::pair{"endBoard.pvd", &endBoardSeries},
                                           std::pair{"particles.pvd", &particleSeries}, std::pair{"object.pvd", &objectSeries}}) {
            if (series->empty()) continue;
            io::writePvd(vtk / name, *series);
            std::printf("Wrote VTK/%s (%zu times)\n", name, series->size());
        }
        return 0;
    });
}
