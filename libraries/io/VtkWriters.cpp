#include "io/VtkWriters.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "core/AtomicFile.hpp"

#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace softgrain::io {
namespace {

vtkNew<vtkPoints> makePoints(std::span<const double> x, std::span<const double> y, std::span<const double> z)
{
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), x[i], y[i], z[i]);
    return points;
}

void addArrays(vtkDataSetAttributes* attributes, std::span<const DataArray> arrays, std::size_t count, const std::string& where)
{
    for (const auto& a : arrays) {
        if (a.values.size() != count * static_cast<std::size_t>(a.components))
            throw std::invalid_argument("VTK " + where + " array '" + a.name + "' has " + std::to_string(a.values.size()) + " values, expected " + std::to_string(count * a.components));
        vtkNew<vtkDoubleArray> array;
        array->SetName(a.name.c_str());
        array->SetNumberOfComponents(a.components);
        array->SetNumberOfTuples(static_cast<vtkIdType>(count));
        std::copy(a.values.begin(), a.values.end(), array->GetPointer(0));
        attributes->AddArray(array);
    }
}

std::filesystem::path temporaryFor(const std::filesystem::path& file)
{
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
    std::string name(1, '.');
    name.append(file.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
    return file.parent_path() / name;
}

template <class Writer, class Data> void writeAtomically(const std::filesystem::path& file, Data* data)
{
    std::filesystem::create_directories(file.parent_path().empty() ? "." : file.parent_path());
    const auto temporary = temporaryFor(file);
    vtkNew<Writer> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + file.string() + " (disk full or not writable?)");
    }
    core::syncFile(temporary);   // data on the disk before the name (core/AtomicFile.hpp)
    std::filesystem::rename(temporary, file);
    core::syncDirectory(file.parent_path());
}

} // namespace

void writeHexMeshVtu(const std::filesystem::path& file, const mesh::NodeCoordinates& nodes, std::span<const mesh::Hex> hexes,
                     std::span<const DataArray> pointData, std::span<const DataArray> cellData)
{
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(makePoints(nodes.x, nodes.y, nodes.z));
    grid->Allocate(static_cast<vtkIdType>(hexes.size()));
    for (const auto& hex : hexes) {
        // gmsh and VTK share the 8-node hexahedron's node order.
        const vtkIdType ids[8] = {hex[0], hex[1], hex[2], hex[3], hex[4], hex[5], hex[6], hex[7]};
        grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
    }
    addArrays(grid->GetPointData(), pointData, nodes.size(), "point");
    addArrays(grid->GetCellData(), cellData, hexes.size(), "cell");
    writeAtomically<vtkXMLUnstructuredGridWriter>(file, grid.GetPointer());
}

void writeQuadsVtu(const std::filesystem::path& file, const mesh::NodeCoordinates& nodes, std::span<const mesh::Quad> quads,
                   std::span<const DataArray> cellData)
{
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(makePoints(nodes.x, nodes.y, nodes.z));
    grid->Allocate(static_cast<vtkIdType>(quads.size()));
    for (const auto& q : quads) {
        const vtkIdType ids[4] = {q[0], q[1], q[2], q[3]};
        grid->InsertNextCell(VTK_QUAD, 4, ids);
    }
    addArrays(grid->GetCellData(), cellData, quads.size(), "cell");
    writeAtomically<vtkXMLUnstructuredGridWriter>(file, grid.GetPointer());
}

void writeParticlesVtp(const std::filesystem::path& file, std::span<const double> x, std::span<const double> y,
                       std::span<const double> z, std::span<const DataArray> pointData)
{
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(makePoints(x, y, z));
    vtkNew<vtkCellArray> vertices;
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(x.size()); ++i) vertices->InsertNextCell(1, &i);
    cloud->SetVerts(vertices);
    addArrays(cloud->GetPointData(), pointData, x.size(), "point");
    writeAtomically<vtkXMLPolyDataWriter>(file, cloud.GetPointer());
}

void writeObjectVtp(const std::filesystem::path& file, const ObjectSurface& object)
{
    vtkSmartPointer<vtkPolyDataAlgorithm> source;
    switch (object.shape) {
    case ObjectSurface::Shape::sphere: {
        vtkNew<vtkSphereSource> sphere;
        sphere->SetRadius(object.radius);
        sphere->SetThetaResolution(48);
        sphere->SetPhiResolution(24);
        source = sphere.GetPointer();
        break;
    }
    case ObjectSurface::Shape::cylinder: {
        vtkNew<vtkCylinderSource> cylinder;   // along its own y: turned onto the object's z below
        cylinder->SetRadius(object.radius);
        cylinder->SetHeight(object.length);
        cylinder->SetResolution(48);
        source = cylinder.GetPointer();
        break;
    }
    case ObjectSurface::Shape::box: {
        vtkNew<vtkCubeSource> box;
        box->SetXLength(object.size[0]);
        box->SetYLength(object.size[1]);
        box->SetZLength(object.size[2]);
        source = box.GetPointer();
        break;
    }
    }
    // World = centre + R (object frame); VTK's transform is post-multiplied in the order given.
    const double* r = object.rotation;
    const double matrix[16] = {r[0], r[1], r[2], object.centre[0], r[3], r[4], r[5], object.centre[1],
                               r[6], r[7], r[8], object.centre[2], 0,    0,    0,    1};
    vtkNew<vtkTransform> pose;
    pose->SetMatrix(matrix);
    if (object.shape == ObjectSurface::Shape::cylinder) pose->RotateX(90);   // VTK's y axis onto the object's z
    vtkNew<vtkTransformPolyDataFilter> placed;
    placed->SetInputConnection(source->GetOutputPort());
    placed->SetTransform(pose);
    placed->Update();
    writeAtomically<vtkXMLPolyDataWriter>(file, placed->GetOutput());
}

void writePvd(const std::filesystem::path& file, std::span<const SeriesEntry> entries)
{
    std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    for (const auto& e : entries)
    {
        char time[32];   // 12 significant digits: std::to_string's 6 decimals would turn 1e-7 s into 0
        std::snprintf(time, sizeof time, "%.12g", e.time);
        text += "    <DataSet timestep=\"" + std::string(time) + "\" part=\"" + std::to_string(e.part) + "\" file=\"" + e.file + "\"/>\n";
    }
    text += "  </Collection>\n</VTKFile>\n";
    const auto temporary = temporaryFor(file);
    {
        std::ofstream out(temporary);
        out << text;
        if (!out.flush()) throw std::runtime_error("cannot write " + file.string());
    }
    core::syncFile(temporary);
    std::filesystem::rename(temporary, file);
    core::syncDirectory(file.parent_path());
}

} // namespace softgrain::io
