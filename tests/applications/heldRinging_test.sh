#!/bin/bash
# demFemSolver's warning that the membrane's motion does not die out under the held load, on the
# shortened vacuum finger (48 mm, 4 mm elements, -8 kPa over 50 ms, then held for 0.25 s) with
# selective mass scaling x7: at subCycles auto (65 DEM sub-steps per FEM step, 58 once the membrane's step falls) the membrane sucked
# onto the jammed bed is fed a mode through the long coupling interval, its kinetic energy stays
# (2.7e-6 J over the hold's first window, 3.5e-6 J over its last) and the run ends NOT in
# equilibrium with the warning; at 32 sub-steps the same finger comes to rest (the kinetic energy
# falls to 4e-10 J) and the warning is not given (docs/stabilityMap.md, "Selective mass scaling
# on the other drives").
project="$1" work="$2"
. "$(dirname "$0")/defaultCaseCopy.sh" vacuum vacuum/singleChamber
setEntry system/gripperMeshDict L 0.048
setEntry system/gripperMeshDict elementSize 0.004
setEntry system/packParticlesDict settling/maxTime 0.05
setEntry constant/actuationProperties actuationTime 0.05
setEntry system/controlDict quasiStatic/selectiveMassScaling 7
setEntry system/controlDict endTime 0.05
setEntry system/controlDict writeInterval 0.05
setEntry system/controlDict equilibrium/hold yes
setEntry system/controlDict equilibrium/maxHoldTime 0.25
gripperMesh > log.gripperMesh 2>&1 || { tail -20 log.gripperMesh; fail "gripperMesh failed"; }
packParticles > log.packParticles 2>&1 || { tail -20 log.packParticles; fail "packParticles failed"; }

# 1. The long coupling interval: not at rest, and the warning says why.
setEntry system/controlDict timeStep/subCycles auto
demFemSolver > log.auto 2>&1 || { tail -20 log.auto; fail "demFemSolver (subCycles auto) failed"; }
grep -q "NOT in equilibrium" log.auto || { grep "^Equilibrium" log.auto; fail "subCycles auto: the run is reported in equilibrium"; }
grep -q "^Warning: the membrane's motion does not die out under the held load" log.auto ||
    { grep "^Membrane kinetic energy" log.auto; fail "subCycles auto: no warning that the membrane's motion does not die out"; }

# 2. A shorter interval on the same bed: at rest, no such warning.
setEntry system/controlDict timeStep/subCycles 32
demFemSolver -overwrite > log.32 2>&1 || { tail -20 log.32; fail "demFemSolver (subCycles 32) failed"; }
grep -q "^Equilibrium at .*: in equilibrium" log.32 || { grep "^Equilibrium" log.32; fail "subCycles 32: the run does not come to rest"; }
! grep -q "does not die out" log.32 || fail "subCycles 32: the warning is given although the run came to rest"
echo "ok: auto: $(grep '^Membrane kinetic energy' log.auto)"
echo "ok: 32:   $(grep '^Membrane kinetic energy' log.32)"
