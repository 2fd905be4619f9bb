#!/bin/bash
# A wall contact law far stiffer than the membrane (materialProperties membrane/contact: the
# particles' own 0.873 GPa, 6000 times the tutorials' 14 MPa) on the default finger's shortened
# test run. The membrane's nodes then oscillate against the particles' contacts faster than the
# elements' step resolves: run at the elements' step, this case inverts an element within five
# cycles. Reference: the spring-mass limit dt < 2 sqrt(m_w / k) of each wall contact, k the Hertz
# law's tangent stiffness and m_w the mass the contact point feels
# (dem DemSimulation::wallContactStepLimit). Checked: demFemSolver cuts its coupling step to that
# limit and says why, the run ends, and it takes more steps than planned at the elements' step;
# the tutorial's own contact law keeps the elements' step.
project="$1" work="$2"
. "$(dirname "$0")/defaultCaseCopy.sh" stiff
setEntry constant/materialProperties membrane/contact/youngsModulus 8.73e8
setEntry constant/materialProperties membrane/contact/poissonRatio 0.38
SOFTGRAIN_TEST=1 ./Allrun > log.Allrun 2>&1 || { tail -20 log.Allrun; tail -20 log.demFemSolver; fail "the stiff-contact run did not end"; }
grep -q "^End: t = " log.demFemSolver || fail "no End line in log.demFemSolver"
grep -q "Time steps shortened .*the particles' contacts with the membrane are stiff" log.demFemSolver ||
    fail "the step was not cut for the wall contact (log.demFemSolver)"
planned=$(awk '/^End time / { print $5 }' log.demFemSolver)
taken=$(awk '/^End: t = / { print $7 }' log.demFemSolver)
echo "stiff wall contact: $taken FEM steps taken, $planned planned at the elements' step"
[ "$taken" -gt $((2 * planned)) ] || fail "expected more than twice the $planned planned steps, took $taken"
# The tutorial's own law: no cut for the contact.
cp -r "$project/tutorials/shrinkage/dualChamber" "$work/default"
cd "$work/default"
SOFTGRAIN_TEST=1 ./Allrun > log.Allrun 2>&1 || { tail -20 log.demFemSolver; fail "the default run did not end"; }
! grep -q "contacts with the membrane are stiff" log.demFemSolver || fail "the default contact law cut the step"
echo "ok: the tutorial's contact law keeps the elements' step"
