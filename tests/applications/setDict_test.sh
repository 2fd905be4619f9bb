#!/bin/bash
# setDict_test.sh PROJECT WORKDIR: setDict keeps a dictionary's comments and layout when it sets an
# existing one-line entry (only that value changes in the file's text), reads the value back, and
# falls back to the canonical form, saying so, for a new entry. Would catch: the old rewrite that
# dropped every comment (a user's annotated case lost its notes), an edit of the wrong entry on a
# line of several (T0 and T1 of one sub-dictionary line), a keyword matched inside a comment.
set -euo pipefail
project="$1" work="$2"
. "$project/etc/bashrc"
rm -rf "$work"; mkdir -p "$work/system"
dict="$work/system/testDict"
cat > "$dict" <<'DICT'
FoamFile { format ascii; class dictionary; object testDict; }
// A comment that must stay.
endTime         0.175;          // s: the T1 below is not this line's
shrinkage       { law linear; gamma -0.01; T0 300; T1 330; }   // one line, several entries
timeStep
{
    femSafetyFactor 0.7;        // of the critical step
}
DICT
cp "$dict" "$work/original"
fail() { echo "FAILED: $1"; diff "$work/original" "$dict" || true; exit 1; }
setDict -case "$work" -dict system/testDict -entry shrinkage/T1 -set 315 > "$work/out1"
setDict -case "$work" -dict system/testDict -entry timeStep/femSafetyFactor -set 0.5 > "$work/out2"
setDict -case "$work" -dict system/testDict -entry endTime -set 0.3 > "$work/out3"
# Exactly three lines changed, each only in its value.
expected=$(sed -e 's/T1 330;/T1 315;/' -e 's/femSafetyFactor 0.7;/femSafetyFactor 0.5;/' -e 's/^endTime         0.175;/endTime         0.3;/' "$work/original")
[ "$expected" == "$(cat "$dict")" ] || fail "in place: only the three values change (comments and layout kept)"
echo "ok: three values set in place, comments and layout kept"
[ "$(setDict -quiet -case "$work" -dict system/testDict -entry shrinkage/T1)" == 315 ] || fail "reads back T1 = 315"
[ "$(setDict -quiet -case "$work" -dict system/testDict -entry shrinkage/T0)" == 300 ] || fail "T0 on the same line untouched"
echo "ok: values read back; the neighbouring T0 untouched"
grep -q "(rewritten in canonical form)" "$work/out1" && fail "an in-place edit must not say it rewrote the file"
setDict -case "$work" -dict system/testDict -entry newEntry -set 3 > "$work/out4"
grep -q "(rewritten in canonical form)" "$work/out4" || fail "a new entry: the canonical form, and the message says so"
[ "$(setDict -quiet -case "$work" -dict system/testDict -entry newEntry)" == 3 ] || fail "the new entry reads back"
[ "$(setDict -quiet -case "$work" -dict system/testDict -entry timeStep/femSafetyFactor)" == 0.5 ] || fail "the canonical form keeps the values"
echo "ok: a new entry rewrites in canonical form and says so"
echo OK
