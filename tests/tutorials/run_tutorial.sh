#!/bin/bash
# run_tutorial.sh PROJECT TUTORIAL WORKDIR: copies the tutorial and runs Allrun, then its Allcheck
# where it has one (is the answer physically right: each check names its reference), then Allrun
# again (which must refuse to redo finished steps), then Allclean (which must leave only the
# inputs).
set -euo pipefail
project="$1" tutorial="$2" work="$3/$2"
. "$project/etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$project/tutorials/$tutorial" "$work"
cd "$work"
SOFTGRAIN_TEST=1 ./Allrun
for log in log.*; do [ -s "$log" ] || { echo "empty $log"; exit 1; }; done
if [ -x Allcheck ]; then ./Allcheck || { echo "tutorial $tutorial: its answer fails Allcheck"; exit 1; }; fi
# (Into a file first: grep -q on a pipe would stop reading and break Allrun's pipe.)
SOFTGRAIN_TEST=1 ./Allrun > rerun.out 2>&1
grep -q "already run" rerun.out || { echo "Allrun reran finished steps:"; cat rerun.out; exit 1; }
rm rerun.out
./Allclean
# The shortened run edits dictionaries (setEntry), so compare what files exist, not their text.
diff <(cd "$project/tutorials/$tutorial" && find . | sort) <(find . | sort) || { echo "Allclean left files behind"; exit 1; }
echo "tutorial $tutorial: OK"
