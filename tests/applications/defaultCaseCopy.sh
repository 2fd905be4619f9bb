# Sourced by the tests that run a copy of a tutorial:  . defaultCaseCopy.sh NAME [TUTORIAL]
# with the test's arguments PROJECT WORK set as $project and $work: sources the project's
# environment and RunFunctions, defines fail, and leaves the shell in a fresh copy WORK/NAME of
# tutorials/TUTORIAL (default: shrinkage/dualChamber, the default case).
set -euo pipefail
. "$project/etc/bashrc"
. "$project/etc/RunFunctions"
fail() { echo "FAILED: $*"; exit 1; }
rm -rf "$work"; mkdir -p "$work"
cp -r "$project/tutorials/${2:-shrinkage/dualChamber}" "$work/$1"
cd "$work/$1"
