#!/usr/bin/env bash
# Settling-bed benchmark: softgrain::dem against LIGGGHTS 3.8 (Debian), same scene, same machine.
#
#   benchmarks/dem/runSettlingBenchmark.sh [work directory]
#
# Scene: 20,736 spheres of 4 mm (the paper's particle material), Hertz-Mindlin with restitution
# 0.5 and friction 0.5, dt = 1e-6 s, in a 0.2 m x 0.2 m box (four side walls and a floor) under
# gravity. Both codes start from the same jittered cubic lattice (settlingScene.py) and settle it
# themselves on SETTLE_THREADS (2) threads / MPI ranks, in three stages that each restart from the previous
# positions at rest (a crude quench that shortens the settling): STAGE_A steps under 4 g, then
# STAGE_B and STAGE_C steps under 1 g. Then each code is timed on its own settled bed (WARMUP
# untimed steps after reading it back, then STEPS timed steps) on 1 and on 2 threads / ranks, the
# faster of two runs counting (the machine may be shared). Printed: particle-steps per second per
# core, the ratio, the 2-thread speed-up and both solid fractions of the bed's core.
# SETTLED_DIR=<an earlier work directory> skips the settling and times the settled beds
# (settled_softgrain.data, settled_liggghts.data) that an earlier run of this script left there:
# the timing alone takes minutes where the settling takes most of the run on a busy machine.
# Needs: apt-get install -y --no-install-recommends liggghts (recommended packages would remove
# libvtk9-dev), python3, and a configured build (it builds demSettlingBenchmark in build-dem).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$root/build-dem}
work=${1:-$build/benchmarks/settling}
stageA=${STAGE_A:-12000}
stageB=${STAGE_B:-12000}
stageC=${STAGE_C:-8000}
settleThreads=${SETTLE_THREADS:-2} # threads / ranks of the settling stages (1 on a busy machine)
warmup=${WARMUP:-300}
steps=${STEPS:-1500}
mkdir -p "$work"
cd "$work"

command -v liggghts >/dev/null || { echo "liggghts not found: apt-get install -y --no-install-recommends liggghts" >&2; exit 1; }
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target demSettlingBenchmark -j2 >/dev/null
driver=$build/benchmarks/demSettlingBenchmark
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Waiting threads and ranks yield the core instead of spinning: on a shared machine a spinning
# waiter stalls the whole team (measured here: 4x slower with OpenMP's default active waiting
# under a load of 5 on 2 cores). Set OMP_WAIT_POLICY=active on an idle machine.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
input=$here/settling.liggghts.in

liggghtsRun() { # ranks data warmup steps dump log gravity
    local ranks=$1
    local split="-var px 1 -var py 1"
    [ "$ranks" -eq 2 ] && split="-var px 2 -var py 1" # split the wide bed across x
    mpirun --bind-to none --mca mpi_yield_when_idle 1 -np "$ranks" liggghts $split -var data "$2" -var warmup "$3" -var steps "$4" \
        -var dump "$5" -var g "$7" -in "$input" -log "$6" -screen none
}
loopTime() { grep "Loop time" "$1" | sed -n 2p | awk '{print $4}'; } # the timed run is the second
faster() { awk -v a="$1" -v b="$2" 'BEGIN { print (a < b ? a : b) }'; }

echo "== initial lattice"
python3 "$here/settlingScene.py" lattice initial.data
if [ -n "${SETTLED_DIR:-}" ]; then
    echo "== settled beds from $SETTLED_DIR (not settled again)"
    cp "$SETTLED_DIR/settled_softgrain.data" "$SETTLED_DIR/settled_liggghts.data" .
else
echo "== settling in each code ($settleThreads threads / ranks): $stageA steps at 4 g, $stageB + $stageC at 1 g"
OMP_NUM_THREADS=$settleThreads "$driver" initial.data "$stageA" --gravity 39.24 --write stageA_softgrain.data
OMP_NUM_THREADS=$settleThreads "$driver" stageA_softgrain.data "$stageB" --write stageB_softgrain.data
OMP_NUM_THREADS=$settleThreads "$driver" stageB_softgrain.data "$stageC" --write settled_softgrain.data | tee settle_softgrain.txt
liggghtsRun "$settleThreads" initial.data 0 "$stageA" stageA_liggghts.dump log.stageA_liggghts 39.24
python3 "$here/settlingScene.py" dumpToData stageA_liggghts.dump stageA_liggghts.data
liggghtsRun "$settleThreads" stageA_liggghts.data 0 "$stageB" stageB_liggghts.dump log.stageB_liggghts 9.81
python3 "$here/settlingScene.py" dumpToData stageB_liggghts.dump stageB_liggghts.data
liggghtsRun "$settleThreads" stageB_liggghts.data 0 "$stageC" settled_liggghts.dump log.stageC_liggghts 9.81
python3 "$here/settlingScene.py" dumpToData settled_liggghts.dump settled_liggghts.data
fi

echo "== timing $steps steps of each settled bed, best of two runs (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
for threads in 1 2; do
    for run in 1 2; do
        OMP_NUM_THREADS=$threads "$driver" settled_softgrain.data "$steps" --warmup "$warmup" \
            --write final_softgrain.data | tee time_softgrain_${threads}_$run.txt
        liggghtsRun "$threads" settled_liggghts.data "$warmup" "$steps" final_liggghts.dump \
            log.time_liggghts_${threads}_$run 9.81
        echo "LIGGGHTS ranks $threads loop time $(loopTime log.time_liggghts_${threads}_$run) s"
    done
done
lig1=$(faster "$(loopTime log.time_liggghts_1_1)" "$(loopTime log.time_liggghts_1_2)")
lig2=$(faster "$(loopTime log.time_liggghts_2_1)" "$(loopTime log.time_liggghts_2_2)")

n=$(awk '/atoms/{print $1; exit}' initial.data)
python3 - "$n" "$steps" "$lig1" "$lig2" \
    "$(python3 "$here/settlingScene.py" fraction final_softgrain.data)" \
    "$(python3 "$here/settlingScene.py" fraction final_liggghts.dump)" <<'PY'
import sys, re
n, steps = int(sys.argv[1]), int(sys.argv[2])
lig1, lig2 = float(sys.argv[3]), float(sys.argv[4])
phiSg, topSg = map(float, sys.argv[5].split())
phiLig, topLig = map(float, sys.argv[6].split())
def rate(threads):
    return max(float(re.search(r"particleStepsPerSecond (\S+)", open("time_softgrain_%d_%d.txt" % (threads, run)).read()).group(1))
               for run in (1, 2))
sg1, sg2 = rate(1), rate(2)
li1, li2 = n * steps / lig1, n * steps / lig2
print()
print("%-24s %14s %14s" % ("", "softgrain", "LIGGGHTS"))
print("%-24s %14.3g %14.3g" % ("1 core: p-steps/s/core", sg1, li1))
print("%-24s %14.3g %14.3g" % ("2 cores: p-steps/s/core", sg2 / 2, li2 / 2))
print("%-24s %14.2f %14.2f" % ("2-core speed-up", sg2 / sg1, li2 / li1))
print("%-24s %14.4f %14.4f" % ("solid fraction (core)", phiSg, phiLig))
print("%-24s %14.4f %14.4f" % ("bed height, m", topSg, topLig))
print("ratio softgrain/LIGGGHTS per core: 1 core %.2f, 2 cores %.2f" % (sg1 / li1, sg2 / li2))
PY
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
