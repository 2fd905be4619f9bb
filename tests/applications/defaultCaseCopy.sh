# Sourced by the tests that run a copy of the default tutorial:  . defaultCaseCopy.sh NAME
# with the test's arguments PROJECT WORK set as $project and $work: sources the project's
# environment and RunFunctions, defines fail, and leaves the shell in a fresh copy WORK/NAME of
# tutorials/shrinkage/dualChamber.
set -euo pipefail
. "$project/etc/bashrc"
. "$project/etc/RunFunctions"
fail() { echo "FAILED: $*"; exit 1; }
rm -rf "$work"; mkdir -p "$work"
cp -r "$project/tutorials/shrinkage/dualChamber" "$work/$1"
cd "$work/$1"
