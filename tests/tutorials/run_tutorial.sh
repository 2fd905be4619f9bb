#!/bin/bash
# run_tutorial.sh PROJECT TUTORIAL WORKDIR: copies the tutorial and runs Allrun, then its Allcheck
# where it has one (is the answer physically right: each check names its reference), then its
# answer against the golden values of tests/tutorials/golden/ (is it the answer it was), then Allrun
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
# The shortened run's answer against its golden values (tests/tutorials/golden/README.md):
# SOFTGRAIN_UPDATE_GOLDEN=1 writes them instead.
golden="$project/tests/tutorials/golden/${tutorial//\//.}.txt"
answer=$(bash "$project/tests/tutorials/answer.sh" .)
if [ -n "${SOFTGRAIN_UPDATE_GOLDEN:-}" ]; then
    [ -n "$answer" ] && { echo "$answer" > "$golden"; echo "wrote $golden"; }
elif [ -f "$golden" ]; then
    awk 'NR == FNR { want[$1] = $2; next }
         { got[$1] = $2 }
         END {
             bad = 0
             for (k in want) {
                 if (!(k in got)) { printf "golden %s: missing from this run\n", k; bad = 1; continue }
                 a = want[k] + 0; b = got[k] + 0; d = a - b; if (d < 0) d = -d
                 m = (a < 0 ? -a : a); if ((b < 0 ? -b : b) > m) m = (b < 0 ? -b : b)
                 ok = (k ~ /Steps$/) ? (a == b) : (d <= 1e-6 * m + 1e-15)
                 printf "golden %s = %s, this run %s: %s\n", k, want[k], got[k], ok ? "ok" : "FAILED"
                 if (!ok) bad = 1
             }
             exit bad
         }' "$golden" <(echo "$answer") || { echo "tutorial $tutorial: its answer differs from $golden"; exit 1; }
elif [ -n "$answer" ]; then
    echo "tutorial $tutorial: no golden values ($golden); write them with SOFTGRAIN_UPDATE_GOLDEN=1"; exit 1
fi
# (Into a file first: grep -q on a pipe would stop reading and break Allrun's pipe.)
SOFTGRAIN_TEST=1 ./Allrun > rerun.out 2>&1
grep -q "already run" rerun.out || { echo "Allrun reran finished steps:"; cat rerun.out; exit 1; }
rm rerun.out
./Allclean
# The shortened run edits dictionaries (setEntry), so compare what files exist, not their text.
diff <(cd "$project/tutorials/$tutorial" && find . | sort) <(find . | sort) || { echo "Allclean left files behind"; exit 1; }
echo "tutorial $tutorial: OK"
