#!/bin/bash
# tutorials/studies/StudyFunctions, the option that sets the fill (diameterRatio -fill PHI):
#   - with studyFillChambers set, -fill 0.5 adds one solidFraction column per chamber to the
#     sweep table's header and rows, and nothing without -fill;
#   - a study that names no chamber refuses -fill, and a fraction outside (0, 0.64] is refused,
#     each with a non-zero exit and a message naming the option.
set -o pipefail   # not -u: StudyFunctions reads unset variables such as SOFTGRAIN_TEST
project="$1"
. "$project/etc/bashrc"
. "$project/tutorials/studies/StudyFunctions"
fail() { echo "FAIL  $1"; exit 1; }

studyFillChambers="chamber1 chamber2"
studyOptions -study -fill 0.5
[ "$(fillHeader)" = " system/packParticlesDict:chamber1/solidFraction system/packParticlesDict:chamber2/solidFraction" ] ||
    fail "fillHeader: '$(fillHeader)'"
[ "$(fillColumns)" = " 0.5 0.5" ] || fail "fillColumns: '$(fillColumns)'"
echo "ok    -fill 0.5: header '$(fillHeader)', columns '$(fillColumns)'"
studyOptions -study
[ -z "$(fillHeader)$(fillColumns)" ] || fail "columns without -fill: '$(fillHeader)$(fillColumns)'"
echo "ok    no -fill: no columns"

refused() { # description, expected text, options...
    local what="$1" text="$2"; shift 2
    local out
    out=$( (studyOptions "$@") 2>&1 ) && fail "$what: accepted"
    grep -q -- "$text" <<< "$out" || fail "$what: no '$text' in: $out"
    echo "ok    $what refused: $out"
}
refused "-fill 0.7" "expected a solid fraction in (0, 0.64]" -fill 0.7
refused "-fill word" "expected a solid fraction in (0, 0.64]" -fill dense
studyFillChambers=
refused "-fill in a study without chambers to fill" "-fill: this study keeps the template's fill" -fill 0.5
echo "studyFunctions: OK"
