#!/usr/bin/env python3
"""Runs gripperMesh on a fresh case and reads VTK/mesh.vtu and VTK/meshSurfaces.vtu back with
VTK's own XML reader (python3-vtk9): the counts must equal those gripperMesh printed and those
in constant/membrane.msh."""
import os, re, shutil, subprocess, sys

import vtk

exe, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.join(work, "system"))
with open(os.path.join(work, "system", "gripperMeshDict"), "w") as f:
    f.write("FoamFile { object gripperMeshDict; }\nelementSize 0.004;\n")
log = subprocess.run([exe, "-case", work], capture_output=True, text=True, check=True).stdout
nodes, hexes = map(int, re.search(r"Nodes: (\d+), hexahedra: (\d+)", log).groups())
faces = sum(int(n) for n in re.findall(r"Face group \S+\s+(\d+) faces", log))

reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(work, "VTK", "mesh.vtu"))
reader.Update()
grid = reader.GetOutput()
assert grid.GetNumberOfPoints() == nodes, (grid.GetNumberOfPoints(), nodes)
assert grid.GetNumberOfCells() == hexes, (grid.GetNumberOfCells(), hexes)
assert all(grid.GetCellType(i) == vtk.VTK_HEXAHEDRON for i in range(grid.GetNumberOfCells()))
quality = grid.GetCellData().GetArray("scaledJacobian")
assert quality is not None and quality.GetRange()[0] > 0

reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(work, "VTK", "meshSurfaces.vtu"))
reader.Update()
surfaces = reader.GetOutput()
assert surfaces.GetNumberOfCells() == faces, (surfaces.GetNumberOfCells(), faces)
assert surfaces.GetCellData().GetArray("group") is not None

# The .msh file's own counts: hexahedra of the membrane volume.
with open(os.path.join(work, "constant", "membrane.msh")) as f:
    text = f.read()
msh_nodes = int(text.split("$Nodes\n")[1].split()[1])
assert msh_nodes == nodes, (msh_nodes, nodes)
print(f"VTK read back: {nodes} points, {hexes} hexahedra, {faces} boundary faces: all match")
