#!/bin/bash
# caseSweep end to end: a sweep over the finger length and element size of a mesh-only template,
# two variants at a time; the collected table must hold, per variant, the values set through
# setDict and read back after the run; the Slurm job array it writes must be valid bash, and an
# array task started as Slurm would start it (from another folder, the sweep moved) runs its variant only.
set -euo pipefail
project="$1" work="$2"
. "$project/etc/bashrc"
rm -rf "$work"; mkdir -p "$work/template/system"
cp "$project/tutorials/shrinkage/dualChamber/system/gripperMeshDict" "$work/template/system/"
cat > "$work/table" <<'TABLE'
name   system/gripperMeshDict:L   system/gripperMeshDict:elementSize
short  0.048                      0.008
mid    0.068                      0.008
long   0.088                      0.01
TABLE
run='gripperMesh > log.gripperMesh 2>&1 && echo "L = $(setDict -quiet -dict system/gripperMeshDict -entry L)" > log.value && grep -o "hexahedra: [0-9]*" log.gripperMesh | sed "s/hexahedra: /hexahedra = /" >> log.value'
caseSweep -template "$work/template" -table "$work/table" -out "$work/sweep" -jobs 2 -run "$run" -collect log.value:L,log.value:hexahedra
cat "$work/sweep/results.table"
# Every variant ran with its own values.
awk 'NR > 1 && $2 != $4 { print "variant " $1 ": set L = " $2 ", found " $4; bad = 1 } END { exit bad }' "$work/sweep/results.table"
[ "$(grep -c . "$work/sweep/results.table")" -eq 4 ] || { echo "expected 3 variants in the table"; exit 1; }
awk 'NR > 1 && ($5 == "NaN" || $5 <= 0) { print "variant " $1 ": no element count"; bad = 1 } END { exit bad }' "$work/sweep/results.table"
# A second sweep into the same folder refuses instead of overwriting.
if caseSweep -template "$work/template" -table "$work/table" -out "$work/sweep" -run true 2> "$work/refusal"; then echo "overwrote a sweep"; exit 1; fi
grep -q "exists" "$work/refusal"
# The Slurm job array, tested for syntax only (no Slurm here).
caseSweep -template "$work/template" -table "$work/table" -out "$work/slurm" -slurm -run "$run"
bash -n "$work/slurm/sweep.slurm"
grep -q "^#SBATCH --array=1-3" "$work/slurm/sweep.slurm"
# One array task as Slurm would start it (its variables set, the job in the submit folder):
# task 2 runs the second variant only, in its own folder. The sweep folder is moved first: the
# script holds no path of where it was made.
mv "$work/slurm" "$work/slurmMoved"
(cd / && SLURM_SUBMIT_DIR="$work/slurmMoved" SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=1 bash "$work/slurmMoved/sweep.slurm")
grep -q "^L = 0.068$" "$work/slurmMoved/mid/log.value" || { echo "array task 2 did not run variant mid"; exit 1; }
[ ! -e "$work/slurmMoved/short/log.value" ] && [ ! -e "$work/slurmMoved/long/log.value" ] || { echo "array task 2 ran other variants"; exit 1; }
if (SLURM_SUBMIT_DIR="$work/slurmMoved" SLURM_ARRAY_TASK_ID=4 bash "$work/slurmMoved/sweep.slurm" 2> "$work/slurmRefusal"); then echo "array task 4 of 3 ran"; exit 1; fi
grep -q "task 4 names no variant folder" "$work/slurmRefusal"
# A TERM to caseSweep stops its running variants too (each runs as its own process group), waits
# for them to finish stopping (each takes a second here, as a solver writing its state would) and
# starts no further variant; it exits 143.
cat > "$work/slowTable" <<'TABLE'
name   system/gripperMeshDict:L
a      0.048
b      0.068
c      0.088
TABLE
slowRun='trap "sleep 1; touch stoppedCleanly; exit 0" TERM; sleep 300 & wait'
caseSweep -template "$work/template" -table "$work/slowTable" -out "$work/stopped" -jobs 2 -run "$slowRun" > "$work/stopped.log" 2>&1 &
sweep=$!
for ((i = 0; i < 200; ++i)); do [ -f "$work/stopped/a/.caseSweep.pid" ] && [ -f "$work/stopped/b/.caseSweep.pid" ] && break; sleep 0.1; done
groups=("$(cat "$work/stopped/a/.caseSweep.pid")" "$(cat "$work/stopped/b/.caseSweep.pid")")
kill -0 -- "-${groups[0]}" && kill -0 -- "-${groups[1]}"   # both variants are running
kill -TERM "$sweep"
status=0; wait "$sweep" || status=$?
[ "$status" -eq 143 ] || { echo "caseSweep exited $status on SIGTERM, expected 143"; cat "$work/stopped.log"; exit 1; }
for g in "${groups[@]}"; do
    if kill -0 -- "-$g" 2> /dev/null; then echo "variant group $g still runs after caseSweep stopped"; kill -KILL -- "-$g"; exit 1; fi
done
for v in a b; do [ -f "$work/stopped/$v/stoppedCleanly" ] || { echo "caseSweep did not wait for variant $v to stop"; exit 1; }; done
[ ! -e "$work/stopped/c/log.caseSweep" ] || { echo "variant c started after caseSweep was stopped"; exit 1; }
grep -q "stopped by SIGTERM; sent TERM to the 2 running variants" "$work/stopped.log"
echo "caseSweep: OK"
