#!/bin/bash
# tutorials/studies/StudyFunctions, the option that sets the fill (diameterRatio -fill PHI):
#   - with studyFillChambers set, -fill 0.5 adds one solidFraction column per chamber to the
#     sweep table's header and rows, and nothing without -fill;
#   - -packings 3 names each variant's packings (V, V_p2, V_p3) and gives packing k the
#     template's seeds (1 and 2 in tutorials/shrinkage/dualChamber) plus 10 (k - 1), in one seed
#     column per chamber; one packing adds no column;
#   - -reading: equalCount (the default) sets -fill on chamber 2 alone, equalFraction on both;
#     readingTemplate hands the template itself in its own reading and a copy put in the other
#     (chamber 1 at chamber 2's fraction, its count removed); an unknown reading, or the other
#     reading in a study fixed to one (studyFixedReading), is refused;
#   - a study that names no chamber refuses -fill and -packings, and a fraction outside (0, 0.64]
#     or a packing count that is not a whole number from 1 to 99 is refused, each with a non-zero
#     exit and a message naming the option;
#   - an unknown option is refused with the list of valid ones, less those the study refuses
#     itself (studyRefusedOptions: meshPairs' -fill and -slurm);
#   - -slurm (the length study at full resolution): sets up the 12 variants and writes
#     sweep/sweep.slurm, a job array of 12 tasks that is valid bash and equal to the one in the
#     tutorial (tutorials/studies/length/sweep.slurm), runs no variant and exits 0 saying how to
#     submit.
set -o pipefail   # not -u: StudyFunctions reads unset variables such as SOFTGRAIN_TEST
project="$1" work="$2"
. "$project/etc/bashrc"
. "$project/tutorials/studies/StudyFunctions"
fail() { echo "FAIL  $1"; exit 1; }

studyFillChambers="chamber1 chamber2"
studyOptions -study -fill 0.5 -reading equalFraction
[ "$(fillHeader)" = " system/packParticlesDict:chamber1/solidFraction system/packParticlesDict:chamber2/solidFraction" ] ||
    fail "fillHeader: '$(fillHeader)'"
[ "$(fillColumns)" = " 0.5 0.5" ] || fail "fillColumns: '$(fillColumns)'"
echo "ok    -fill 0.5 -reading equalFraction: header '$(fillHeader)', columns '$(fillColumns)'"
# The paper's reading (the default): chamber 1 follows chamber 2 by count, so only chamber 2's fraction is set.
studyOptions -study -fill 0.5
[ "$studyReading" = equalCount ] || fail "default reading '$studyReading', expected equalCount"
[ "$(fillHeader)" = " system/packParticlesDict:chamber2/solidFraction" ] && [ "$(fillColumns)" = " 0.5" ] ||
    fail "equalCount fillHeader: '$(fillHeader)' '$(fillColumns)'"
echo "ok    -fill 0.5 (equalCount): header '$(fillHeader)', columns '$(fillColumns)'"
studyOptions -study
[ -z "$(fillHeader)$(fillColumns)" ] || fail "columns without -fill: '$(fillHeader)$(fillColumns)'"
echo "ok    no -fill: no columns"

template="$project/tutorials/shrinkage/dualChamber"
studyOptions -study -packings 3
[ "$(packingNames beta1.5 | tr '\n' ' ')" = "beta1.5 beta1.5_p2 beta1.5_p3 " ] || fail "packingNames: '$(packingNames beta1.5)'"
[ "$(packingHeader)" = " system/packParticlesDict:chamber1/seed system/packParticlesDict:chamber2/seed" ] ||
    fail "packingHeader: '$(packingHeader)'"
[ "$(packingColumns 1 "$template")" = " 1 2" ] || fail "packingColumns 1: '$(packingColumns 1 "$template")'"
[ "$(packingColumns 3 "$template")" = " 21 22" ] || fail "packingColumns 3: '$(packingColumns 3 "$template")'"
echo "ok    -packings 3: $(packingNames beta1.5 | tr '\n' ' ')seeds '$(packingColumns 1 "$template")' '$(packingColumns 2 "$template")' '$(packingColumns 3 "$template")'"
studyOptions -study
[ "$(packingNames beta1)" = "beta1" ] && [ -z "$(packingHeader)$(packingColumns 1 "$template")" ] ||
    fail "one packing: '$(packingNames beta1)' '$(packingHeader)$(packingColumns 1 "$template")'"
echo "ok    one packing: the variant alone, no columns"

# readingTemplate: the template itself in its own reading (equalCount); in the other, a copy in
# template.equalFraction/ whose chamber 1 is at chamber 2's solid fraction, with no count left.
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
studyOptions -study
[ "$(readingTemplate "$template")" = "$template" ] || fail "readingTemplate equalCount: '$(readingTemplate "$template")'"
studyOptions -study -reading equalFraction
copy=$(readingTemplate "$template") || fail "readingTemplate equalFraction failed"
[ "$copy" = "$work/template.equalFraction/shrinkage/dualChamber" ] || fail "readingTemplate equalFraction: '$copy'"
phi1=$(setDict -quiet -case "$copy" -dict system/packParticlesDict -entry chamber1/solidFraction)
[ "$phi1" = "$(setDict -quiet -case "$template" -dict system/packParticlesDict -entry chamber2/solidFraction)" ] ||
    fail "readingTemplate equalFraction: chamber1 solidFraction '$phi1'"
setDict -quiet -case "$copy" -dict system/packParticlesDict -entry chamber1/count > /dev/null 2>&1 &&
    fail "readingTemplate equalFraction: chamber1 still has a count"
grep -q "fill reading equalFraction" log.study || fail "readingTemplate: log.study does not name the reading"
echo "ok    readingTemplate: the template in equalCount, $copy (chamber1 solidFraction $phi1) in equalFraction"
for single in vacuum/singleChamber pneumatic/dualChamber; do   # one filled chamber; no particles
    [ "$(readingTemplate "$project/tutorials/$single")" = "$project/tutorials/$single" ] ||
        fail "readingTemplate $single: '$(readingTemplate "$project/tutorials/$single")', expected the template itself"
done
echo "ok    readingTemplate: the single-chamber and the empty finger are their own templates in either reading"
cd - > /dev/null || exit 1

refused() { # description, expected text, options...
    local what="$1" text="$2"; shift 2
    local out
    out=$( (studyOptions "$@") 2>&1 ) && fail "$what: accepted"
    grep -q -- "$text" <<< "$out" || fail "$what: no '$text' in: $out"
    echo "ok    $what refused: $out"
}
refused "-fill 0.7" "expected a solid fraction in (0, 0.64]" -fill 0.7
refused "-fill word" "expected a solid fraction in (0, 0.64]" -fill dense
refused "-packings 0" "expected a whole number of packings from 1 to 99" -packings 0
refused "-packings 2.5" "expected a whole number of packings from 1 to 99" -packings 2.5
refused "-reading bogus" "expected equalCount or equalFraction" -reading bogus
studyFixedReading=equalFraction
refused "-reading equalCount in an equalFraction study" "made in the equalFraction reading only" -reading equalCount
studyFixedReading=
studyFillChambers=
refused "-fill in a study without chambers to fill" "-fill: this study keeps the template's fill" -fill 0.5
refused "-packings in a study without chambers to fill" "-packings: this study keeps the template's packing" -packings 2
studyFillChambers="chamber1 chamber2"
studyRefusedOptions="-fill -slurm"
out=$( (studyOptions -bogus) 2>&1 ) && fail "-bogus: accepted"
grep -q -- "valid: -study .* -collect -reading R -packings N -help$" <<< "$out" || fail "-bogus with -fill and -slurm refused: the valid list is: $out"
studyRefusedOptions=
out=$( (studyOptions -bogus) 2>&1 ) && fail "-bogus: accepted"
grep -q -- "-collect -slurm -reading R -fill PHI -packings N -help$" <<< "$out" || fail "-bogus: the valid list is: $out"
studyFillChambers=
echo "ok    an unknown option lists the valid ones, without those the study refuses (studyRefusedOptions)"

rm -rf "$work" && mkdir -p "$work" && cp -r "$project/tutorials/studies/length" "$work/"
out=$(cd "$work/length" && env -u SOFTGRAIN_TEST ./Allrun -slurm 2>&1) || fail "length -slurm: exit $?: $out"
grep -q "(cd sweep && sbatch sweep.slurm)" <<< "$out" || fail "length -slurm: no submit line in: $out"
bash -n "$work/length/sweep/sweep.slurm" || fail "length -slurm: sweep.slurm is not valid bash"
grep -q "^#SBATCH --array=1-12$" "$work/length/sweep/sweep.slurm" || fail "length -slurm: not an array of 12 tasks"
diff "$project/tutorials/studies/length/sweep.slurm" "$work/length/sweep/sweep.slurm" ||
    fail "length -slurm: the script differs from the tutorial's sweep.slurm (regenerate it: ./Allrun -slurm)"
[ "$(cat "$work/length/sweep/variants" | tr '\n' ' ')" = "L448 L408 L368 L328 L288 L248 L208 L168 L128 L88 L48 L28 " ] ||
    fail "length -slurm: variants $(cat "$work/length/sweep/variants" | tr '\n' ' ')"
[ "$(setDict -quiet -case "$work/length/sweep/L448" -dict system/gripperMeshDict -entry L)" = 0.448 ] || fail "length -slurm: L448 not set up"
ls "$work"/length/sweep/*/log.demFemSolver 2> /dev/null && fail "length -slurm: a variant ran"
echo "ok    -slurm: 12 variants set up, sweep/sweep.slurm as in the tutorial, nothing run"

# diameterRatio/mirrorPacking: x reflected about the middle of the mesh's x range, v_x, w_y, w_z
# negated, chambers swapped; every other column as it was.
mkdir -p "$work/packed/0" "$work/packed/constant" "$work/packed/system"
printf '$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n0 1 0 2\n1\n2\n0 0 0\n0.046 0.04 -0.1\n$EndNodes\n' > "$work/packed/constant/membrane.msh"
printf '# softgrain particles 1\n# columns\n2\n1 0 0.002 4e-05 0.004 0.01 -0.05 0.1 0.2 0.3 1 2 3\n2 0 0.002 4e-05 0.03 0.02 -0.06 -0.1 0 0 0 0 -1\n' > "$work/packed/0/particles"
"$project/tutorials/studies/diameterRatio/mirrorPacking" "$work/packed" "$work/mirrored" > /dev/null || fail "mirrorPacking: exit $?"
printf '2 0 0.002 4e-05 0.042 0.01 -0.05 -0.1 0.2 0.3 1 -2 -3\n1 0 0.002 4e-05 0.016 0.02 -0.06 0.1 0 0 0 0 1\n' > "$work/expected"
paste -d' ' <(sed -n '4,5p' "$work/mirrored/0/particles") "$work/expected" |
    awk '{ if (NF != 26) bad = 1; for (i = 1; i <= 13; ++i) { d = $i - $(i + 13); if (d > 1e-12 || d < -1e-12) bad = 1 } } END { exit bad }' ||
    fail "mirrorPacking: $(sed -n '4,5p' "$work/mirrored/0/particles" | tr '\n' '|')"
"$project/tutorials/studies/diameterRatio/mirrorPacking" "$work/packed" "$work/mirrored" 2> /dev/null && fail "mirrorPacking overwrote its output"
"$project/tutorials/studies/diameterRatio/mirrorPacking" "$work/packed" 2> /dev/null && fail "mirrorPacking accepted one argument"
echo "ok    mirrorPacking: reflected about x = 0.023 m, chambers swapped"
echo "studyFunctions: OK"
