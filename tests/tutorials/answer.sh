#!/bin/bash
# answer.sh CASE: the answer of a finished (shortened) tutorial run as "name value" lines, the
# values its golden file (tests/tutorials/golden/) holds: the tip (tipDisplacement), the chambers'
# volume ratios (chamberVolume), a grasp's holding force and slip displacement (holdingForce) and
# the solver's step counts (demFemSolver's End line). A value
# a tutorial does not compute (J2 of a single chamber, no solver run) is left out.
set -u
cd "$1"
. "${SOFTGRAIN_ETC:?source etc/bashrc first}/RunFunctions"
for name in phi_board phi_tip phi_max delta_x delta_z; do
    value=$(resultValue log.tipDisplacement "$name" || true)
    if [ -n "$value" ]; then echo "$name $value"; fi
done
for name in J1 J2; do
    value=$(resultValue log.chamberVolume "$name" || true)
    if [ -n "$value" ]; then echo "$name $value"; fi
done
for name in holdingForce slipDisplacement; do
    value=$(resultValue log.holdingForce "$name" || true)
    if [ -n "$value" ]; then echo "$name $value"; fi
done
if [ -f log.demFemSolver ]; then
    sed -n 's/^End: t = .* after \([0-9]*\) FEM and \([0-9]*\) DEM steps.*/femSteps \1\ndemSteps \2/p' log.demFemSolver
fi
exit 0
