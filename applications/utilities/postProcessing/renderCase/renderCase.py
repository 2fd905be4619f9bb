#!/usr/bin/python3
"""renderCase: pictures of the finger in 3D, headless, from a case's VTK files.

Description
    Reads VTK/membrane.pvd, VTK/particles.pvd, VTK/endBoard.pvd and, for a grasp, VTK/object.pvd
    (caseToVTK writes them) and renders, for every write time, the deformed membrane cut at its
    mid-plane (the half nearer the camera removed, so the particles inside show), the particles
    as spheres of their own radius coloured by chamber, the end boards, and the grasped object
    whole (green, not cut: it sits between the fingers): a side view along y (the plane the
    finger bends in) and a three-quarter view. Also the first and last side views side by side and an
    animation of the run (GIF). Renders offscreen: without a display it runs itself under
    xvfb-run (Debian's xvfb). Writes postProcessing/renderCase/0/ (each file atomically).

Usage
    renderCase [-case DIR] [-size WxH] [-times "T1 T2 ..."]
"""
import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree

CHAMBER_COLOURS = {1: (0.85, 0.33, 0.10), 2: (0.00, 0.45, 0.74)}   # chamber 1 orange, chamber 2 blue
OTHER_COLOUR = (0.5, 0.5, 0.5)
MEMBRANE_COLOUR = (0.80, 0.80, 0.78)
BOARD_COLOUR = (0.25, 0.25, 0.25)
OBJECT_COLOUR = (0.30, 0.65, 0.30)


def fail(message: str) -> None:
    print(f"\n--> renderCase: FATAL INPUT ERROR\n    {message}\n", file=sys.stderr)
    sys.exit(1)


def read_collection(pvd: Path) -> list[tuple[float, Path]]:
    """The (time, file) entries of a ParaView collection, in time order."""
    try:
        root = ElementTree.parse(pvd).getroot()
    except (OSError, ElementTree.ParseError) as error:
        fail(f"{pvd}: cannot read the collection ({error}): run caseToVTK first")
    entries = [(float(d.get("timestep")), pvd.parent / d.get("file")) for d in root.iter("DataSet")]
    if not entries:
        fail(f"{pvd}: no DataSet entries: run caseToVTK first")
    return sorted(entries)


def with_display(argv: list[str]) -> None:
    """Runs this program again under xvfb-run when there is no display to render into."""
    if os.environ.get("DISPLAY") or os.environ.get("SOFTGRAIN_RENDER_UNDER_XVFB"):
        return
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        fail("no display (DISPLAY is unset) and no xvfb-run to make one: install Debian's xvfb "
             "(./Allrun installs it) or run with a display")
    os.environ["SOFTGRAIN_RENDER_UNDER_XVFB"] = "1"
    os.execv(xvfb, [xvfb, "-a", "-s", "-screen 0 1920x1080x24", sys.executable, os.path.abspath(__file__)] + argv)


class Scene:
    """One render window with the membrane, particles and board of one write time."""

    def __init__(self, vtk, size: tuple[int, int]):
        self.vtk = vtk
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*size)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(1, 1, 1)
        self.window.AddRenderer(self.renderer)

    def clear(self) -> None:
        self.renderer.RemoveAllViewProps()

    def read(self, path: Path):
        reader = self.vtk.vtkXMLUnstructuredGridReader() if path.suffix == ".vtu" else self.vtk.vtkXMLPolyDataReader()
        reader.SetFileName(str(path))
        reader.Update()
        return reader.GetOutput()

    def add_membrane(self, grid, cut_y: float) -> None:
        vtk = self.vtk
        # Keep the half beyond the mid-plane (y > cut_y), seen from the camera at y < cut_y.
        plane = vtk.vtkPlane()
        plane.SetOrigin(0, cut_y, 0)
        plane.SetNormal(0, 1, 0)
        clip = vtk.vtkClipDataSet()
        clip.SetInputData(grid)
        clip.SetClipFunction(plane)
        surface = vtk.vtkDataSetSurfaceFilter()
        surface.SetInputConnection(clip.GetOutputPort())
        prop = self.add_surface(surface, MEMBRANE_COLOUR)
        prop.EdgeVisibilityOn()
        prop.SetEdgeColor(0.6, 0.6, 0.58)
        prop.SetLineWidth(0.5)

    def add_surface(self, surface, colour):
        """An actor of one colour for a surface filter's output; returns its property."""
        mapper = self.vtk.vtkDataSetMapper()
        mapper.SetInputConnection(surface.GetOutputPort())
        mapper.ScalarVisibilityOff()
        actor = self.vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*colour)
        self.renderer.AddActor(actor)
        return actor.GetProperty()

    def add_particles(self, particles) -> None:
        vtk = self.vtk
        count = particles.GetNumberOfPoints()
        if count == 0:
            return
        radius = particles.GetPointData().GetArray("radius")
        chamber = particles.GetPointData().GetArray("chamber")
        if radius is None:
            fail("the particles file has no 'radius' point array: write it again with caseToVTK")
        # Glyphs scaled by the radius itself (a unit-diameter sphere scaled by the diameter).
        diameter = vtk.vtkDoubleArray()
        diameter.SetName("diameter")
        colours = vtk.vtkUnsignedCharArray()
        colours.SetName("colour")
        colours.SetNumberOfComponents(3)
        for i in range(count):
            diameter.InsertNextValue(2.0 * radius.GetValue(i))
            c = CHAMBER_COLOURS.get(int(chamber.GetValue(i)) if chamber else 0, OTHER_COLOUR)
            colours.InsertNextTuple3(*(255 * v for v in c))
        points = vtk.vtkPolyData()
        points.SetPoints(particles.GetPoints())
        points.GetPointData().AddArray(diameter)
        points.GetPointData().AddArray(colours)
        points.GetPointData().SetActiveScalars("diameter")
        sphere = vtk.vtkSphereSource()
        sphere.SetRadius(0.5)
        sphere.SetThetaResolution(24)   # the polygon's silhouette within 1 % of the sphere's
        sphere.SetPhiResolution(16)
        glyph = vtk.vtkGlyph3D()
        glyph.SetInputData(points)
        glyph.SetSourceConnection(sphere.GetOutputPort())
        glyph.SetScaleModeToScaleByScalar()
        glyph.SetScaleFactor(1.0)
        glyph.SetColorModeToColorByScalar()
        glyph.SetInputArrayToProcess(0, 0, 0, 0, "diameter")   # scale
        glyph.SetInputArrayToProcess(3, 0, 0, 0, "colour")     # colour
        glyph.OrientOff()
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputConnection(glyph.GetOutputPort())
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray("colour")
        mapper.SetColorModeToDirectScalars()
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        self.renderer.AddActor(actor)

    def add_board(self, board, thickness: float, membrane_centre) -> None:
        """The end board: the tip face (caseToVTK's endBoard) extruded by the board's thickness
        along its normal, away from the membrane."""
        vtk = self.vtk
        surface = vtk.vtkDataSetSurfaceFilter()
        surface.SetInputData(board)
        surface.Update()
        if thickness > 0 and surface.GetOutput().GetNumberOfCells() > 0:
            normals = vtk.vtkPolyDataNormals()
            normals.SetInputConnection(surface.GetOutputPort())
            normals.ComputeCellNormalsOn()
            normals.ComputePointNormalsOff()
            normals.Update()
            cell_normals = normals.GetOutput().GetCellData().GetNormals()
            n = [sum(cell_normals.GetTuple3(i)[k] for i in range(cell_normals.GetNumberOfTuples())) for k in range(3)]
            length = sum(v * v for v in n) ** 0.5
            bounds = surface.GetOutput().GetBounds()
            centre = [(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)]
            if length > 0:
                n = [v / length for v in n]
                if sum((centre[k] - membrane_centre[k]) * n[k] for k in range(3)) < 0:
                    n = [-v for v in n]
                extrude = vtk.vtkLinearExtrusionFilter()
                extrude.SetInputConnection(surface.GetOutputPort())
                extrude.SetExtrusionTypeToVectorExtrusion()
                extrude.SetVector(*(thickness * v for v in n))
                extrude.CappingOn()
                self.add_surface(extrude, BOARD_COLOUR)
                return
        self.add_surface(surface, BOARD_COLOUR)

    def add_object(self, surface_data) -> None:
        surface = self.vtk.vtkDataSetSurfaceFilter()
        surface.SetInputData(surface_data)
        self.add_surface(surface, OBJECT_COLOUR)

    def add_label(self, text: str) -> None:
        label = self.vtk.vtkTextActor()
        label.SetInput(text)
        label.GetTextProperty().SetColor(0, 0, 0)
        label.GetTextProperty().SetFontSize(18)
        label.SetPosition(10, self.window.GetSize()[1] - 26 * (1 + text.count("\n")))   # at the top, clear of the finger's free end
        self.renderer.AddViewProp(label)

    def camera(self, view: str, bounds: tuple[float, ...]) -> None:
        """side: along +y onto the x-z plane, z up; threeQuarter: from the front left, above.
        Parallel projection with one scale for the whole run (bounds of every time), so that
        the frames compare and a particle's size on screen is its true size."""
        cx, cy, cz = (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2
        span = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
        cam = self.renderer.GetActiveCamera()
        cam.SetFocalPoint(cx, cy, cz)
        cam.SetViewUp(0, 0, 1)
        cam.SetPosition(cx, cy - 4 * span, cz)
        if view == "threeQuarter":
            cam.Azimuth(-35)
            cam.Elevation(20)
        cam.ParallelProjectionOn()
        width, height = self.window.GetSize()
        extent_z = bounds[5] - bounds[4]
        extent_x = bounds[1] - bounds[0]
        cam.SetParallelScale(0.55 * max(extent_z, extent_x * height / width) * (1.15 if view == "threeQuarter" else 1.0))
        self.renderer.ResetCameraClippingRange()

    def write_png(self, path: Path) -> None:
        vtk = self.vtk
        self.window.Render()
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.Update()
        writer = vtk.vtkPNGWriter()
        temporary = path.with_name("." + path.name + ".tmp")
        writer.SetFileName(str(temporary))
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        os.replace(temporary, path)


def end_board_thickness(case: Path) -> float:
    """constant/materialProperties endBoard/thickness through setDict (0 when there is none: the
    board is then drawn as the tip face alone)."""
    setdict = shutil.which("setDict")
    if not setdict or not (case / "constant" / "materialProperties").exists():
        return 0.0
    result = subprocess.run([setdict, "-case", str(case), "-dict", "constant/materialProperties", "-entry", "endBoard/thickness", "-quiet"],
                            capture_output=True, text=True)
    try:
        return float(result.stdout.strip()) if result.returncode == 0 else 0.0
    except ValueError:
        return 0.0


def union_bounds(boxes) -> tuple[float, ...]:
    lo = [min(b[2 * k] for b in boxes) for k in range(3)]
    hi = [max(b[2 * k + 1] for b in boxes) for k in range(3)]
    return (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])


def side_by_side(first: Path, last: Path, out: Path) -> None:
    from PIL import Image
    a, b = Image.open(first), Image.open(last)
    both = Image.new("RGB", (a.width + b.width, max(a.height, b.height)), "white")
    both.paste(a, (0, 0))
    both.paste(b, (a.width, 0))
    temporary = out.with_name("." + out.name + ".tmp")
    both.save(temporary, format="PNG")
    os.replace(temporary, out)


def animation(frames: list[Path], out: Path) -> None:
    from PIL import Image
    images = [Image.open(f).convert("P", palette=Image.ADAPTIVE) for f in frames]
    temporary = out.with_name("." + out.name + ".tmp")
    images[0].save(temporary, format="GIF", save_all=True, append_images=images[1:], duration=400, loop=0)
    os.replace(temporary, out)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="renderCase", description=__doc__.split("Usage")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-case", default=".", help="the case directory (default: the current one)")
    parser.add_argument("-size", default="800x1000", help="each picture's width x height in pixels (default 800x1000)")
    parser.add_argument("-times", default="", help="only these write times (default: every one)")
    args = parser.parse_args(argv)
    try:
        width, height = (int(v) for v in args.size.lower().split("x"))
        if width < 16 or height < 16:
            raise ValueError
    except ValueError:
        fail(f"command line: option '-size': expected WIDTHxHEIGHT in pixels (at least 16x16), found '{args.size}'")
    case = Path(args.case)
    vtk_dir = case / "VTK"
    if not (vtk_dir / "membrane.pvd").exists():
        fail(f"{vtk_dir / 'membrane.pvd'}: not found: run caseToVTK first")
    with_display(argv)
    import vtk   # after the display exists: VTK's X window binds to it on first use

    membranes = read_collection(vtk_dir / "membrane.pvd")
    particles = dict(read_collection(vtk_dir / "particles.pvd")) if (vtk_dir / "particles.pvd").exists() else {}
    boards = dict(read_collection(vtk_dir / "endBoard.pvd")) if (vtk_dir / "endBoard.pvd").exists() else {}
    objects = dict(read_collection(vtk_dir / "object.pvd")) if (vtk_dir / "object.pvd").exists() else {}
    if args.times:
        wanted = [float(t) for t in args.times.split()]
        chosen = [(t, f) for t, f in membranes if any(abs(t - w) <= 1e-9 * max(1.0, abs(w)) for w in wanted)]
        missing = [w for w in wanted if not any(abs(t - w) <= 1e-9 * max(1.0, abs(w)) for t, _ in membranes)]
        if missing:
            fail(f"command line: option '-times': no write time {missing[0]:g} in {vtk_dir / 'membrane.pvd'}; "
                 f"available: {' '.join(f'{t:g}' for t, _ in membranes)}")
        membranes = chosen

    board_thickness = end_board_thickness(case)
    out = case / "postProcessing" / "renderCase" / "0"
    out.mkdir(parents=True, exist_ok=True)
    scene = Scene(vtk, (width, height))
    grids = {t: scene.read(f) for t, f in membranes}
    # Every time's membrane, and the board's thickness round it, inside one frame.
    bounds = union_bounds([g.GetBounds() for g in grids.values()])
    bounds = tuple(v + (board_thickness if k % 2 else -board_thickness) for k, v in enumerate(bounds))
    cut_y = (bounds[2] + bounds[3]) / 2
    side_frames = []
    for t, grid in grids.items():
        for view in ("side", "threeQuarter"):
            scene.clear()
            scene.add_membrane(grid, cut_y)
            if t in particles:
                scene.add_particles(scene.read(particles[t]))
            if t in boards:
                b = grid.GetBounds()
                scene.add_board(scene.read(boards[t]), board_thickness, [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2])
            if t in objects:
                scene.add_object(scene.read(objects[t]))
            scene.add_label(f"t = {t:g} s   ({'side, along y' if view == 'side' else 'three-quarter'}; cut at y = {1e3 * cut_y:.1f} mm)\n"
                            f"chamber 1 orange, chamber 2 blue{', object green' if objects else ''}")
            scene.camera(view, bounds)
            path = out / f"{view}_{t:g}.png"
            scene.write_png(path)
            if view == "side":
                side_frames.append(path)
        print(f"Rendered t = {t:g} s: {out / f'side_{t:g}.png'}, {out / f'threeQuarter_{t:g}.png'}")
    side_by_side(side_frames[0], side_frames[-1], out / "firstAndLast.png")
    print(f"Wrote {out / 'firstAndLast.png'} (t = {min(grids):g} s beside t = {max(grids):g} s)")
    animation(side_frames, out / "animation.gif")
    print(f"Wrote {out / 'animation.gif'} ({len(side_frames)} frames)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
