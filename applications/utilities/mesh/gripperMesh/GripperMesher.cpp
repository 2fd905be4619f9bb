#include "GripperMesher.hpp"

#include <stdexcept>
#include <unistd.h>

#include <Eigen/Core>
#include <gmsh.h>
#include <omp.h>

#include "core/AtomicFile.hpp"

namespace softgrain::gripperMesh {
namespace {

// gmsh's state is process-wide; this keeps its lifetime to one scope and gives OpenMP back its
// thread count afterwards.
class GmshSession {
public:
    GmshSession() : threads_(omp_get_max_threads())
    {
        gmsh::initialize();
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.NumThreads", 1);
        omp_set_num_threads(threads_);
    }
    ~GmshSession()
    {
        gmsh::finalize();
        omp_set_num_threads(threads_);
    }
    GmshSession(const GmshSession&) = delete;
    GmshSession& operator=(const GmshSession&) = delete;

private:
    int threads_;
};

using Grid = std::vector<std::vector<int>>;   // [i][j] -> tag

// Extrudes every patch by dz with `layers` hexahedra; returns the top surfaces and volumes.
void extrudePatches(const Grid& patches, double dz, int layers, Grid& tops, Grid& volumes)
{
    gmsh::vectorpair input;
    for (const auto& column : patches)
        for (int tag : column) input.push_back({2, tag});
    gmsh::vectorpair output;
    gmsh::model::geo::extrude(input, 0, 0, dz, output, {layers}, {}, true);
    // gmsh returns, per input surface, its top surface followed by the volume and the sides.
    std::vector<std::pair<int, int>> topAndVolume;
    for (std::size_t k = 1; k < output.size(); ++k)
        if (output[k].first == 3) topAndVolume.push_back({output[k - 1].second, output[k].second});
    if (topAndVolume.size() != input.size()) throw std::logic_error("gmsh extrusion returned an unexpected number of volumes");
    tops = patches;
    volumes = patches;
    std::size_t n = 0;
    for (std::size_t i = 0; i < patches.size(); ++i)
        for (std::size_t j = 0; j < patches[i].size(); ++j, ++n) {
            tops[i][j] = topAndVolume[n].first;
            volumes[i][j] = topAndVolume[n].second;
        }
}

std::vector<int> surfacesIn(const mesh::Box& box, double tolerance)
{
    gmsh::vectorpair found;
    gmsh::model::getEntitiesInBoundingBox(box.x0 - tolerance, box.y0 - tolerance, box.z0 - tolerance, box.x1 + tolerance,
                                          box.y1 + tolerance, box.z1 + tolerance, found, 2);
    std::vector<int> tags;
    for (const auto& [dim, tag] : found) tags.push_back(tag);
    return tags;
}

// Steps 1-3 of one finger, its cross-section's points placed as the gripper's finger `finger`
// (the finger's own frame for a single finger): the axis stays z, so the extrusions along z
// build every finger alike.
void buildFinger(const mesh::GripperGeometry& g, int finger)
{
    const auto xs = g.xBreaks(), ys = g.yBreaks(), zs = g.zBreaks();
    const auto nx = g.cells(xs), ny = g.cells(ys), nz = g.cells(zs);
    const std::size_t px = xs.size(), py = ys.size();

    // 1. Points and lines of the cross-section at the free end, z = -L.
    Grid points(px, std::vector<int>(py));
    for (std::size_t i = 0; i < px; ++i)
        for (std::size_t j = 0; j < py; ++j) {
            const Eigen::Vector3d p = g.place(finger, {xs[i], ys[j], zs[0]});
            points[i][j] = gmsh::model::geo::addPoint(p.x(), p.y(), p.z());
        }
    Grid alongX(px - 1, std::vector<int>(py)), alongY(px, std::vector<int>(py - 1));
    for (std::size_t i = 0; i + 1 < px; ++i)
        for (std::size_t j = 0; j < py; ++j) {
            alongX[i][j] = gmsh::model::geo::addLine(points[i][j], points[i + 1][j]);
            gmsh::model::geo::mesh::setTransfiniteCurve(alongX[i][j], nx[i] + 1);
        }
    for (std::size_t i = 0; i < px; ++i)
        for (std::size_t j = 0; j + 1 < py; ++j) {
            alongY[i][j] = gmsh::model::geo::addLine(points[i][j], points[i][j + 1]);
            gmsh::model::geo::mesh::setTransfiniteCurve(alongY[i][j], ny[j] + 1);
        }

    // 2. One structured quad patch per cell of the break-point grid, cavities included.
    Grid patches(px - 1, std::vector<int>(py - 1));
    for (std::size_t i = 0; i + 1 < px; ++i)
        for (std::size_t j = 0; j + 1 < py; ++j) {
            const int loop = gmsh::model::geo::addCurveLoop({alongX[i][j], alongY[i + 1][j], -alongX[i][j + 1], -alongY[i][j]});
            patches[i][j] = gmsh::model::geo::addPlaneSurface({loop});
            gmsh::model::geo::mesh::setTransfiniteSurface(patches[i][j]);
            gmsh::model::geo::mesh::setRecombine(2, patches[i][j]);
        }

    // 3. Three extruded segments; the middle segment's cavity volumes are removed.
    Grid bottomTops, bottomVolumes, middleTops, middleVolumes, topTops, topVolumes;
    extrudePatches(patches, zs[1] - zs[0], nz[0], bottomTops, bottomVolumes);
    extrudePatches(bottomTops, zs[2] - zs[1], nz[1], middleTops, middleVolumes);
    extrudePatches(middleTops, zs[3] - zs[2], nz[2], topTops, topVolumes);
    const std::vector<std::size_t> cavityColumns =
        g.variant == mesh::ChamberVariant::singleChamber ? std::vector<std::size_t>{1} : std::vector<std::size_t>{1, 3};
    gmsh::vectorpair cavityVolumes;
    for (std::size_t i : cavityColumns) cavityVolumes.push_back({3, middleVolumes[i][1]});
    gmsh::model::geo::remove(cavityVolumes, false);
}

// The surfaces of finger `finger` that lie in `box` of the finger's own frame, found by their
// corner points brought back into that frame (a turned finger's boxes are not the world's).
std::vector<int> fingerSurfacesIn(const mesh::GripperGeometry& g, int finger, const mesh::Box& box, double tolerance)
{
    const auto within = [tolerance](const Eigen::Vector3d& p, const mesh::Box& b) {
        return p.x() >= b.x0 - tolerance && p.x() <= b.x1 + tolerance && p.y() >= b.y0 - tolerance && p.y() <= b.y1 + tolerance
               && p.z() >= b.z0 - tolerance && p.z() <= b.z1 + tolerance;
    };
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    std::vector<int> tags;
    for (const auto& surface : surfaces) {
        gmsh::vectorpair corners;
        gmsh::model::getBoundary({surface}, corners, false, false, true);
        bool inside = !corners.empty();
        for (const auto& [dim, point] : corners) {
            std::vector<double> xyz, none;
            gmsh::model::getValue(0, point, none, xyz);
            inside = inside && within(g.local(finger, {xyz[0], xyz[1], xyz[2]}), box);
        }
        if (inside) tags.push_back(surface.second);
    }
    return tags;
}

} // namespace

void writeGripperMesh(const mesh::GripperGeometry& g, const std::filesystem::path& mshFile)
{
    const GmshSession session;
    gmsh::model::add("gripper");
    for (int finger = 0; finger < g.fingers; ++finger) buildFinger(g, finger);
    gmsh::model::geo::synchronize();

    // 4. Physical groups, found by position; a gripper's groups hold every finger's surfaces.
    const double tol = 1e-6 * std::max({g.width(), g.b, g.L});
    gmsh::vectorpair volumes;
    gmsh::model::getEntities(volumes, 3);
    std::vector<int> volumeTags;
    for (const auto& [dim, tag] : volumes) volumeTags.push_back(tag);
    gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, volumeTags), "membrane");

    const double W = g.width();
    const auto surfaces = [&](const mesh::Box& box) {
        if (g.fingers == 1) return surfacesIn(box, tol);
        std::vector<int> tags;
        for (int finger = 0; finger < g.fingers; ++finger)
            for (int tag : fingerSurfacesIn(g, finger, box, tol)) tags.push_back(tag);
        return tags;
    };
    const auto addSurfaceGroup = [](const std::vector<int>& tags, const std::string& name) {
        if (tags.empty()) throw std::logic_error("gripperMesh found no surface for group " + name);
        gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, tags), name);
    };
    addSurfaceGroup(surfaces({0, W, 0, g.b, 0, 0}), "fixed");
    addSurfaceGroup(surfaces({0, W, 0, g.b, -g.L, -g.L}), "tip");
    const auto cavities = g.cavities();
    for (std::size_t k = 0; k < cavities.size(); ++k) addSurfaceGroup(surfaces(cavities[k]), "chamber" + std::to_string(k + 1));
    std::vector<int> outer;
    for (const mesh::Box& side : {mesh::Box{0, 0, 0, g.b, -g.L, 0}, mesh::Box{W, W, 0, g.b, -g.L, 0},
                                  mesh::Box{0, W, 0, 0, -g.L, 0}, mesh::Box{0, W, g.b, g.b, -g.L, 0}})
        for (int tag : surfaces(side)) outer.push_back(tag);
    addSurfaceGroup(outer, "outer");

    // 5. Mesh, merge the nodes the separate extrusions duplicated, write .msh 4.1 atomically.
    gmsh::model::mesh::generate(3);
    gmsh::model::mesh::removeDuplicateNodes();
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::option::setNumber("Mesh.SaveAll", 0);
    std::filesystem::create_directories(mshFile.parent_path());
    std::string temporaryName(1, '.');   // appended piecewise: GCC 12 warns falsely on "." + std::string
    temporaryName.append(mshFile.stem().string()).append(".tmp-").append(std::to_string(::getpid())).append(".msh");
    const auto temporary = mshFile.parent_path() / temporaryName;
    gmsh::write(temporary.string());
    core::syncFile(temporary);   // data on the disk before the name (core/AtomicFile.hpp)
    std::filesystem::rename(temporary, mshFile);
    core::syncDirectory(mshFile.parent_path());
}

} // namespace softgrain::gripperMesh
