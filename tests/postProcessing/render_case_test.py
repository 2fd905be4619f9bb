"""renderCase on a scene of known sizes: a membrane block 20 mm wide (x) and two particles of
radius 3 mm (chamber 1) and 2 mm (chamber 2) in front of its mid-plane cut, at two write times.

Checks, from the pictures alone (the block's own width on screen is the ruler, so the test does
not repeat the camera's arithmetic):
- each particle is drawn in its chamber's colour at its true size: the disk's width over the
  block's width is 2 r / 20 mm within 5 % (measured: 2 to 4 % narrow, the shaded rim's darkest
  pixel or two not counted as the chamber's colour);
- the particle that moved between the two times moved on screen by the distance it moved;
- the grasped object (a sphere of radius 4 mm, VTK/object.pvd) is drawn in green at its true
  size (within 5 %; measured 2.4 % narrow, its shaded rim again), and where it is at each time
  (it moves 3 mm in x);
- firstAndLast.png is the two side views side by side; animation.gif has one frame per time;
- no display is needed (the program runs itself under xvfb-run), and every file is complete
  (no temporary left).

Usage: render_case_test.py RENDERCASE WORKDIR
"""
import os
import subprocess
import sys
from pathlib import Path

import vtk
from PIL import Image



def write_case(case: Path) -> None:
    vtk_dir = case / "VTK"
    vtk_dir.mkdir(parents=True)
    # The membrane: one block 20 x 10 x 40 mm of 4 x 2 x 8 hexahedra (x 0..20, y 0..10, z -40..0).
    nx, ny, nz = 4, 2, 8
    points = vtk.vtkPoints()
    for k in range(nz + 1):
        for j in range(ny + 1):
            for i in range(nx + 1):
                points.InsertNextPoint(0.020 * i / nx, 0.010 * j / ny, -0.040 + 0.040 * k / nz)
    grid = vtk.vtkUnstructuredGrid()
    grid.SetPoints(points)
    node = lambda i, j, k: (k * (ny + 1) + j) * (nx + 1) + i
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                ids = [node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                       node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)]
                grid.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, ids)
    for t in ("0", "0.1"):
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetFileName(str(vtk_dir / f"membrane_{t}.vtu"))
        writer.SetInputData(grid)
        writer.Write()
        # Particles in front of the cut (y = 5 mm), well inside the block's outline; the
        # chamber 2 particle moves 6 mm in x between the two times.
        dx = 0.006 if t == "0.1" else 0.0
        particles = vtk.vtkPolyData()
        p = vtk.vtkPoints()
        p.InsertNextPoint(0.006, 0.002, -0.012)
        p.InsertNextPoint(0.008 + dx, 0.002, -0.030)
        particles.SetPoints(p)
        for name, values in (("radius", (0.003, 0.002)), ("chamber", (1, 2))):
            array = vtk.vtkDoubleArray()
            array.SetName(name)
            for v in values:
                array.InsertNextValue(v)
            particles.GetPointData().AddArray(array)
        writer = vtk.vtkXMLPolyDataWriter()
        writer.SetFileName(str(vtk_dir / f"particles_{t}.vtp"))
        writer.SetInputData(particles)
        writer.Write()
        # The object: a 4 mm sphere in front of the cut, clear of the particles on screen.
        ball = vtk.vtkSphereSource()
        ball.SetRadius(0.004)
        ball.SetCenter(0.014 + (0.003 if t == "0.1" else 0.0), 0.0, -0.020)
        ball.SetThetaResolution(48)
        ball.SetPhiResolution(24)
        ball.Update()
        writer = vtk.vtkXMLPolyDataWriter()
        writer.SetFileName(str(vtk_dir / f"object_{t}.vtp"))
        writer.SetInputData(ball.GetOutput())
        writer.Write()
    for part, ext in (("membrane", "vtu"), ("particles", "vtp"), ("object", "vtp")):
        rows = "".join(f'    <DataSet timestep="{t}" part="0" file="{part}_{t}.{ext}"/>\n' for t in ("0", "0.1"))
        (vtk_dir / f"{part}.pvd").write_text(f'<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n{rows}  </Collection>\n</VTKFile>\n')


def extent(image: Image.Image, match, first_row: int) -> tuple[int, int] | None:
    """Leftmost and rightmost column of the pixels that match, below the label's rows."""
    pixels = image.load()
    columns = [x for x in range(image.width) for y in range(first_row, image.height) if match(pixels[x, y])]
    return (min(columns), max(columns)) if columns else None


# renderCase's chamber colours by hue, whatever the shading (a sphere darkens towards its rim).
def orange(colour) -> bool:
    r, g, b = colour[:3]
    return r - b > 25 and r >= g


def blue(colour) -> bool:
    r, g, b = colour[:3]
    return b - r > 25 and b >= g


def green(colour) -> bool:
    r, g, b = colour[:3]
    return g - r > 12 and g - b > 12


def grey(colour) -> bool:
    r, g, b = colour[:3]
    return max(r, g, b) - min(r, g, b) < 12 and 60 < r < 245


def main(render_case: str, work: str) -> int:
    case = Path(work)
    if case.exists():
        subprocess.run(["rm", "-rf", str(case)], check=True)
    write_case(case)
    environment = {k: v for k, v in os.environ.items() if k != "DISPLAY"}   # headless, as on CI
    result = subprocess.run([render_case, "-case", str(case), "-size", "400x600"], capture_output=True, text=True, env=environment)
    print(result.stdout, result.stderr)
    failures = []
    if result.returncode != 0:
        print(f"FAILED: renderCase exit status {result.returncode}")
        return 1
    out = case / "postProcessing" / "renderCase" / "0"
    side = [Image.open(out / f"side_{t}.png").convert("RGB") for t in ("0", "0.1")]
    rows = 60   # the label's two lines at the top left out (its anti-aliased edges are grey)
    block = extent(side[0], grey, rows)
    disks = [extent(side[0], orange, rows), extent(side[0], blue, rows)]
    moved = extent(side[1], blue, rows)
    objects = [extent(image, green, rows) for image in side]
    if not block or None in disks or not moved or None in objects:
        print(f"FAILED: block {block}, chamber 1 disk {disks[0]}, chamber 2 disk {disks[1]} (t = 0), {moved} (t = 0.1), object {objects}")
        return 1
    block_width = block[1] - block[0] + 1
    pixels_per_metre = block_width / 0.020
    for (lo, hi), radius, name in ((disks[0], 0.003, "chamber 1"), (disks[1], 0.002, "chamber 2")):
        width = hi - lo + 1
        expected = 2 * radius * pixels_per_metre
        print(f"{name}: disk {width} px wide, {expected:.1f} px expected (block {block_width} px for 20 mm)")
        if abs(width - expected) > 0.05 * expected:
            failures.append(f"{name}'s disk is {width} px wide, its true size is {expected:.1f} px")
    width = objects[0][1] - objects[0][0] + 1
    print(f"object: disk {width} px wide, {0.008 * pixels_per_metre:.1f} px expected")
    if abs(width - 0.008 * pixels_per_metre) > 0.05 * 0.008 * pixels_per_metre:
        failures.append(f"the object's disk is {width} px wide, its true size is {0.008 * pixels_per_metre:.1f} px")
    object_shift = ((objects[1][0] + objects[1][1]) - (objects[0][0] + objects[0][1])) / 2
    print(f"object moved {object_shift:.1f} px on screen, {0.003 * pixels_per_metre:.1f} px expected")
    if abs(object_shift - 0.003 * pixels_per_metre) > 2.0:
        failures.append(f"the object moved {object_shift:.1f} px, not {0.003 * pixels_per_metre:.1f} px")
    shift = ((moved[0] + moved[1]) - (disks[1][0] + disks[1][1])) / 2
    print(f"chamber 2 particle moved {shift:.1f} px on screen, {0.006 * pixels_per_metre:.1f} px expected")
    if abs(shift - 0.006 * pixels_per_metre) > 2.0:
        failures.append(f"the moving particle moved {shift:.1f} px, not {0.006 * pixels_per_metre:.1f} px")
    both = Image.open(out / "firstAndLast.png")
    if both.size != (800, 600):
        failures.append(f"firstAndLast.png is {both.size}, expected two 400x600 views side by side")
    gif = Image.open(out / "animation.gif")
    if getattr(gif, "n_frames", 1) != 2:
        failures.append(f"animation.gif has {getattr(gif, 'n_frames', 1)} frames, expected 2")
    leftovers = [p.name for p in out.iterdir() if p.name.startswith(".")]
    if leftovers:
        failures.append(f"temporary files left: {leftovers}")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
