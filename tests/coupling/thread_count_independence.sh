#!/bin/bash
# thread_count_independence.sh PROJECT WORKDIR: the coupled solver's results do not depend on the
# thread count (controlDict `deterministic yes`, the default): the shortened default tutorial run
# on 2 OpenMP threads and again, from the same mesh and packing, on 1 thread; every file of every
# time directory (particles, membrane, fem.state, dem.state, solverState) must be the same bytes.
set -euo pipefail
project="$1" work="$2"
. "$project/etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
cp -r "$project/tutorials/shrinkage/dualChamber" "$work/twoThreads"
(cd "$work/twoThreads" && OMP_NUM_THREADS=2 SOFTGRAIN_TEST=1 ./Allrun > log.Allrun 2>&1) || { tail -20 "$work/twoThreads/log.Allrun"; exit 1; }
mkdir -p "$work/oneThread/0"
cp -r "$work/twoThreads/system" "$work/twoThreads/constant" "$work/oneThread/"
cp "$work/twoThreads/0/particles" "$work/oneThread/0/"
(cd "$work/oneThread" && OMP_NUM_THREADS=1 demFemSolver > log.demFemSolver 2>&1) || { tail -20 "$work/oneThread/log.demFemSolver"; exit 1; }
compared=0 differ=0
for dir in "$work/twoThreads"/0.*; do
    time=$(basename "$dir")
    for f in particles membrane fem.state dem.state solverState; do
        [ -f "$dir/$f" ] || continue
        compared=$((compared + 1))
        cmp -s "$dir/$f" "$work/oneThread/$time/$f" || { echo "differs with the thread count: $time/$f"; differ=$((differ + 1)); }
    done
done
[ "$compared" -ge 10 ] || { echo "only $compared files compared: the runs wrote too few time directories"; exit 1; }
echo "$compared files of $(ls -d "$work/twoThreads"/0.* | wc -l) time directories compared: $differ differ"
[ "$differ" -eq 0 ]
