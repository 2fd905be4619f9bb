#!/usr/bin/env python3
"""caseToVTK read back with VTK's own XML readers (python3-vtk9, Debian's /usr/bin/python3).

Makes a case without a solver: gripperMesh meshes it; the reference node positions come from
gripperMesh's VTK/mesh.vtu (same node order as constant/membrane.msh); membrane files hold known
motions: time 0 the reference, time 0.5 a uniform scaling by s = 1.1 (every element's J = s^3,
Green-Lagrange strain (s^2 - 1)/2 I, von Mises 0), time 1 a rigid rotation (J = 1, E = 0).
Particle files at times 0 and 1. Checks: every .pvd lists the expected times and files, each file
reads back with the expected point and cell counts and arrays, and the values above to 1e-12.
Usage: vtk_read_back.py GRIPPER_MESH_EXE CASE_TO_VTK_EXE WORK_DIR
"""
import math, os, shutil, subprocess, sys
import xml.etree.ElementTree as ET

import vtk


def tuples(array):
    # Plain lists (Debian's python3-vtk9 does not pull in numpy).
    return [array.GetTuple(i) for i in range(array.GetNumberOfTuples())]


grid_exe, to_vtk_exe, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.join(work, "system"))
with open(os.path.join(work, "system", "gripperMeshDict"), "w") as f:
    f.write("FoamFile { object gripperMeshDict; }\nL 0.048; elementSize 0.004;\n")
subprocess.run([grid_exe, "-case", work], capture_output=True, text=True, check=True)


def read(path):
    reader = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") else vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    assert data is not None and data.GetNumberOfPoints() > 0, path
    return data


reference = tuples(read(os.path.join(work, "VTK", "mesh.vtu")).GetPoints().GetData())
n_nodes = len(reference)
n_hexes = read(os.path.join(work, "VTK", "mesh.vtu")).GetNumberOfCells()

s = 1.1
angle = math.radians(35.0)
c, si = math.cos(angle), math.sin(angle)
motions = {
    "0": lambda p: p,
    "0.5": lambda p: tuple(s * x for x in p),
    "1": lambda p: (c * p[0] + si * p[2] + 0.01, p[1], -si * p[0] + c * p[2]),
}
for name, motion in motions.items():
    os.makedirs(os.path.join(work, name), exist_ok=True)
    with open(os.path.join(work, name, "membrane"), "w") as f:
        f.write("# softgrain membrane 1\n# columns: x y z[m] vx vy vz[m/s]\n%d\n" % n_nodes)
        for p in reference:
            q = motion(p)
            f.write("%.17g %.17g %.17g 0 0 0\n" % tuple(q))
particles = [(1, 0, 0.002, 4e-5, 0.012, 0.02, -0.02, 0.1, 0, 0, 0, 0, 1), (2, 0, 0.0025, 7e-5, 0.034, 0.02, -0.03, 0, 0, -0.2, 0, 0, 0)]
for name in ("0", "1"):
    with open(os.path.join(work, name, "particles"), "w") as f:
        f.write("# softgrain particles 1\n# columns: chamber material radius[m] mass[kg] x y z[m] vx vy vz[m/s] wx wy wz[rad/s]\n%d\n" % len(particles))
        for row in particles:
            f.write(" ".join(repr(v) for v in row) + "\n")

subprocess.run([to_vtk_exe, "-case", work], capture_output=True, text=True, check=True)
vtk_dir = os.path.join(work, "VTK")


def series(name):
    root = ET.parse(os.path.join(vtk_dir, name)).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


membrane = series("membrane.pvd")
assert [t for t, _ in membrane] == [0.0, 0.5, 1.0], membrane
assert [t for t, _ in series("endBoard.pvd")] == [0.0, 0.5, 1.0]
assert [t for t, _ in series("particles.pvd")] == [0.0, 1.0]

worst = 0.0
for (time, file), name in zip(membrane, ("0", "0.5", "1")):
    grid = read(os.path.join(vtk_dir, file))
    assert grid.GetNumberOfPoints() == n_nodes and grid.GetNumberOfCells() == n_hexes, file
    assert all(grid.GetCellType(i) == vtk.VTK_HEXAHEDRON for i in range(grid.GetNumberOfCells()))
    points = tuples(grid.GetPoints().GetData())
    u = tuples(grid.GetPointData().GetArray("displacement"))
    assert grid.GetPointData().GetArray("velocity").GetNumberOfComponents() == 3
    worst = max(worst, max(abs(p[k] - r[k] - d[k]) for p, r, d in zip(points, reference, u) for k in range(3)))
    J = tuples(grid.GetCellData().GetArray("volumeRatio"))
    E = tuples(grid.GetCellData().GetArray("greenLagrangeStrain"))
    vm = tuples(grid.GetCellData().GetArray("vonMisesStrain"))
    assert len(E) == n_hexes and len(E[0]) == 9, (len(E), len(E[0]))
    expected_J = s ** 3 if name == "0.5" else 1.0
    expected_E = (s * s - 1) / 2 if name == "0.5" else 0.0
    worst = max(worst, max(abs(j[0] - expected_J) for j in J), max(abs(v[0]) for v in vm),
                max(abs(e[k] - (expected_E if k in (0, 4, 8) else 0.0)) for e in E for k in range(9)))

for time, file in series("endBoard.pvd"):
    board = read(os.path.join(vtk_dir, file))
    assert board.GetNumberOfCells() > 0 and all(board.GetCellType(i) == vtk.VTK_QUAD for i in range(board.GetNumberOfCells()))

for time, file in series("particles.pvd"):
    poly = read(os.path.join(vtk_dir, file))
    assert poly.GetNumberOfPoints() == len(particles), file
    pd = poly.GetPointData()
    for array, components in (("radius", 1), ("velocity", 3), ("angularVelocity", 3), ("mass", 1), ("chamber", 1), ("material", 1)):
        assert pd.GetArray(array) is not None and pd.GetArray(array).GetNumberOfComponents() == components, array
    assert [t[0] for t in tuples(pd.GetArray("chamber"))] == [1, 2]
    assert max(abs(t[0] - r) for t, r in zip(tuples(pd.GetArray("radius")), (0.002, 0.0025))) < 1e-15
    assert abs(tuples(pd.GetArray("velocity"))[1][2] + 0.2) < 1e-15

assert worst < 1e-12, worst
print(f"caseToVTK read back: {n_nodes} points, {n_hexes} hexahedra per membrane file, 3 membrane, 3 end board, "
      f"2 particle files, times as listed; worst deviation from the exact J, E, von Mises, displacement: {worst:.2e}")
