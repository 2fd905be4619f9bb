#!/usr/bin/env python3
"""Deliberately wrong changes to the physics, each built and run against its test suite, then
reverted: every one must make at least one test fail. Run by hand on a built tree (not by ctest:
each mutation rebuilds a library):

    python3 tests/mutations/checkMutations.py            # all of them
    python3 tests/mutations/checkMutations.py 1 4        # the first and the fourth

Prints, per mutation, the tests that failed. The source is restored after each one, also when a
build fails or the script is interrupted."""
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parents[2]
build = root / 'build'
# (what, file, the right text, the wrong text, the test target, its executable)
mutations = [
 ("Mindlin tangential stiffness halved (8 G* a -> 4 G* a)", 'libraries/dem/ContactKernel.hpp',
  "8.0 * elasticity.effectiveShearModulus * contactRadius", "4.0 * elasticity.effectiveShearModulus * contactRadius", 'dem_tests', 'tests/dem/dem_tests'),
 ("tangential spring not rotated with the contact", 'libraries/dem/ContactKernel.hpp',
  "        rotateIntoTangentPlane(shear, c.normal);\n", "", 'dem_tests', 'tests/dem/dem_tests'),
 ("computeForces advancing the tangential springs, as it once did", 'libraries/dem/ForceSweep.cpp',
  "const double springStep = halfKickAfterwards ? dt : 0.0;", "const double springStep = dt;", 'dem_tests', 'tests/dem/dem_tests'),
 ("follower pressure's area vectors frozen at the reference", 'libraries/fem/ExplicitSolver.cpp',
  "            const Eigen::Vector3d d1 = x[q[2]] - x[q[0]];\n            const Eigen::Vector3d d2 = x[q[3]] - x[q[1]];",
  "            const Eigen::Vector3d d1 = mesh_.nodes[q[2]] - mesh_.nodes[q[0]];\n            const Eigen::Vector3d d2 = mesh_.nodes[q[3]] - mesh_.nodes[q[1]];", 'fem_tests', 'tests/fem/fem_tests'),
 ("eigenstrain applied additively (Fe = F - eps I)", 'libraries/fem/ElementKernels.hpp',
  "    const Eigen::Matrix3d Fe = F / s;", "    const Eigen::Matrix3d Fe = F - eps * Eigen::Matrix3d::Identity();", 'fem_tests', 'tests/fem/fem_tests'),
 ("rigid body rotation updated to first order (R += dt W R)", 'libraries/fem/ExplicitSolverStep.cpp',
  "        s.rotation = rotationFromVector(dt * s.angularVelocity) * s.rotation;",
  "        { const Eigen::Vector3d w = dt * s.angularVelocity; Eigen::Matrix3d W; W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0; s.rotation = (Eigen::Matrix3d::Identity() + W) * s.rotation; }",
  'fem_tests', 'tests/fem/fem_tests'),
]
only = {int(a) for a in sys.argv[1:]}
for k, (what, path, old, new, target, exe) in enumerate(mutations, 1):
    if only and k not in only: continue
    f = root / path
    text = f.read_text()
    assert text.count(old) == 1, (what, path)
    f.write_text(text.replace(old, new))
    try:
        b = subprocess.run(['make', '-C', str(build), target], capture_output=True, text=True)
        if b.returncode != 0:
            print(f"{k}. {what}: BUILD FAILED\n{b.stdout[-2000:]}{b.stderr[-2000:]}"); continue
        exe_path = root / 'platform/bin' / pathlib.Path(exe).name
        if not exe_path.exists(): exe_path = build / exe
        r = subprocess.run([str(exe_path)], capture_output=True, text=True, env={'OMP_NUM_THREADS': '1', 'PATH': '/usr/bin:/bin'})
        failed = sorted({name.rstrip(',') for name in re.findall(r'^\[  FAILED  \] (\S+)', r.stdout, re.M) if '.' in name})
        print(f"{k}. {what} ({path}): {len(failed)} tests fail: {', '.join(failed) if failed else 'NONE'}", flush=True)
    finally:
        f.write_text(text)
subprocess.run(['make', '-C', str(build), 'dem_tests', 'fem_tests'], capture_output=True)
