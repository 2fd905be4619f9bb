#!/bin/bash
# Selective mass scaling against the lumped mass on a finger without particles: the pneumatic
# finger (tutorials/pneumatic/dualChamber, chamber 1 at 3 kPa, the chambers empty) at length L,
# its whole quasi-static run (ramp over T, held T/5, then the equilibrium hold). Without a bed
# there is no run-to-run scatter (a particle finger's runs spread by 2 to 4 deg), so what the
# mass method alone does to the answer shows to every digit. The two runs:
#   lumped:     the lumped mass (the method before issue 23);
#   reciprocal: quasiStatic { selectiveMassScaling F; reciprocalSmoothingPasses P;
#               selectiveMassBesideConstraints B; } (the shrinkage finger's default: 7 8 lumped);
# both with femSafetyFactor S, subCycles auto and the studies' damping for T
# (50 x 0.25 s / T 1/s on the membrane). Prints per run the FEM steps to endTime and in all, the
# CPU seconds, how it ended, and phi_board, delta_x, J1, J2 at the first write at or after
# endTime; then the differences and the ratio of FEM steps.
#
#   benchmarks/coupled/pneumaticSelectiveMass.sh [L_m [ELEMENT_m [T_s [F [P [B [S]]]]]]]
#       (defaults 0.288 0.004 1.497 7 8 lumped 0.7: the 288 mm finger at study resolution, its T(L))
#
# Needs the built applications (./Allwmake; . etc/bashrc). One OpenMP thread per run, the two
# runs one after the other (at 288 mm about 8 and 2 min of CPU).
set -u
L=${1:-0.288} size=${2:-0.004} T=${3:-1.497} factor=${4:-7} passes=${5:-8} beside=${6:-lumped} safety=${7:-0.7}
. "${SOFTGRAIN_ETC:?source etc/bashrc first}/RunFunctions"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# endTime, writes and damping rounded as the studies' variants have them (StudyFunctions, resolutionColumns).
read -r endTime writeInterval damping < <(awk -v t="$T" 'BEGIN { printf "%.4g %.4g %.4g\n", 1.2 * t, 0.4 * t, 50 * 0.25 / t }')

# 1. The case, meshed once.
base="$work/base"
cp -r "$SOFTGRAIN_PROJECT/tutorials/pneumatic/dualChamber" "$base"
(
    cd "$base" || exit 1
    setEntry system/gripperMeshDict L "$L" && setEntry system/gripperMeshDict elementSize "$size" &&
        setEntry constant/actuationProperties actuationTime "$T" && setEntry system/controlDict endTime "$endTime" &&
        setEntry system/controlDict writeInterval "$writeInterval" && setEntry system/controlDict timeStep/femSafetyFactor "$safety" &&
        setEntry system/controlDict timeStep/subCycles auto && setEntry system/controlDict quasiStatic/membraneDamping "$damping" &&
        setEntry system/controlDict progressInterval 30 || exit 1
    gripperMesh -case . > log.gripperMesh 2>&1 || { echo "pneumaticSelectiveMass: gripperMesh failed in $base" >&2; exit 1; }
    cp -r 0.orig 0
) || exit 1

# 2. The two runs. A run the solver stops (its checks) still has its time directories up to
# the stop: the comparison is at the first write at or after endTime, the same simulated time in
# both runs, before or at the start of the equilibrium hold.
for method in lumped reciprocal; do
    c="$work/$method"
    cp -r "$base" "$c"
    if [ "$method" = reciprocal ]; then
        setEntry "$c/system/controlDict" quasiStatic/selectiveMassScaling "$factor" &&
            setEntry "$c/system/controlDict" quasiStatic/reciprocalSmoothingPasses "$passes" &&
            setEntry "$c/system/controlDict" quasiStatic/selectiveMassBesideConstraints "$beside" || exit 1
    else
        setEntry "$c/system/controlDict" quasiStatic/selectiveMassScaling 1 || exit 1   # the tutorial's default is scaled
    fi
    (cd "$c" && /usr/bin/time -f "%U" -o cpu.txt env OMP_NUM_THREADS=1 demFemSolver > log.demFemSolver 2>&1)
    (cd "$c" && tipDisplacement > log.tipDisplacement 2>&1 && chamberVolume > log.chamberVolume 2>&1) \
        || { echo "pneumaticSelectiveMass: post-processing failed in $c" >&2; exit 1; }
done

# 3. The table.
row() { # FILE COLUMN: the value in the first row at or after endTime
    awk -v t="$endTime" -v k="$2" '!/^#/ && v == "" && $1 >= t * (1 - 1e-9) { v = $k } END { print (v == "" ? "NaN" : v) }' "$1"
}
echo "pneumatic finger L = $L m, elements $size m, T = $T s (endTime $endTime s, writes every $writeInterval s): lumped against selective x$factor, $passes passes, $beside beside the constraints"
printf "%-10s %10s %10s %8s %-44s %10s %10s %9s %9s\n" method femSteps@end femSteps cpu[s] end phi_board delta_x[mm] J1 J2
for method in lumped reciprocal; do
    c="$work/$method"
    planned=$(sed -n 's/^End time .*: \([0-9]*\) FEM steps.*/\1/p' "$c/log.demFemSolver")
    total=$(sed -n 's/^End: t = .* after \([0-9]*\) FEM.*/\1/p' "$c/log.demFemSolver")
    ending=$(grep -o 'in equilibrium (tolerance [^)]*)\|NOT in equilibrium\|SIMULATION FAILED at t = [0-9.e+-]* s' "$c/log.demFemSolver" | tail -1)
    tip=$(ls "$c"/postProcessing/tipDisplacement/*/tipDisplacement.dat) vol=$(ls "$c"/postProcessing/chamberVolume/*/chamberVolume.dat)
    printf "%-10s %10s %10s %8s %-44s %10s %10s %9s %9s\n" "$method" "${planned:-NaN}" "${total:-stopped}" "$(tail -1 "$c/cpu.txt")" "$ending" \
        $(awk -v p="$(row "$tip" 7)" -v x="$(row "$tip" 2)" -v j1="$(row "$vol" 4)" -v j2="$(row "$vol" 5)" \
              'BEGIN { printf "%.4f %.4f %.5f %.5f", p, 1000 * x, j1, j2 }')
done | tee "$work/table"
# The columns counted from the end: the "end" column has a different number of words per run.
awk 'NR == 1 { steps = $2; phi = $(NF - 3); dx = $(NF - 2); j1 = $(NF - 1); j2 = $NF; next }
     { printf "reciprocal - lumped at that write: phi_board %+.4f deg, delta_x %+.3f %%, J1 %+.2e, J2 %+.2e; FEM steps to endTime %.2f times fewer\n",
              $(NF - 3) - phi, 100 * ($(NF - 2) - dx) / dx, $(NF - 1) - j1, $NF - j2, steps / $2 }' "$work/table"
