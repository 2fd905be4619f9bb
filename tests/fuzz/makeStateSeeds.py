#!/usr/bin/env python3
"""Writes the seed corpus of fuzzParticles (tests/fuzz/corpus/particles/): small but complete
files of the four kinds it feeds, laid out as io/StateFiles.cpp, coupling/DemStateFile.cpp and
coupling/FemStateFile.cpp write them (little-endian doubles and 64-bit lengths, as on x86-64).
Small on purpose: libFuzzer mutates short inputs far faster. Usage: makeStateSeeds.py OUTDIR"""
import struct
import sys
from pathlib import Path


def doubles(*values):
    return struct.pack(f"<{len(values)}d", *values)


def length(n):
    return struct.pack("<Q", n)


def array(values):
    return length(len(values)) + doubles(*values)


def particles_text():
    rows = ["1 0 0.002 3.9e-05 0.008 0.012 -0.034 0 0 0 0 0 0",
            "2 2 0.0015 1.6e-05 -0.008 0.012 -0.014 0.1 -0.2 0 0 0 5"]
    return ("# softgrain particles 1\n# columns: chamber material radius[m] mass[kg] x y z[m] vx vy vz[m/s] wx wy wz[rad/s]\n"
            f"{len(rows)}\n" + "\n".join(rows) + "\n").encode()


def membrane_text():
    return (b"# softgrain membrane 1\n# columns: x y z[m] vx vy vz[m/s]\n2\n"
            b"0 0 0 0 0 0\n0.01 0.002 -0.03 1e-05 0 -2.5e-06\n")


def dem_state():
    out = b"softgrain dem.state 1\n" + doubles(0.125)                     # time
    n = 2
    per_particle = [[0.008, -0.008], [0.012, 0.012], [-0.034, -0.031],    # x y z
                    [0, 0.1], [0, -0.2], [0, 0], [0, 0], [0, 0], [0, 5],  # v, w
                    [0, 1e-3], [0, 0], [-3.9e-4, 0], [0, 0], [0, 0], [0, 0],  # f, t
                    [0.002, 0.0015], [3.9e-5, 1.6e-5], [6.2e-11, 1.4e-11]]  # radius mass inertia
    for values in per_particle:
        out += array(values)
    out += array([0, 2]) + array([1, 2])                                   # material, chamber
    out += length(1) + doubles(0, 1, 1e-6, 0, -2e-6)                       # one pair spring
    out += length(1) + length(n) + doubles(0, 0, 0) + doubles(1e-7, 0, 0)  # one plane
    out += length(n) + doubles(1, 0)                                       # plane touching bits
    out += length(1) + length(n)                                           # one wall, n particles
    out += length(1) + doubles(0, 3, 3, 0.2, 0.3, 0.5,                     # face 3, triangle 3
                               0.008, 0.012, -0.0345, 0, 0, 1, 1.5e-5,     # point normal overlap
                               1e-8, 0, 0, 0, 0, 0.02)                     # shear force
    out += length(0)                                                       # second particle: none
    return out


def fem_state(version=3):
    out = f"softgrain fem.state {version}\n".encode() + doubles(0.125, 1e-5) + length(12500)   # time step stepCount
    nodes = 2
    for _ in range(5):                                                         # five nodal vectors
        for axis in range(3):
            out += array([0.001 * axis, -0.002 * axis][:nodes])
    out += doubles(0.5)                                                        # adaptive damping
    out += length(1) + doubles(0, 0, 0, 1)                                     # one element: q = 1
    out += array([0.01]) + array([0.002])                                      # eigenstrain
    out += length(1) + doubles(0, 0, -0.05) + doubles(1, 0, 0, 0, 1, 0, 0, 0, 1) + doubles(*[0] * 12)
    out += doubles(*[0.1 * k for k in range(8)])                               # energy account
    out += doubles(1e-4, 0)                                                    # kinetic, pending
    if version >= 3:
        out += doubles(1.2e-5, 1.3e-5) + length(0x1234)                        # step calibration, model
    return out


def empty_dem_state():
    """No particles at all (the pneumatic tutorial's empty chambers): every array empty. Found by
    fuzzParticles: the reader handed memcpy an empty array's null data()."""
    return b"softgrain dem.state 1\n" + doubles(0.125) + length(0) * (18 + 2) + length(0) * 4


def main():
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    for name, data in [("particles", particles_text()), ("membrane", membrane_text()),
                       ("dem.state", dem_state()), ("fem.state", fem_state()),
                       ("fem-version2.state", fem_state(version=2)),
                       ("regression-empty-dem.state", empty_dem_state())]:
        (out / name).write_bytes(data)


if __name__ == "__main__":
    main()
