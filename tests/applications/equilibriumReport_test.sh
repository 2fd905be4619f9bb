#!/bin/bash
# demFemSolver's equilibrium report on the shortened default finger (48 mm, 4 mm elements, the
# actuation ramp 10 ms long): a run stopped at 5 ms, half way up the ramp, ends with
# "NOT in equilibrium" and says that it ended during the ramp. (That a finger at rest is reported
# in equilibrium, and a moving or creeping one is not, is tests/coupling/EquilibriumTest.cpp.)
project="$1" work="$2"
. "$(dirname "$0")/defaultCaseCopy.sh" midRamp
# The tutorial's own test block, then an end time half way up its ramp.
SOFTGRAIN_TEST=1 ./Allrun > /dev/null 2>&1 || true   # meshes, packs, runs the shortened case
[ -f log.packParticles ] || fail "the shortened tutorial did not pack"
setEntry system/controlDict endTime 0.005
setEntry system/controlDict writeInterval 0.005
setEntry system/controlDict equilibrium/hold yes
demFemSolver -overwrite > log.midRamp 2>&1 || { tail -20 log.midRamp; fail "demFemSolver failed"; }
grep -q "^Equilibrium at t = 0.005 s: .*NOT in equilibrium" log.midRamp || { grep "^Equilibrium" log.midRamp; fail "the mid-ramp run is not reported as NOT in equilibrium"; }
grep -q "the run ended during the actuation ramp" log.midRamp || fail "the warning does not say that the run ended during the ramp"
grep -q "^Equilibrium hold off: endTime .* ends the run during the actuation" log.midRamp || fail "the hold asked for is not said to be off"
echo "ok: $(grep '^Equilibrium at' log.midRamp)"
