#!/bin/bash
# Times two builds of demFemSolver on the same prepared case, alternately, and checks that they
# give the same answer. For a change meant to be faster and bitwise neutral: on a shared machine
# the host's speed drifts by more than such a change within minutes, so only pairs run back to
# back compare (one run of each, minutes apart, once showed 25 % where the pairs show 2-6 %).
#
#   benchmarks/coupled/alternateBinaries.sh BIN_A BIN_B CASE [ROUNDS]
#     BIN_A, BIN_B  directories holding demFemSolver (e.g. a copy of platform/bin before the change)
#     CASE          a meshed and packed case (constant/membrane.msh, 0/particles), short endTime
#     ROUNDS        pairs to run (default 3)
# Prints each pair's CPU seconds (user) and the ratio B/A, then the mean ratio, and whether the
# last time directory's files are identical (cmp) between the two builds. One OpenMP thread.
set -u
[ $# -ge 3 ] || { sed -n '2,13p' "$0"; exit 1; }
for d in "$1" "$2" "$3"; do
    [ -d "$d" ] || { echo "alternateBinaries: no directory $d" >&2; exit 1; }
done
binA=$(cd "$1" && pwd) binB=$(cd "$2" && pwd) case=$(cd "$3" && pwd) rounds=${4:-3}
for b in "$binA" "$binB"; do
    [ -x "$b/demFemSolver" ] || { echo "alternateBinaries: no demFemSolver in $b" >&2; exit 1; }
done
[ -f "$case/constant/membrane.msh" ] && [ -f "$case/0/particles" ] \
    || { echo "alternateBinaries: $case is not meshed and packed (constant/membrane.msh, 0/particles)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
runOnce() { # BIN NAME -> CPU seconds
    rm -rf "$work/$2" && cp -r "$case" "$work/$2"
    (cd "$work/$2" && /usr/bin/time -f "%U" -o cpu.txt env OMP_NUM_THREADS=1 "$1/demFemSolver" > log.demFemSolver 2>&1) \
        || { echo "alternateBinaries: $1/demFemSolver failed: $work/$2/log.demFemSolver" >&2; tail -3 "$work/$2/log.demFemSolver" >&2; exit 1; }
    cat "$work/$2/cpu.txt"
}
ratios=
for r in $(seq 1 "$rounds"); do
    a=$(runOnce "$binA" "a$r") || exit 1
    b=$(runOnce "$binB" "b$r") || exit 1
    ratio=$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", b / a }')
    echo "pair $r: A $a s, B $b s, B/A $ratio"
    ratios="$ratios $ratio"
done
echo "mean B/A over $rounds pairs: $(echo "$ratios" | awk '{ s = 0; for (i = 1; i <= NF; ++i) s += $i; printf "%.3f", s / NF }')"
last=$(cd "$work/a1" && ls -d [0-9]* | sort -g | tail -1)
same=yes
for f in $(cd "$work/a1/$last" && find . -type f); do
    cmp -s "$work/a1/$last/$f" "$work/b1/$last/$f" || { same=no; echo "differs: $last/$f"; }
done
echo "time $last: state files identical between A and B: $same"
