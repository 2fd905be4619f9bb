#!/usr/bin/env bash
# Settling-bed benchmark: softgrain::dem against LIGGGHTS 3.8 (Debian), same scene, same machine.
#
#   benchmarks/dem/runSettlingBenchmark.sh [work directory]
#
# Scene: 20,736 spheres of 4 mm (the paper's particle material), Hertz-Mindlin with restitution
# 0.5 and friction 0.5, dt = 1e-6 s, in a 0.2 m x 0.2 m box (four side walls and a floor) under
# gravity. Both codes start from the same jittered cubic lattice (settlingScene.py) and settle it
# themselves (SETTLE_STEPS steps on 2 threads / 2 MPI ranks); then each code is timed on its own
# settled bed (WARMUP untimed steps after reading it back, then STEPS timed steps) on 1 and on 2
# threads / ranks. Printed: particle-steps per second per core, the ratio, the 2-thread speed-up
# and both solid fractions of the bed's core.
# Needs: apt-get install -y --no-install-recommends liggghts (recommended packages would remove
# libvtk9-dev), python3, and a configured build (it builds demSettlingBenchmark in build-dem).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$root/build-dem}
work=${1:-$build/benchmarks/settling}
settleSteps=${SETTLE_STEPS:-40000}
warmup=${WARMUP:-500}
steps=${STEPS:-2000}
mkdir -p "$work"
cd "$work"

command -v liggghts >/dev/null || { echo "liggghts not found: apt-get install -y --no-install-recommends liggghts" >&2; exit 1; }
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target demSettlingBenchmark -j2 >/dev/null
driver=$build/benchmarks/demSettlingBenchmark
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
input=$here/settling.liggghts.in

liggghtsRun() { # ranks data warmup steps dump log
    local ranks=$1
    local split="-var px 1 -var py 1"
    [ "$ranks" -eq 2 ] && split="-var px 2 -var py 1" # split the wide bed across x
    mpirun --bind-to none -np "$ranks" liggghts $split -var data "$2" -var warmup "$3" -var steps "$4" \
        -var dump "$5" -in "$input" -log "$6" -screen none
}
loopTime() { grep "Loop time" "$1" | sed -n 2p | awk '{print $4}'; } # the timed run is the second

echo "== initial lattice"
python3 "$here/settlingScene.py" lattice initial.data
echo "== settling $settleSteps steps in each code (2 threads / 2 ranks)"
OMP_NUM_THREADS=2 "$driver" initial.data "$settleSteps" --write settled_softgrain.data | tee settle_softgrain.txt
liggghtsRun 2 initial.data 0 "$settleSteps" settled_liggghts.dump log.settle_liggghts
python3 "$here/settlingScene.py" dumpToData settled_liggghts.dump settled_liggghts.data

echo "== timing $steps steps of each settled bed"
for threads in 1 2; do
    OMP_NUM_THREADS=$threads "$driver" settled_softgrain.data "$steps" --warmup "$warmup" \
        --write final_softgrain.data | tee time_softgrain_$threads.txt
    liggghtsRun "$threads" settled_liggghts.data "$warmup" "$steps" final_liggghts.dump log.time_liggghts_$threads
    echo "LIGGGHTS ranks $threads loop time $(loopTime log.time_liggghts_$threads) s"
done

n=$(awk '/atoms/{print $1; exit}' initial.data)
python3 - "$n" "$steps" "$(loopTime log.time_liggghts_1)" "$(loopTime log.time_liggghts_2)" \
    "$(python3 "$here/settlingScene.py" fraction final_softgrain.data)" \
    "$(python3 "$here/settlingScene.py" fraction final_liggghts.dump)" <<'PY'
import sys, re
n, steps = int(sys.argv[1]), int(sys.argv[2])
lig1, lig2 = float(sys.argv[3]), float(sys.argv[4])
phiSg, topSg = map(float, sys.argv[5].split())
phiLig, topLig = map(float, sys.argv[6].split())
def rate(path):
    return float(re.search(r"particleStepsPerSecond (\S+)", open(path).read()).group(1))
sg1, sg2 = rate("time_softgrain_1.txt"), rate("time_softgrain_2.txt")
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
