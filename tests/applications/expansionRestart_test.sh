#!/bin/bash
# demFemSolver -latestTime on the shortened expansion finger (the tutorial's test mode: 48 mm,
# 4 mm elements, chamber 2's particles growing over 10 ms, writes every 4 ms): restarted from its
# first time directory, mid-ramp, the run ends with every file of its last time directory equal,
# byte for byte, to the uninterrupted run's. The growing radii are r0 (1 + eps(t)) with r0 those
# of the bed at time 0; a restart that took the time directory's grown radii for r0 grew them
# again and failed within 50 steps on the energy check. Then bendingStiffness, whose probe case
# restarts the finger from its last time, runs its probe to the end.
project="$1" work="$2"
. "$(dirname "$0")/defaultCaseCopy.sh" expansionRestart expansion/dualChamber
SOFTGRAIN_TEST=1 ./Allrun > log.Allrun 2>&1 || { tail -20 log.Allrun; fail "the shortened expansion tutorial failed"; }
times=$(ls -d 0.[0-9]* | sort -g)
first=$(echo "$times" | head -1) last=$(echo "$times" | tail -1)
[ "$first" != "$last" ] || fail "the shortened run wrote one time directory only ($first)"
mkdir straight
for t in $(echo "$times" | sed 1d); do mv "$t" straight/; done
demFemSolver -latestTime > log.restart 2>&1 || { grep -A3 "FAILED" log.restart; fail "the restart from $first failed"; }
grep -q "^Restarted from $first" log.restart || fail "the solver did not say it restarted from $first"
for f in straight/"$last"/*; do
    cmp -s "$f" "$last/$(basename "$f")" || fail "$last/$(basename "$f") differs from the uninterrupted run's"
done
echo "ok: restarted from $first, $last/ byte for byte as the uninterrupted run's ($(ls "$last" | tr '\n' ' '))"

# bendingStiffness restarts the finger from its last time in a probe case: that probe needs the
# bed at time 0 as well (with the grown radii taken for r0 its solver failed, exit 3).
cat > system/bendingStiffnessDict <<'DICT'
FoamFile { format ascii; class dictionary; object bendingStiffnessDict; }
load          0.01;
rampTime      0.004;
holdTime      0.002;
writeInterval 0.002;
DICT
bendingStiffness > log.bendingStiffness 2>&1 || { tail -5 log.bendingStiffness; fail "bendingStiffness's probe of the expansion finger failed"; }
grep -q "^S_a = .* N m/rad" log.bendingStiffness || fail "bendingStiffness printed no S_a"
echo "ok: bendingStiffness on the expansion finger: $(grep '^S_a = .* N m/rad' log.bendingStiffness)"
