#!/bin/bash
# The price of a quasi-static run with and without selective mass scaling, same binary, same case:
# a fixed window of the 288 mm finger (the paper's reading, study resolution: 4 mm elements,
# 980 + 980 particles, its quasi-static ramp of 1.497 s) run with
#   lumped:     the lumped mass, 10 DEM sub-steps per FEM step (the method before issue 23), and
#   reciprocal: quasiStatic { selectiveMassScaling F; reciprocalSmoothingPasses P;
#               selectiveMassBesideConstraints B; } with timeStep { subCycles auto; } (the
#               tutorials' default with B lumped),
# alternately in pairs (the host's speed drifts: only pairs run back to back compare).
# Prints per run the FEM and DEM steps and the CPU seconds, per pair the ratios lumped/reciprocal,
# and the tip's z displacement at the window's end of both (the same motion, not the answer:
# the answer is the full runs', docs/accuracyVsSpeed.md).
#
#   benchmarks/coupled/selectiveMassWindow.sh [WINDOW_S [ROUNDS [F [P [B]]]]]   (defaults 0.1 2 7 8 lumped)
#
# Needs the built applications (./Allwmake; . etc/bashrc). One OpenMP thread per run.
set -u
window=${1:-0.1} rounds=${2:-2} factor=${3:-7} passes=${4:-8} beside=${5:-lumped}
. "${SOFTGRAIN_ETC:?source etc/bashrc first}/RunFunctions"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. The case: the default tutorial at 288 mm, meshed and packed once.
base="$work/base"
cp -r "$SOFTGRAIN_PROJECT/tutorials/shrinkage/dualChamber" "$base"
(
    cd "$base" || exit 1
    setEntry system/gripperMeshDict L 0.288 && setEntry system/gripperMeshDict elementSize 0.004 &&
        setEntry system/packParticlesDict settling/maxTime 0.1 && setEntry constant/actuationProperties actuationTime 1.497 &&
        setEntry system/controlDict quasiStatic/membraneDamping 8.35 && setEntry system/controlDict endTime "$window" &&
        setEntry system/controlDict writeInterval "$window" && setEntry system/controlDict equilibrium/hold no &&
        setEntry system/controlDict progressInterval 30 || exit 1
    gripperMesh -case . > log.gripperMesh 2>&1 && packParticles -case . > log.packParticles 2>&1 \
        || { echo "selectiveMassWindow: meshing or packing failed in $base" >&2; exit 1; }
) || exit 1

# 2. The two methods on copies of it.
variant() { # NAME -> a copy of the case with the method's settings
    rm -rf "$work/$1" && cp -r "$base" "$work/$1"
    if [ "$1" = reciprocal ]; then
        (cd "$work/$1" && setEntry system/controlDict quasiStatic/selectiveMassScaling "$factor" &&
            setEntry system/controlDict quasiStatic/reciprocalSmoothingPasses "$passes" &&
            setEntry system/controlDict quasiStatic/selectiveMassBesideConstraints "$beside" &&
            setEntry system/controlDict timeStep/subCycles auto)
    else
        (cd "$work/$1" && setEntry system/controlDict quasiStatic/selectiveMassScaling 1 && setEntry system/controlDict timeStep/subCycles 10)
    fi
}
runOnce() { # NAME -> "cpu femSteps demSteps tipZ"
    variant "$1" > /dev/null || exit 1
    (cd "$work/$1" && /usr/bin/time -f "%U" -o cpu.txt env OMP_NUM_THREADS=1 demFemSolver > log.demFemSolver 2>&1 &&
        tipDisplacement > log.tipDisplacement 2>&1) \
        || { echo "selectiveMassWindow: $1 failed: see $work/$1/log.*" >&2; tail -3 "$work/$1/log.demFemSolver" >&2; exit 1; }
    awk -v cpu="$(cat "$work/$1/cpu.txt")" '/^End: t = / { fem = $7; dem = $10 } END { printf "%s %s %s", cpu, fem, dem }' "$work/$1/log.demFemSolver"
    echo " $(awk '$1 == "delta_z" { print $3 }' "$work/$1/log.tipDisplacement")"
}
echo "288 mm finger, window 0 to $window s of a 1.497 s ramp; reciprocal: selectiveMassScaling $factor, $passes smoothing passes, beside the constraints $beside"
cpuRatios= stepRatios=
for r in $(seq 1 "$rounds"); do
    read -r cpuL femL demL zL <<< "$(runOnce lumped)" || exit 1
    read -r cpuR femR demR zR <<< "$(runOnce reciprocal)" || exit 1
    echo "pair $r: lumped $femL FEM / $demL DEM steps, $cpuL s CPU, tip dz $zL | reciprocal $femR FEM / $demR DEM steps, $cpuR s CPU, tip dz $zR"
    cpuRatio=$(awk -v a="$cpuL" -v b="$cpuR" 'BEGIN { printf "%.2f", a / b }')
    stepRatio=$(awk -v a="$femL" -v b="$femR" 'BEGIN { printf "%.2f", a / b }')
    echo "        FEM steps lumped/reciprocal $stepRatio, CPU time lumped/reciprocal $cpuRatio"
    cpuRatios="$cpuRatios $cpuRatio" stepRatios="$stepRatios $stepRatio"
done
mean() { echo "$1" | awk '{ s = 0; for (i = 1; i <= NF; ++i) s += $i; printf "%.2f", s / NF }'; }
echo "mean over $rounds pairs: FEM steps $(mean "$stepRatios") times fewer, CPU time $(mean "$cpuRatios") times less"
