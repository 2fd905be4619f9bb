#!/usr/bin/env python3
"""Scene set-up and analysis for the DEM settling benchmark (runSettlingBenchmark.sh).

  settlingScene.py lattice OUT.data      the initial jittered lattice (both codes start from it)
  settlingScene.py dumpToData DUMP OUT   last snapshot of a LIGGGHTS dump -> read_data file
  settlingScene.py fraction FILE         solid fraction of the bed's core (data or dump file)
"""
import random
import sys

DIAMETER = 4e-3
BOX = (0.2, 0.2, 0.06)          # m; the bed is about 4 cm deep
SPACING = 1.04 * DIAMETER       # lattice spacing before settling
LAYERS = 9
SEED = 2026


def lattice(path):
    rng = random.Random(SEED)
    per_side = int(BOX[0] / SPACING)
    atoms = []
    for k in range(LAYERS):
        for j in range(per_side):
            for i in range(per_side):
                # A jitter of +-0.015 d breaks the cubic stacking so the bed collapses to a
                # random packing; it keeps every initial gap positive.
                x = (i + 0.5) * SPACING + rng.uniform(-0.015, 0.015) * DIAMETER
                y = (j + 0.5) * SPACING + rng.uniform(-0.015, 0.015) * DIAMETER
                z = (k + 0.5) * SPACING + 0.5e-3
                atoms.append((x, y, z))
    write_data(path, atoms)


def write_data(path, atoms):
    with open(path, "w") as f:
        f.write("settling benchmark bed\n\n%d atoms\n1 atom types\n\n" % len(atoms))
        f.write("0 %g xlo xhi\n0 %g ylo yhi\n0 %g zlo zhi\n\nAtoms\n\n" % BOX)
        for n, (x, y, z) in enumerate(atoms, 1):
            f.write("%d 1 %.6g 1180 %.10g %.10g %.10g\n" % (n, DIAMETER, x, y, z))


def read_positions(path):
    """(x, y, z) of every particle, from a read_data file or the last snapshot of a dump."""
    lines = open(path).read().splitlines()
    if any(l.startswith("ITEM: ATOMS") for l in lines):
        start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
        columns = lines[start].split()[2:]
        ids, ix, iy, iz = (columns.index(c) for c in ("id", "x", "y", "z"))
        rows = sorted((int(r[ids]), float(r[ix]), float(r[iy]), float(r[iz]))
                      for r in (l.split() for l in lines[start + 1:] if l.strip()))
        return [(x, y, z) for _, x, y, z in rows]  # in id order: LIGGGHTS dumps in memory order
    start = next(i for i, l in enumerate(lines) if l.startswith("Atoms"))
    rows = [l.split() for l in lines[start + 1:] if l.strip()]
    return [(float(r[4]), float(r[5]), float(r[6])) for r in rows]


def dump_to_data(dump, out):
    write_data(out, read_positions(dump))


def fraction(path):
    """Solid fraction of the core: 2 d away from the side walls, from 2 d above the floor to 2 d
    below the free surface (mean height of the top 2% of centres plus a radius). Spheres are
    counted whole when their centre is inside, which is unbiased for a region many diameters wide."""
    atoms = read_positions(path)
    heights = sorted(z for _, _, z in atoms)
    top = sum(heights[-len(heights) // 50:]) / (len(heights) // 50) + DIAMETER / 2
    margin = 2 * DIAMETER
    lo = (margin, margin, margin)
    hi = (BOX[0] - margin, BOX[1] - margin, top - margin)
    inside = sum(1 for a in atoms if all(lo[d] <= a[d] < hi[d] for d in range(3)))
    volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])
    sphere = 3.141592653589793 / 6 * DIAMETER ** 3
    return inside * sphere / volume, top


if __name__ == "__main__":
    command = sys.argv[1]
    if command == "lattice":
        lattice(sys.argv[2])
    elif command == "dumpToData":
        dump_to_data(sys.argv[2], sys.argv[3])
    elif command == "fraction":
        phi, top = fraction(sys.argv[2])
        print("%.4f %.4f" % (phi, top))
    else:
        sys.exit(__doc__)
