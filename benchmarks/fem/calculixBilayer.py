#!/usr/bin/env python3
"""CalculiX reference for the bilayer strip of tests/fem/BilayerTest.cpp (same geometry and mesh).

  calculixBilayer.py write <dir> [mismatch] [element]   writes <dir>/bilayer.inp
  calculixBilayer.py curvature <dir>                    reads <dir>/bilayer.dat, prints the curvature

Strip 0.2 x 0.01 x 0.01 m, 40 x 4 x 1 hexahedra (boxMesh numbering), two equal layers in y; the
lower one expands by `mismatch` (default 0.002): linear elastic E = 2 mu (1 + nu), mu = 48.1 kPa,
nu = 0.3, thermal expansion alpha = mismatch in the lower layer, 0 in the upper, uniform
temperature rise of 1. Static step with NLGEOM. Symmetry plane x = 0 as in the test. Curvature:
least-squares slope of the centreline angle over the middle 60% (as centrelineCurvature() in the
test). Timoshenko: kappa = 3 mismatch / (2 h) = 0.3 /m at the default.
"""
import math
import sys

L, H, B = 0.2, 0.01, 0.01
NX, NY, NZ = 40, 4, 1
MU, NU = 4.81e4, 0.3


def node(i, j, k):
    return i + (NX + 1) * (j + (NY + 1) * k) + 1


def write(directory, mismatch, element):
    lines = ["*HEADING", "softgrain bilayer strip (tests/fem/BilayerTest.cpp)", "*NODE"]
    for k in range(NZ + 1):
        for j in range(NY + 1):
            for i in range(NX + 1):
                lines.append(f"{node(i, j, k)}, {L * i / NX:.12g}, {H * j / NY:.12g}, {B * k / NZ:.12g}")
    lower, upper = [], []
    e = 0
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                e += 1
                n = [node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                     node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)]
                (lower if j < NY // 2 else upper).append((e, n))
    for name, elements in (("LOWER", lower), ("UPPER", upper)):
        lines.append(f"*ELEMENT, TYPE={element}, ELSET={name}")
        lines += [f"{e}, " + ", ".join(map(str, n)) for e, n in elements]
    young = 2 * MU * (1 + NU)
    for name, alpha in (("LOWER", mismatch), ("UPPER", 0.0)):
        lines += [f"*MATERIAL, NAME=M{name}", "*ELASTIC", f"{young:.12g}, {NU}", "*EXPANSION, ZERO=0", f"{alpha:.12g}",
                  f"*SOLID SECTION, ELSET={name}, MATERIAL=M{name}"]
    xmin = [node(0, j, k) for k in range(NZ + 1) for j in range(NY + 1)]
    mid = [node(0, NY // 2, k) for k in range(NZ + 1)]
    back = [node(0, j, 0) for j in range(NY + 1)]
    centre = [node(i, NY // 2, k) for k in range(NZ + 1) for i in range(NX + 1)]
    everything = [node(i, j, k) for k in range(NZ + 1) for j in range(NY + 1) for i in range(NX + 1)]
    for name, nodes in (("XMIN", xmin), ("MID", mid), ("BACK", back), ("CENTRE", centre), ("NALL", everything)):
        lines.append(f"*NSET, NSET={name}")
        lines += [", ".join(map(str, nodes[i:i + 8])) for i in range(0, len(nodes), 8)]
    lines += ["*BOUNDARY", "XMIN, 1, 1", "MID, 2, 2", "BACK, 3, 3",
              "*INITIAL CONDITIONS, TYPE=TEMPERATURE", "NALL, 0.",
              "*STEP, NLGEOM", "*STATIC", "0.1, 1.0", "*TEMPERATURE", "NALL, 1.",
              "*NODE PRINT, NSET=CENTRE", "U", "*END STEP"]
    with open(f"{directory}/bilayer.inp", "w") as f:
        f.write("\n".join(lines) + "\n")


def curvature(directory):
    displacement = {}
    with open(f"{directory}/bilayer.dat") as f:
        for line in f:
            parts = line.split()
            if len(parts) == 4:
                try:
                    displacement[int(parts[0])] = tuple(float(p) for p in parts[1:])   # last increment wins
                except ValueError:
                    pass

    def point(i):
        xs, ys = [], []
        for k in range(NZ + 1):
            n = node(i, NY // 2, k)
            u = displacement[n]
            xs.append(L * i / NX + u[0])
            ys.append(H / 2 + u[1])
        return sum(xs) / len(xs), sum(ys) / len(ys)

    s, angle, arc = [], [], 0.0
    for i in range(NX):
        (x0, y0), (x1, y1) = point(i), point(i + 1)
        length = math.hypot(x1 - x0, y1 - y0)
        if NX // 5 <= i < NX - NX // 5:
            s.append(arc + 0.5 * length)
            angle.append(math.atan2(y1 - y0, x1 - x0))
        arc += length
    sm, am = sum(s) / len(s), sum(angle) / len(angle)
    return sum((a - sm) * (b - am) for a, b in zip(s, angle)) / sum((a - sm) ** 2 for a in s)


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(sys.argv[2], float(sys.argv[3]) if len(sys.argv) > 3 else 0.002, sys.argv[4] if len(sys.argv) > 4 else "C3D8I")
    else:
        print(f"{curvature(sys.argv[2]):.6g}")
