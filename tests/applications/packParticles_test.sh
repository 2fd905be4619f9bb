#!/bin/bash
# packParticles end to end on a small dual-chamber finger (gripperMesh at the tutorial test's
# size): chamber 1 by count, chamber 2 by solid fraction. Checked from 0/particles itself, not
# from the utility's own summary:
#   - count: chamber 1 exactly the requested count; chamber 2 round(phi V / v) (docs/dem.md).
#   - solid fraction of chamber 2 (particle volume / cavity volume, V as printed by packParticles):
#     the request within half a particle's volume over V (the rounding to whole particles); the
#     printed summary agrees with the file to its 4 printed digits.
#   - overlap: largest particle-particle overlap below 5e-3 of the smaller radius. Reference: a
#     settled bed's Hertz overlap under the weight of ten particles above is about 1e-4 of a radius
#     (delta = (3 F / (4 E* sqrt R*))^(2/3)); the tolerance leaves room for what is still moving
#     at maxTime.
#   - the paper's reading (`count sameAs chamber2`, settled by compression without gravity):
#     chamber 1 holds exactly chamber 2's count; the printed jamming volume ratio is
#     0.64 / (the file's solid fraction); the loose bed stays spread over its chamber (no more
#     than 3/4 of it in the lower half along z: a bed at phi ~ 0.16 piled by gravity fills only
#     the lowest quarter); setDict -remove switches the chamber back to a solid fraction.
#   - refusals, before any work and with a non-zero exit: a count that does not fit the cavity
#     (above random close packing), and particles wider than the cavity; after the settling, a
#     chamber still compressed beyond a given settling/maxOverlap (more than fit at rest), which
#     without maxOverlap is a warning.
set -euo pipefail
project="$1" work="$2"
. "$project/etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
cp -r "$project/tutorials/shrinkage/dualChamber/system" "$project/tutorials/shrinkage/dualChamber/constant" "$work/"
cd "$work"
setDict -quiet -dict system/gripperMeshDict -entry L -set 0.048 > /dev/null
setDict -quiet -dict system/gripperMeshDict -entry elementSize -set 0.004 > /dev/null
gripperMesh > log.gripperMesh 2>&1 || { cat log.gripperMesh; exit 1; }

count1=120 phi2=0.3
# The dictionary, written whole: chamber 1 as given (by count here), chamber 2 by solid fraction,
# the tutorial's materials and a short settling (as the tutorial test).
writeDict() {
    cat > system/packParticlesDict <<DICT
FoamFile { format ascii; class dictionary; object packParticlesDict; }
chamber1 { material pmma; $1 seed 1; }
chamber2 { material pmma; diameter 0.006; solidFraction $phi2; seed 2; }
settling
{
    mode ${settlingMode:-gravity}; gravity (0 0 -9.81); insertionSolidFraction 0.25; growthTime 0.02;
    kineticEnergyPerParticle 1e-11; maxTime 0.05; timeStepFraction 0.2; ${2:-}
}
DICT
}
writeDict "diameter 0.004; count $count1;"
packParticles > log.packParticles 2>&1 || { cat log.packParticles; exit 1; }
cat log.packParticles

python3 - "$count1" "$phi2" <<'PY'
import math, re, sys
count1, phi2 = int(sys.argv[1]), float(sys.argv[2])
log = open("log.packParticles").read()
volume = {int(m.group(1)): float(m.group(2)) for m in re.finditer(r"^chamber(\d): cavity volume (\S+) m\^3", log, re.M)}
printed = {int(m.group(1)): (int(m.group(2)), float(m.group(3))) for m in
           re.finditer(r"^chamber(\d): (\d+) particles, solid fraction (\S+),", log, re.M)}
rows = open("0/particles").read().split("\n")
data = [l for l in rows if l.strip() and not l.startswith("#")]
n = int(data[0])
particles = [list(map(float, l.split())) for l in data[1:1 + n]]
assert len(particles) == n, "0/particles: %d rows for %d particles" % (len(particles), n)
bad = []
def check(ok, message):
    print(("ok    " if ok else "FAIL  ") + message)
    if not ok:
        bad.append(message)
by = {c: [p for p in particles if int(p[0]) == c] for c in (1, 2)}
radius2 = by[2][0][2] if by[2] else 0.0
expected2 = round(phi2 * volume[2] / (4.0 / 3.0 * math.pi * radius2 ** 3)) if radius2 else -1
check(len(by[1]) == count1, "chamber1 count %d, requested %d" % (len(by[1]), count1))
check(len(by[2]) == expected2, "chamber2 count %d, round(phi V / v) = %d" % (len(by[2]), expected2))
for c in (1, 2):
    fraction = sum(4.0 / 3.0 * math.pi * p[2] ** 3 for p in by[c]) / volume[c]
    check(abs(printed[c][1] - fraction) < 1e-4 and printed[c][0] == len(by[c]),
          "chamber%d printed %d particles, fraction %.4f; file %d, %.6f" % (c, printed[c][0], printed[c][1], len(by[c]), fraction))
    if c == 2:
        halfParticle = 0.5 * 4.0 / 3.0 * math.pi * radius2 ** 3 / volume[2]
        check(abs(fraction - phi2) <= halfParticle,
              "chamber2 solid fraction %.5f, requested %.5f, tolerance %.5f" % (fraction, phi2, halfParticle))
# Largest overlap over all pairs (cell list on the largest diameter).
largest, where = 0.0, None
cell = 2.0 * max(p[2] for p in particles)
cells = {}
for i, p in enumerate(particles):
    cells.setdefault(tuple(int(math.floor(v / cell)) for v in p[4:7]), []).append(i)
for (a, b, c), members in cells.items():
    for da in (-1, 0, 1):
        for db in (-1, 0, 1):
            for dc in (-1, 0, 1):
                for j in cells.get((a + da, b + db, c + dc), []):
                    for i in members:
                        if j <= i:
                            continue
                        p, q = particles[i], particles[j]
                        overlap = p[2] + q[2] - math.dist(p[4:7], q[4:7])
                        ratio = overlap / min(p[2], q[2])
                        if ratio > largest:
                            largest, where = ratio, (i, j)
check(largest < 5e-3, "largest overlap %.3e of the smaller radius (particles %s), tolerance 5e-3" % (largest, where))
sys.exit(1 if bad else 0)
PY

# Requests that cannot be met fail before any work, naming the chamber, with a non-zero exit.
refuse() { # name, chamber 1's entries, expected text
    writeDict "$2"
    rm -rf 0
    if packParticles > "log.refuse.$1" 2>&1; then echo "FAIL  $1: packParticles accepted it"; cat "log.refuse.$1"; exit 1; fi
    grep -q "$3" "log.refuse.$1" || { echo "FAIL  $1: no '$3' in the message"; cat "log.refuse.$1"; exit 1; }
    grep -q "chamber1" "log.refuse.$1" || { echo "FAIL  $1: the message does not name chamber1"; cat "log.refuse.$1"; exit 1; }
    if grep -q "Settled\|Wrote" "log.refuse.$1" || [ -e 0/particles ]; then echo "FAIL  $1: work was done"; exit 1; fi
    echo "ok    $1 refused: $(grep -m1 "random close\|fit" "log.refuse.$1")"
}
refuse tooMany "diameter 0.004; count 100000;" "random close packing"
refuse tooWide "diameter 0.03; count 10;" "do not fit"
refuse sameAsMissing "diameter 0.004; count sameAs chamber7;" "no such chamber in this dictionary; valid: chamber2"
refuse sameAsItself "diameter 0.004; count sameAs chamber1;" "cannot take its count from itself"

# The paper's reading: as many 4 mm particles in chamber 1 as chamber 2 holds of 6 mm at 0.55
# (a solid fraction 1.5^3 = 3.4 times lower), settled without gravity.
phi2=0.55 settlingMode=compression writeDict "diameter 0.004; count sameAs chamber2;"
rm -rf 0
packParticles > log.sameAs 2>&1 || { cat log.sameAs; exit 1; }
grep -q "^chamber1: .* particles of diameter 0.004 .*(pmma by count, as many as chamber2)" log.sameAs ||
    { echo "FAIL  sameAs: no 'by count, as many as chamber2' line"; cat log.sameAs; exit 1; }
python3 - <<'PY'
import math, re, sys
log = open("log.sameAs").read()
volume = {int(m.group(1)): float(m.group(2)) for m in re.finditer(r"^chamber(\d): cavity volume (\S+) m\^3", log, re.M)}
jams = {int(m.group(1)): float(m.group(2)) for m in re.finditer(r"^chamber(\d): solid fraction \S+, the bed jams at J = (\S+)", log, re.M)}
data = [l for l in open("0/particles").read().split("\n") if l.strip() and not l.startswith("#")]
particles = [list(map(float, l.split())) for l in data[1:1 + int(data[0])]]
by = {c: [p for p in particles if int(p[0]) == c] for c in (1, 2)}
bad = []
def check(ok, message):
    print(("ok    " if ok else "FAIL  ") + message)
    if not ok:
        bad.append(message)
check(len(by[1]) == len(by[2]) and len(by[1]) > 0, "sameAs: chamber1 %d particles, chamber2 %d" % (len(by[1]), len(by[2])))
for c in (1, 2):
    fraction = sum(4.0 / 3.0 * math.pi * p[2] ** 3 for p in by[c]) / volume[c]
    check(abs(jams.get(c, 0.0) - 0.64 / fraction) < 2e-3 * 0.64 / fraction,
          "sameAs: chamber%d jams at J = %s printed, 0.64 / %.5f = %.4f" % (c, jams.get(c), fraction, 0.64 / fraction))
# Spread along the finger (z): the cavity's z range from the particles' own extremes.
z = [p[6] for p in by[1]]
low, high = min(z), max(z)
lowerHalf = sum(1 for v in z if v < 0.5 * (low + high)) / len(z)
check(lowerHalf <= 0.75 and high - low > 0.6 * 0.048,
      "sameAs: loose bed spread over %.1f mm of the 48 mm finger, %.0f %% in the lower half (at most 75 %%)" %
      (1e3 * (high - low), 100 * lowerHalf))
sys.exit(1 if bad else 0)
PY

# setDict -remove switches chamber 1 back to the equal-fraction reading; removing a missing entry fails.
setDict -quiet -dict system/packParticlesDict -entry chamber1/count -remove > /dev/null
setDict -quiet -dict system/packParticlesDict -entry chamber1/solidFraction -set 0.3 > /dev/null
if setDict -quiet -dict system/packParticlesDict -entry chamber1/count > /dev/null 2>&1; then
    echo "FAIL  setDict -remove: chamber1/count still there"; exit 1; fi
if setDict -dict system/packParticlesDict -entry chamber1/count -remove > log.remove 2>&1; then
    echo "FAIL  setDict -remove of a missing entry succeeded"; exit 1; fi
grep -q "no such entry to remove" log.remove || { echo "FAIL  setDict -remove: message"; cat log.remove; exit 1; }
echo "ok    setDict -remove: chamber1 now by solidFraction $(setDict -quiet -dict system/packParticlesDict -entry chamber1/solidFraction)"

# A chamber that settles still compressed holds more particles than fit at rest: 8 mm spheres at
# 0.55 in the 20 mm chamber (the diameterRatio study's beta = 2) jam with overlaps of about 5 % of
# a radius. Without settling/maxOverlap it is a warning naming chamber 1's request (line 2) and the
# bed is written; with maxOverlap 0.03 it fails after the settling, with a fraction below the
# request that fits, and writes nothing.
writeDict "diameter 0.008; solidFraction 0.55;"
rm -rf 0
packParticles > log.overfilled 2>&1 || { echo "FAIL  overfilled: refused without maxOverlap"; cat log.overfilled; exit 1; }
grep -q "^Warning: ./system/packParticlesDict:2: keyword 'solidFraction': the settled bed is still compressed" log.overfilled ||
    { echo "FAIL  overfilled: no warning pointing at chamber1's solidFraction"; cat log.overfilled; exit 1; }
[ -e 0/particles ] || { echo "FAIL  overfilled: 0/particles not written after a warning"; exit 1; }
echo "ok    overfilled: warned, $(grep -o 'largest overlap [0-9.e-]* of a radius between particles' log.overfilled)"
writeDict "diameter 0.008; solidFraction 0.55;" "maxOverlap 0.03;"
rm -rf 0
if packParticles > log.refuse.overfilled 2>&1; then echo "FAIL  overfilled: packParticles accepted it"; cat log.refuse.overfilled; exit 1; fi
grep -q "packParticlesDict:2: keyword 'solidFraction': the settled bed is still compressed" log.refuse.overfilled ||
    { echo "FAIL  overfilled: the message does not point at chamber1's solidFraction"; cat log.refuse.overfilled; exit 1; }
[ -e 0/particles ] && { echo "FAIL  overfilled: 0/particles was written"; exit 1; }
atRest=$(sed -n 's/.*would leave a solid fraction of \([0-9.]*\).*/\1/p' log.refuse.overfilled)
awk -v f="$atRest" 'BEGIN { exit !(f > 0.3 && f < 0.55) }' ||
    { echo "FAIL  overfilled: the fraction that fits ('$atRest') is not below the request"; exit 1; }
echo "ok    overfilled refused with maxOverlap 0.03; at least $atRest fits at rest"
echo "packParticles: OK"
