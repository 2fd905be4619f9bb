#!/usr/bin/python3
"""Catalogue of bad inputs: every row runs a real application on a small broken case.

Each case copies a small base case (the dualChamber tutorial's dictionaries with a coarse mesh,
elementSize 0.008 and L 0.048, and a few particles written by hand into 0/particles), breaks one
thing, runs one application and checks that
  1. it exits with the expected non-zero status (1 for an input error) and not from a signal
     (a crash: SIGSEGV, SIGABRT, ...) -- a crash or a clean exit both fail the case;
  2. it finishes within the case time limit (a hang fails; ctest's TIMEOUT is the outer guard);
  3. its error message names the file (and the line, where the fault sits on one), the keyword,
     and what was expected or the valid choices (the 'expect' fragments of the row).

In a build with -DSOFTGRAIN_SANITIZE=ON the same cases also fail on any AddressSanitizer,
LeakSanitizer or UndefinedBehaviorSanitizer report on stderr.

Usage (ctest runs these; see CMakeLists.txt):
  reliability.py --app NAME=PATH ... setup BASE        make the base case (fixture)
  reliability.py --app NAME=PATH ... run BASE WORK ID  run one case
  reliability.py list                                  the case ids, one a line
  reliability.py --app NAME=PATH ... doc BASE WORK     run every case, print docs/errors.md
"""
import math
import os
import re
import shutil
import signal
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

HERE = Path(__file__).resolve().parent
SOURCE = HERE.parent.parent
TUTORIAL = SOURCE / "tutorials" / "shrinkage" / "dualChamber"
CASE_TIME_LIMIT = 60  # s: every case fails at input checking, well below this

# The base geometry: the tutorial's finger, shortened and meshed coarsely.
T0, T1, T2, A1, A2, B, L = 0.002, 0.004, 0.002, 0.020, 0.020, 0.040, 0.048


# --------------------------------------------------------------------------------------------
# Editing a case
# --------------------------------------------------------------------------------------------

def read(case: Path, rel: str) -> str:
    return (case / rel).read_text()


def write(case: Path, rel: str, text: str) -> None:
    (case / rel).parent.mkdir(parents=True, exist_ok=True)
    (case / rel).write_text(text)


def set_value(rel: str, keyword: str, value: str, within: Optional[str] = None) -> Callable[[Path], None]:
    """Sets `keyword value;` on the first line holding the keyword (and `within`, if given)."""
    def edit(case: Path) -> None:
        lines = read(case, rel).split("\n")
        pattern = re.compile(r"(?<![A-Za-z0-9_])" + re.escape(keyword) + r"\s+[^;{}]*;")
        for i, line in enumerate(lines):
            if (within is None or within in line) and pattern.search(line):
                lines[i] = pattern.sub(lambda _: f"{keyword} {value};", line, count=1)
                write(case, rel, "\n".join(lines))
                return
        raise RuntimeError(f"test set-up: no '{keyword}' in {rel}")
    return edit


def rename_keyword(rel: str, old: str, new: str) -> Callable[[Path], None]:
    def edit(case: Path) -> None:
        text = read(case, rel)
        changed = re.sub(r"(?<![A-Za-z0-9_])" + re.escape(old) + r"(?=\s)", new, text, count=1)
        if changed == text:
            raise RuntimeError(f"test set-up: no '{old}' in {rel}")
        write(case, rel, changed)
    return edit


def replace_text(rel: str, old: str, new: str) -> Callable[[Path], None]:
    def edit(case: Path) -> None:
        text = read(case, rel)
        if old not in text:
            raise RuntimeError(f"test set-up: no '{old}' in {rel}")
        write(case, rel, text.replace(old, new, 1))
    return edit


def block_span(text: str, keyword: str) -> tuple[int, int]:
    """The span of `keyword { ... }` (nested braces counted) in a dictionary's text."""
    match = re.search(r"^\s*" + re.escape(keyword) + r"\s*\{", text, re.M)
    if not match:
        raise RuntimeError(f"test set-up: no sub-dictionary '{keyword}'")
    depth, at = 0, match.end() - 1
    for at in range(match.end() - 1, len(text)):
        depth += {"{": 1, "}": -1}.get(text[at], 0)
        if depth == 0:
            break
    return match.start(), at + 1


def replace_block(rel: str, keyword: str, new: str) -> Callable[[Path], None]:
    """Replaces the whole sub-dictionary `keyword { ... }` by `new`."""
    def edit(case: Path) -> None:
        text = read(case, rel)
        start, end = block_span(text, keyword)
        write(case, rel, text[:start] + "\n" + new + text[end:])
    return edit


def unclose_block(rel: str, keyword: str, mark: str) -> Callable[[Path], None]:
    """Deletes the closing brace of `keyword { ... }` and marks its opening line with a comment."""
    def edit(case: Path) -> None:
        text = read(case, rel)
        start, end = block_span(text, keyword)
        opening = text.index("{", start)
        write(case, rel, text[:opening + 1] + "   // " + mark + text[opening + 1:end - 1] + text[end:])
    return edit


def drop_semicolon(rel: str, keyword: str) -> Callable[[Path], None]:
    """Removes the ';' that ends the entry `keyword` (the first line starting with it)."""
    def edit(case: Path) -> None:
        lines = read(case, rel).split("\n")
        for i, line in enumerate(lines):
            if re.match(r"\s*" + re.escape(keyword) + r"\s", line) and ";" in line:
                lines[i] = line.replace(";", " ", 1)
                write(case, rel, "\n".join(lines))
                return
        raise RuntimeError(f"test set-up: no entry '{keyword}' in {rel}")
    return edit


def remove(rel: str) -> Callable[[Path], None]:
    def edit(case: Path) -> None:
        p = case / rel
        shutil.rmtree(p) if p.is_dir() else p.unlink()
    return edit


def empty(rel: str) -> Callable[[Path], None]:
    return lambda case: write(case, rel, "")


def truncate(rel: str, fraction: float) -> Callable[[Path], None]:
    def edit(case: Path) -> None:
        text = read(case, rel)
        write(case, rel, text[: int(len(text) * fraction)])
    return edit


def truncate_lines(rel: str, fraction: float) -> Callable[[Path], None]:
    def edit(case: Path) -> None:
        lines = read(case, rel).split("\n")
        write(case, rel, "\n".join(lines[: int(len(lines) * fraction)]) + "\n")
    return edit


def write_file(rel: str, text: str) -> Callable[[Path], None]:
    return lambda case: write(case, rel, text)


def particle_row(chamber: int, r: float, x: float, y: float, z: float, material: int = 0) -> str:
    mass = 1180.0 * 4.0 / 3.0 * math.pi * r ** 3
    return f"{chamber} {material} {r:.17g} {mass:.17g} {x:.17g} {y:.17g} {z:.17g} 0 0 0 0 0 0"


def particles_text(rows: list[str], count: Optional[int] = None) -> str:
    header = ("# softgrain particles 1\n"
              "# columns: chamber material radius[m] mass[kg] x y z[m] vx vy vz[m/s] wx wy wz[rad/s]\n")
    return header + f"{len(rows) if count is None else count}\n" + "".join(r + "\n" for r in rows)


def base_particles() -> list[str]:
    """Eight particles of radius 2 mm in each chamber's cavity, on a grid, none touching."""
    rows = []
    r = 0.002
    for chamber, x0 in ((1, T0), (2, T0 + A1 + T2)):
        for x in (x0 + 0.006, x0 + 0.014):
            for y in (T0 + 0.010, B - T0 - 0.010):
                for z in (-L + T1 + 0.010, -T1 - 0.010):
                    rows.append(particle_row(chamber, r, x, y, z))
    return rows


# --------------------------------------------------------------------------------------------
# The catalogue
# --------------------------------------------------------------------------------------------

@dataclass
class Case:
    id: str
    app: str
    what: str                               # the fault, in words (docs/errors.md)
    edits: list = field(default_factory=list)
    args: list = field(default_factory=list)
    file: Optional[str] = None              # the file the message must name ("command line" for options)
    line_of: Optional[str] = None           # regex of the line it must name, in the edited `file`
    keyword: Optional[str] = None           # the message must say "keyword '<keyword>'"
    expect: list = field(default_factory=list)   # fragments: what was expected / the valid choices
    absent: list = field(default_factory=list)   # fragments the message must not hold (a fault misattributed)
    status: int | tuple = 1                 # expected exit status(es) (1: input error)
    disabled: Optional[str] = None          # the defect that keeps this case from passing yet


MESH = "system/gripperMeshDict"
PACK = "system/packParticlesDict"
CONTROL = "system/controlDict"
MATERIALS = "constant/materialProperties"
CONTACT = "constant/contactProperties"
ACTUATION = "constant/actuationProperties"
MSH = "constant/membrane.msh"
PARTICLES = "0/particles"

CASES = [
    # ---- gripperMesh ----------------------------------------------------------------------
    Case("gripperMesh.missingDictionary", "gripperMesh", "system/gripperMeshDict does not exist",
         [remove(MESH)], file=MESH, expect=["cannot open dictionary file"]),
    Case("gripperMesh.emptyDictionary", "gripperMesh", "system/gripperMeshDict is empty",
         [empty(MESH)], file=MESH, expect=["empty"]),
    Case("gripperMesh.keywordTypo", "gripperMesh", "'elementSzie' for 'elementSize'",
         [rename_keyword(MESH, "elementSize", "elementSzie")], file=MESH, line_of=r"^elementSzie",
         keyword="elementSzie", expect=["did you mean 'elementSize'?", "Valid keywords here:"]),
    Case("gripperMesh.wrongType", "gripperMesh", "a word where a number belongs (a1 wide)",
         [set_value(MESH, "a1", "wide")], file=MESH, line_of=r"^a1\s", keyword="a1",
         expect=["expected a number, found 'wide'"]),
    Case("gripperMesh.negativeWall", "gripperMesh", "a negative wall thickness (t0 -0.002)",
         [set_value(MESH, "t0", "-0.002")], file=MESH, line_of=r"^t0\s", keyword="t0",
         expect=["expected a positive number, found -0.002"]),
    Case("gripperMesh.zeroElementSize", "gripperMesh", "elementSize 0",
         [set_value(MESH, "elementSize", "0")], file=MESH, line_of=r"^elementSize", keyword="elementSize",
         expect=["expected a positive number, found 0"]),
    Case("gripperMesh.unknownVariant", "gripperMesh", "an unknown variant name",
         [set_value(MESH, "variant", "tripleChamber")], file=MESH, line_of=r"^variant", keyword="variant",
         expect=["unknown choice 'tripleChamber'", "Valid choices: dualChamber, singleChamber"]),
    Case("gripperMesh.oneWallCell", "gripperMesh", "wallCells 1",
         [set_value(MESH, "wallCells", "1")], file=MESH, line_of=r"^wallCells", keyword="wallCells",
         expect=["expected at least 2 cells"]),
    Case("gripperMesh.cavityNarrowerThanElement", "gripperMesh", "a chamber narrower than elementSize (a1 0.004)",
         [set_value(MESH, "a1", "0.004")], file=MESH, line_of=r"^a1\s", keyword="a1",
         expect=["narrower than elementSize"]),
    Case("gripperMesh.missingSemicolon", "gripperMesh", "a forgotten ';'",
         [drop_semicolon(MESH, "a2")],
         file=MESH, line_of=r"^a2\s", keyword="a2", expect=["missing ';'"]),
    Case("gripperMesh.unknownOption", "gripperMesh", "an unknown command-line option (-cas)",
         args=["-cas", "."], file="command line", keyword="-cas",
         expect=["unknown option", "did you mean '-case'?", "Valid options: -case, -help"]),
    Case("gripperMesh.caseNotThere", "gripperMesh", "-case names a directory that does not exist",
         args=["-case", "doesNotExist"], keyword="-case", expect=["is not a directory"]),

    # ---- packParticles ----------------------------------------------------------------------
    Case("packParticles.missingDictionary", "packParticles", "system/packParticlesDict does not exist",
         [remove(PACK)], file=PACK, expect=["cannot open dictionary file"]),
    Case("packParticles.emptyDictionary", "packParticles", "system/packParticlesDict is empty",
         [empty(PACK)], file=PACK, keyword="chamber1", expect=["expected at least one chamber<N> sub-dictionary"]),
    Case("packParticles.keywordTypo", "packParticles", "'seeed' for 'seed'",
         [rename_keyword(PACK, "seed", "seeed")], file=PACK, line_of=r"^\s*seeed", keyword="seeed",
         expect=["did you mean 'seed'?"]),
    Case("packParticles.solidFractionTypo", "packParticles", "'solidFracton' for 'solidFraction'",
         [rename_keyword(PACK, "solidFraction", "solidFracton")], file=PACK, line_of=r"^\s*solidFracton",
         keyword="solidFracton", expect=["did you mean 'solidFraction'?"]),
    Case("packParticles.aboveRandomClosePacking", "packParticles", "solidFraction 0.7 (above random close packing)",
         [set_value(PACK, "solidFraction", "0.7")], file=PACK, line_of=r"^\s*solidFraction\s", keyword="solidFraction",
         expect=["above random close packing (0.64)"]),
    Case("packParticles.countOverfills", "packParticles", "a count that cannot fit (count 20000 of 4 mm)",
         [set_value(PACK, "count", "20000")],
         file=PACK, keyword="chamber1", expect=["above random close packing", "do not fit"]),
    Case("packParticles.particlesWiderThanChamber", "packParticles", "diameter 0.025 in a 20 mm chamber",
         [set_value(PACK, "diameter", "0.025")], file=PACK, keyword="chamber1",
         expect=["do not fit a cavity whose narrowest extent is 0.02 m"]),
    Case("packParticles.negativeDiameter", "packParticles", "diameter -0.004",
         [set_value(PACK, "diameter", "-0.004")], file=PACK, line_of=r"^\s*diameter\s", keyword="diameter",
         expect=["expected a positive number"]),
    Case("packParticles.unknownMaterial", "packParticles", "a particle material that is not in materialProperties",
         [set_value(PACK, "material", "steel")], file=PACK, line_of=r"^\s*material\s", keyword="material",
         expect=["unknown choice 'steel'", "Valid choices: pmma"]),
    Case("packParticles.unknownSettlingMode", "packParticles", "settling mode 'vibration'",
         [set_value(PACK, "mode", "vibration")], file=PACK, line_of=r"^\s*mode", keyword="mode",
         expect=["Valid choices: compression, gravity"]),
    Case("packParticles.particlePoissonAtHalf", "packParticles", "particle poissonRatio 0.5",
         [set_value(MATERIALS, "poissonRatio", "0.5", within="pmma")], file=MATERIALS, line_of=r"pmma",
         keyword="poissonRatio", expect=["expected a number in (-1, 0.5)"]),
    Case("packParticles.missingMesh", "packParticles", "constant/membrane.msh does not exist",
         [remove(MSH)], file=MSH, expect=["cannot open mesh file (run gripperMesh first?)"]),
    Case("packParticles.truncatedMesh", "packParticles", "constant/membrane.msh cut in half, mid-line",
         [truncate(MSH, 0.5)], file=MSH, expect=["truncated?"]),
    Case("packParticles.truncatedMeshAtLineEnd", "packParticles", "constant/membrane.msh cut after a whole line",
         [truncate_lines(MSH, 0.7)], file=MSH, expect=["unexpected end of file (truncated?)"]),
    Case("packParticles.notAMesh", "packParticles", "constant/membrane.msh holds something else",
         [write_file(MSH, "this is not a mesh\n")], file=MSH, expect=["no $MeshFormat section"]),
    Case("packParticles.meshWithoutChamberGroup", "packParticles", "the mesh has no physical group chamber2",
         [replace_text(MSH, '"chamber2"', '"cavity2"')], file=MSH,
         expect=["the mesh has no physical group 'chamber2'", "it has:"]),

    # ---- demFemSolver -----------------------------------------------------------------------
    Case("demFemSolver.missingControlDict", "demFemSolver", "system/controlDict does not exist",
         [remove(CONTROL)], file=CONTROL, expect=["cannot open dictionary file"]),
    Case("demFemSolver.emptyControlDict", "demFemSolver", "system/controlDict is empty",
         [empty(CONTROL)], file=CONTROL, keyword="endTime", expect=["missing in the top level"]),
    Case("demFemSolver.requiredKeywordTypo", "demFemSolver", "'writeIntervall' for 'writeInterval'",
         [rename_keyword(CONTROL, "writeInterval", "writeIntervall")], file=CONTROL, line_of=r"^writeIntervall",
         keyword="writeInterval", expect=["missing in the top level", "found 'writeIntervall'", "a typo?"]),
    Case("demFemSolver.optionalKeywordTypo", "demFemSolver", "'gravty' for 'gravity'",
         [rename_keyword(CONTROL, "gravity", "gravty")], file=CONTROL, line_of=r"^gravty", keyword="gravty",
         expect=["did you mean 'gravity'?"]),
    Case("demFemSolver.wrongType", "demFemSolver", "endTime 'long'",
         [set_value(CONTROL, "endTime", "long")], file=CONTROL, line_of=r"^endTime", keyword="endTime",
         expect=["expected a number, found 'long'"]),
    Case("demFemSolver.wrongVector", "demFemSolver", "gravity with two components",
         [set_value(CONTROL, "gravity", "(0 0)")], file=CONTROL, line_of=r"^gravity", keyword="gravity",
         expect=["expected a vector (x y z)"]),
    Case("demFemSolver.zeroEndTime", "demFemSolver", "endTime 0",
         [set_value(CONTROL, "endTime", "0")], file=CONTROL, line_of=r"^endTime", keyword="endTime",
         expect=["expected a positive number, found 0"]),
    Case("demFemSolver.membranePoissonAtHalf", "demFemSolver", "membrane poissonRatio 0.5 (incompressible)",
         [set_value(MATERIALS, "poissonRatio", "0.5", within="neoHookean")], file=MATERIALS,
         line_of=r"neoHookean\s*\{", keyword="poissonRatio", expect=["expected a number in (-1, 0.5)"]),
    Case("demFemSolver.particlePoissonAbove", "demFemSolver", "particle poissonRatio 0.6",
         [set_value(MATERIALS, "poissonRatio", "0.6", within="pmma")], file=MATERIALS, line_of=r"pmma",
         keyword="poissonRatio", expect=["expected a number in (-1, 0.5)"]),
    Case("demFemSolver.negativeShearModulus", "demFemSolver", "membrane shearModulus -48100",
         [set_value(MATERIALS, "shearModulus", "-48100")], file=MATERIALS, line_of=r"shearModulus",
         keyword="shearModulus", expect=["expected a positive number"]),
    Case("demFemSolver.zeroMembraneDensity", "demFemSolver", "membrane density 0",
         [set_value(MATERIALS, "density", "0", within="950")], file=MATERIALS, line_of=r"^\s*density\s+0;",
         keyword="density", expect=["expected a positive number, found 0"]),
    Case("demFemSolver.negativeParticleModulus", "demFemSolver", "particle youngsModulus -2.91e9",
         [set_value(MATERIALS, "youngsModulus", "-2.91e9", within="pmma")], file=MATERIALS, line_of=r"pmma",
         keyword="youngsModulus", expect=["expected a positive number"]),
    Case("demFemSolver.unknownMembraneModel", "demFemSolver", "membrane model 'mooneyRivlin'",
         [set_value(MATERIALS, "model", "mooneyRivlin")], file=MATERIALS, line_of=r"^\s*model", keyword="model",
         expect=["unknown choice 'mooneyRivlin'", "Valid choices: neoHookean, stVenantKirchhoff"]),
    Case("demFemSolver.unknownFormulation", "demFemSolver", "element formulation 'fbar' (case)",
         [set_value(MATERIALS, "formulation", "fbar")], file=MATERIALS, line_of=r"^\s*formulation",
         keyword="formulation", expect=["did you mean 'fBar'?", "Valid choices:"]),
    Case("demFemSolver.unknownBesideConstraints", "demFemSolver", "selectiveMassBesideConstraints 'clamped'",
         [set_value(CONTROL, "selectiveMassBesideConstraints", "clamped")], file=CONTROL,
         line_of=r"^\s*selectiveMassBesideConstraints", keyword="selectiveMassBesideConstraints",
         expect=["unknown choice 'clamped'", "Valid choices: boardMotion, lumped, scaled"]),
    Case("demFemSolver.besideConstraintsNeedsReciprocal", "demFemSolver",
         "selectiveMassBesideConstraints scaled with the consistent mass",
         [set_value(CONTROL, "selectiveMassBesideConstraints", "scaled"), set_value(CONTROL, "selectiveMassMethod", "consistent")],
         file=CONTROL, line_of=r"^\s*selectiveMassBesideConstraints", keyword="selectiveMassBesideConstraints",
         expect=["scaled needs selectiveMassMethod reciprocal"]),
    Case("demFemSolver.unknownContactModel", "demFemSolver", "normalModel 'hooke'",
         [set_value(CONTACT, "normalModel", "hooke")], file=CONTACT, line_of=r"^normalModel",
         keyword="normalModel", expect=["unknown choice 'hooke'", "Valid choices: hertz"]),
    Case("demFemSolver.restitutionAboveOne", "demFemSolver", "restitution 1.5",
         [set_value(CONTACT, "restitution", "1.5", within="{")], file=CONTACT, line_of=r"^restitution\s*\{",
         keyword="restitution", expect=["expected a coefficient of restitution in (0, 1]"]),
    Case("demFemSolver.unknownActuation", "demFemSolver", "actuation 'heating'",
         [set_value(ACTUATION, "actuation", "heating")], file=ACTUATION, line_of=r"^actuation\s",
         keyword="actuation", expect=["Valid choices: expansion, pneumatic, shrinkage, vacuum"]),
    Case("demFemSolver.missingStartTime", "demFemSolver", "startTime 0.5, which has no time directory",
         [set_value(CONTROL, "startTime", "0.5")], file=CONTROL, line_of=r"^startTime", keyword="startTime",
         expect=["no time directory '0.5'; available: 0"]),
    Case("demFemSolver.missingStartTimeAny", "demFemSolver", "startTime 0.5, which has no time directory",
         [set_value(CONTROL, "startTime", "0.5")], expect=["no time directory '0.5'", "available: 0"]),
    Case("demFemSolver.latestTimeWithoutTimes", "demFemSolver", "-latestTime in a case with no time directory",
         [remove("0")], args=["-latestTime"], keyword="startFrom", expect=["no time directory to start from"]),
    Case("demFemSolver.overExistingResults", "demFemSolver", "a second run from 0 over a case with a later time directory 0.001",
         [lambda c: shutil.copytree(c / "0", c / "0.001")], keyword="-overwrite",
         expect=["would overwrite the 1 time directory later than 0 (0.001)", "Give -overwrite", "-latestTime", "move them away"]),
    Case("demFemSolver.unstableFixedStep", "demFemSolver",
         "timeStep { mode fixed; demTimeStep 1e-4; } (above the membrane's stable step)",
         [replace_block(CONTROL, "timeStep", "timeStep { mode fixed; demTimeStep 1e-4; }")],
         status=1, expect=["above the membrane's critical step"]),
    Case("demFemSolver.unstableFixedStepLocated", "demFemSolver",
         "timeStep { mode fixed; demTimeStep 1e-4; }: located at controlDict, exit 1",
         [replace_block(CONTROL, "timeStep", "timeStep { mode fixed; demTimeStep 1e-4; }")],
         file=CONTROL, line_of=r"demTimeStep", keyword="demTimeStep", expect=["above the membrane's critical step"]),
    Case("demFemSolver.fixedStepOtherFault", "demFemSolver",
         "a fixed, stable time step and pneumatic actuation of chamber 2, whose face group the mesh lacks: the fault named, not the time step",
         [replace_block(CONTROL, "timeStep", "timeStep { mode fixed; demTimeStep 1e-8; }"),
          set_value(ACTUATION, "actuation", "pneumatic"),
          lambda c: write(c, ACTUATION, read(c, ACTUATION) + "\npneumatic { chamber 2; pressure 3000; law linear; }\n"),
          replace_text(MSH, '"chamber2"', '"cavity2"')],
         status=2, expect=["actuation chamber chamber2 is not in the mesh"], absent=["demTimeStep"]),
    Case("demFemSolver.missingParticles", "demFemSolver", "0/particles does not exist",
         [remove(PARTICLES)], file=PARTICLES, expect=["cannot open the particles file"]),
    Case("demFemSolver.particleRowTooShort", "demFemSolver", "a particle row with 12 of 13 numbers",
         [lambda c: write(c, PARTICLES, particles_text(base_particles()[:3] + [base_particles()[3].rsplit(" ", 1)[0]]))],
         file=PARTICLES, line_of=r"^(\S+ ){11}\S+$", expect=["expected 13 numbers"]),
    Case("demFemSolver.particleRowNotANumber", "demFemSolver", "a particle row with 'abc' in it",
         [lambda c: write(c, PARTICLES, particles_text(base_particles()[:2] + ["1 0 abc" + base_particles()[2][base_particles()[2].index(" ", 4):]]))],
         file=PARTICLES, line_of=r"abc", expect=["expected 13 numbers"]),
    Case("demFemSolver.particlesTruncated", "demFemSolver", "0/particles with fewer rows than its count",
         [lambda c: write(c, PARTICLES, particles_text(base_particles()[:5], count=16))],
         file=PARTICLES, expect=["unexpected end of file (truncated?)", "expected 16 rows"]),
    Case("demFemSolver.particleBadMaterial", "demFemSolver", "a particle of material index 3 (one material)",
         [lambda c: write(c, PARTICLES, particles_text(base_particles()[:1] + [particle_row(1, 0.002, 0.008, 0.02, -0.02, material=3)]))],
         file=PARTICLES, line_of=r"^1 3 ", expect=["the material index must be an integer from 0 to 0"]),
    Case("demFemSolver.particleNegativeRadius", "demFemSolver", "a particle of radius -0.002",
         [lambda c: write(c, PARTICLES, particles_text([particle_row(1, 0.002, 0.008, 0.02, -0.02).replace(" 0.002 ", " -0.002 ", 1)]))],
         file=PARTICLES, line_of=r"-0.002", expect=["radius and mass must be positive"]),
    Case("demFemSolver.particleFileHeader", "demFemSolver", "0/particles without its header line",
         [lambda c: write(c, PARTICLES, "16\n" + "".join(r + "\n" for r in base_particles()))],
         file=PARTICLES, expect=["expected the header '# softgrain particles 1'"]),
    Case("demFemSolver.particleOutsideCavity", "demFemSolver", "a particle outside every cavity (x = 0.1 m)",
         [lambda c: write(c, PARTICLES, particles_text(base_particles() + [particle_row(1, 0.002, 0.1, 0.02, -0.02)]))],
         file=PARTICLES, expect=["outside"]),
    Case("demFemSolver.particlesOverlapping", "demFemSolver", "two particles at the same place",
         [lambda c: write(c, PARTICLES, particles_text(base_particles() + [base_particles()[0]]))],
         file=PARTICLES, expect=["overlap"]),
    Case("demFemSolver.missingInclude", "demFemSolver", "#include of a file that does not exist",
         [replace_text(CONTROL, "startFrom", '#include "commonSettings"\nstartFrom')], file=CONTROL,
         line_of=r"^#include", keyword="#include", expect=["cannot open included file"]),
    Case("demFemSolver.unterminatedBrace", "demFemSolver", "a sub-dictionary without its closing brace",
         [unclose_block(MATERIALS, "membrane", "this one is never closed")],
         file=MATERIALS, line_of=r"never closed", expect=["unterminated sub-dictionary: '{' has no closing '}'"]),
    Case("demFemSolver.shrinkageThatExpands", "demFemSolver", "shrinkage with gamma > 0",
         [set_value(ACTUATION, "gamma", "0.01")], file=ACTUATION, line_of=r"^shrinkage\s*\{", keyword="gamma",
         expect=["shrinkage needs gamma (T1 - T0) < 0"]),
    Case("demFemSolver.unknownDampingModel", "demFemSolver", "dampingModel 'viscous'",
         [set_value(CONTACT, "dampingModel", "viscous")], file=CONTACT, line_of=r"^dampingModel",
         keyword="dampingModel", expect=["Valid choices: restitution, viscousReducedMass"]),
    Case("demFemSolver.zeroSubCycles", "demFemSolver", "timeStep subCycles 0",
         [set_value(CONTROL, "subCycles", "0")], file=CONTROL, line_of=r"^\s*subCycles", keyword="subCycles",
         expect=["expected an integer >= 1"]),
    Case("demFemSolver.meshWithoutTip", "demFemSolver", "a mesh without the 'tip' group",
         [replace_text(MSH, '"tip"', '"end"')], file=MSH, expect=["the mesh has no physical group 'tip'"]),
    Case("demFemSolver.unknownOption", "demFemSolver", "-lateTime for -latestTime",
         args=["-lateTime"], file="command line", keyword="-lateTime", expect=["did you mean '-latestTime'?"]),

    # ---- post-processing ----------------------------------------------------------------------
    Case("tipDisplacement.timeNotThere", "tipDisplacement", "-time 7, which has no time directory",
         args=["-time", "7"], keyword="-time", expect=["no time directory '7'; available: 0"]),
    Case("tipDisplacement.membraneOfAnotherMesh", "tipDisplacement", "0/membrane with 3 nodes for a bigger mesh",
         [write_file("0/membrane", "# softgrain membrane 1\n# columns: x y z[m] vx vy vz[m/s]\n3\n0 0 0 0 0 0\n0 0 0 0 0 0\n0 0 0 0 0 0\n")],
         file="0/membrane", expect=["has 3 nodes but constant/membrane.msh has"]),
    Case("chamberVolume.bothTimeOptions", "chamberVolume", "-time and -latestTime together",
         args=["-time", "0", "-latestTime"], file="command line", keyword="-time", expect=["give either -time or -latestTime"]),
    Case("caseToVTK.timeNotANumber", "caseToVTK", "-time a:b", args=["-time", "a:b"],
         file="command line", keyword="-time", expect=["expected a range like 0.5:2"]),
    Case("benderTheory.missingDictionary", "benderTheory", "system/benderTheoryDict does not exist",
         file="system/benderTheoryDict", expect=["cannot open dictionary file"]),
    Case("plotCase.nothingToPlot", "plotCase", "no postProcessing results yet",
         expect=["no results to plot: run tipDisplacement first"]),
]


# --------------------------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------------------------

def setup(apps: dict, base: Path) -> None:
    """The base case: tutorial dictionaries, coarse short mesh, 16 particles in 0/particles."""
    if base.exists():
        shutil.rmtree(base)
    shutil.copytree(TUTORIAL / "system", base / "system")
    shutil.copytree(TUTORIAL / "constant", base / "constant")
    set_value(MESH, "elementSize", "0.008")(base)
    set_value(MESH, "L", "0.048")(base)
    set_value(CONTROL, "endTime", "0.002")(base)
    set_value(CONTROL, "writeInterval", "0.001")(base)
    # These cases are about inputs and faults, not physics: no hold for equilibrium after endTime
    # (a held run lasts 100 times longer, and many times that under the sanitizers).
    set_value(CONTROL, "hold", "no")(base)
    result = subprocess.run([apps["gripperMesh"], "-case", str(base)], capture_output=True, text=True, timeout=120)
    if result.returncode != 0:
        sys.exit(f"gripperMesh failed on the base case:\n{result.stdout}\n{result.stderr}")
    write(base, PARTICLES, particles_text(base_particles()))


def run_case(apps: dict, base: Path, work: Path, case: Case) -> tuple[list[str], str, int]:
    """Runs one case; returns (failures, message, status)."""
    if not (base / MSH).exists():
        setup(apps, base)
    directory = work / case.id
    if directory.exists():
        shutil.rmtree(directory)
    shutil.copytree(base, directory)
    for edit in case.edits:
        edit(directory)
    try:
        result = subprocess.run([apps[case.app]] + case.args, cwd=directory, capture_output=True, text=True,
                                timeout=CASE_TIME_LIMIT)
    except subprocess.TimeoutExpired:
        return [f"hang: no exit within {CASE_TIME_LIMIT} s"], "", -1
    message = result.stderr.strip()
    failures = []
    if result.returncode < 0:
        failures.append(f"crash: killed by signal {signal.Signals(-result.returncode).name}")
    elif result.returncode == 0:
        failures.append("exit status 0: the bad input was accepted")
    elif result.returncode not in (case.status if isinstance(case.status, tuple) else (case.status,)):
        failures.append(f"exit status {result.returncode}, expected {case.status}")
    for report in ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:"):
        if report in result.stderr:   # a build with -DSOFTGRAIN_SANITIZE=ON found a memory or UB fault
            failures.append(f"sanitizer report: {report}")
    if case.file:
        where = case.file
        if case.line_of:
            lines = (directory / case.file).read_text().split("\n")
            numbers = [i + 1 for i, line in enumerate(lines) if re.search(case.line_of, line)]
            if not numbers:
                raise RuntimeError(f"test set-up: no line matches {case.line_of!r} in {case.file}")
            where = f"{case.file}:{numbers[0]}"
        # The file as the message gives it (./system/..., or an absolute path), then ':' or the
        # line number and anything but another digit.
        if not re.search(r"(^|[\s/'])" + re.escape(where) + (r"(?!\d)" if case.line_of else r"\b"), message):
            failures.append(f"the message does not name '{where}'")
    if case.keyword and f"keyword '{case.keyword}'" not in message:
        failures.append(f"the message does not name keyword '{case.keyword}'")
    for fragment in case.expect:
        if fragment not in message:
            failures.append(f"the message does not say '{fragment}'")
    for fragment in case.absent:
        if fragment in message:
            failures.append(f"the message says '{fragment}', which is not the fault")
    if failures:
        failures.append(f"stdout tail:\n{result.stdout[-1500:]}")
    return failures, message, result.returncode


def error_line(message: str, directory: Path) -> str:
    """The error text of a message (the lines after the FATAL banner), with the case path cut."""
    lines = [l.strip() for l in message.split("\n") if l.strip() and not l.strip().startswith("-->")]
    text = " ".join(lines)
    text = text.replace(str(directory) + "/:", "<case>:")
    return text.replace(str(directory) + "/", "").replace(str(directory), "<case>")


DOC_HEADER = """# Errors: what each bad input gives

Every application runs inside `core::runApplication`: an error in what the user gave (a
dictionary, a mesh, a particle file, the command line) prints

```
--> <application>: FATAL INPUT ERROR
    <file>:<line>: keyword '<keyword>': <what was expected, or the valid choices>
```

on stderr and exits with status 1; any other failure exits with 2; `demFemSolver` exits with 3
when the simulation itself fails (the message names the last good time directory). The line is
left out where the fault concerns a whole file (a missing or truncated file) or a keyword that
is missing.

The table below is the catalogue of `tests/reliability` (issue 8), one ctest each, generated by
running every case:

```
cmake --build <build> --target reliabilityErrorsDoc    # writes <build>/tests/reliability/errors-table.md
```

Each case copies a small case (the dualChamber tutorial's dictionaries, elementSize 0.008,
L 0.048, 16 particles in `0/particles`), breaks one thing and runs the application from the case
directory (so paths start with `./`, cut here). A case passes when the exit status is the
expected one (not 0, not a signal), it ends within 60 s, and the message names the file, the line
where there is one, the keyword, and what was expected. A case found failing the standard is
registered as `reliability.DISABLED_<id>` (the table says "known defect") until it is fixed;
none is disabled: every case below meets the standard.
"""

DOC_FOOTER = """
The whole catalogue and the fault tests also pass in a `-DSOFTGRAIN_SANITIZE=ON` build
(AddressSanitizer, LeakSanitizer with libgmsh's own leaks suppressed by
`tests/reliability/lsan.supp`, UndefinedBehaviorSanitizer): a case fails on any sanitizer report.

## Faults (tests/reliability/faults.py)

| test | what it does | what it checks |
|---|---|---|
| `reliability.fault.sigtermRestart` | SIGTERM to `demFemSolver` in its time loop, then `demFemSolver -latestTime` | exit 0 and "Stopped by signal 15 at t = ... s; wrote time directory T"; T holds particles, membrane, fem.state and solverState, each complete (header, row counts); no hidden half-written directory; the lock is released; the restart says "Starting from time T", restores T/fem.state and writes a later, complete time directory |
| `reliability.fault.sigkillRestart` | SIGKILL at four moments (a seeded random delay after a progress or "Wrote" line) of a run writing every 0.2 ms; then leftovers of a kill inside a write planted (`.<t>.writing-<pid>`, and `<t>` moved to `.<t>.previous-<pid>`), and `-latestTime` | every visible time directory is complete after each kill; the restart takes over the stale lock, starts from the newest time, removes the partial copy, puts `<t>` back, and leaves no leftover |
| `reliability.fault.restartDuringHold` | the base case actuated (-0.01) over 1.5 ms, held for equilibrium after its endTime 0.002 s by a tolerance no run reaches, to 0.004 s; once straight, once restarted with `-latestTime` from 0.003, a time directory written during the hold | the restart says "End time 0.002 s: already reached at the start time 0.003 s", prints no negative step count or percentage, holds to the same end ("maxHoldTime ran out") and every file of 0.004/ has the same bytes as the straight run's |
| `reliability.fault.secondSolverRefused` | a second `demFemSolver` on a case whose solver is running; then a lock left by a dead process | exit 1 and "the case is in use by demFemSolver (process PID)" naming `.softgrain.lock`; the first run goes on and stops cleanly; the lock is removed at its end; a stale lock is taken over |
| `reliability.fault.fullDisk` | the case on a 32 MB tmpfs filled up to 64 KB of room, less than one time directory (skipped, exit 77, where tmpfs cannot be mounted) | a non-zero exit (3), "write failed (No space left on device; disk full?); the previous file is kept" and "The last good time directory is 0.001."; 0.001 is byte for byte unchanged; no later, hidden or temporary file is left; the lock is released |
| `reliability.fault.existingResults` | a run to 0.0006 s writing every 0.2 ms, then `demFemSolver` again from 0, then `-latestTime`, then `-overwrite` on another write grid | the second run exits 1 naming the case, "3 time directories later than 0 (0.0002, 0.0004, 0.0006)" and the ways out (-overwrite, -latestTime, moving them away), and changes no byte; -latestTime continues to 0.0008 leaving the earlier ones as they were; -overwrite says which four it removed, and only 0 and the new run's 0.0003 (complete) are left, with no hidden leftover |

Message on a full disk:

```
--> demFemSolver: SIMULATION FAILED at t = 0.002 s (cycle 86)
    <case>/.0.002.writing-PID/<file>: write failed (No space left on device; disk full?); the previous file is kept
    The last good time directory is 0.001.
```
"""


def main(argv: list[str]) -> int:
    apps = {}
    while len(argv) >= 2 and argv[0] == "--app":
        name, path = argv[1].split("=", 1)
        apps[name] = path
        argv = argv[2:]
    if not argv:
        print(__doc__)
        return 2
    command = argv[0]
    if command == "list":
        for case in CASES:
            print(f"{case.id}:{'DISABLED' if case.disabled else 'ENABLED'}")
        return 0
    if command == "setup":
        setup(apps, Path(argv[1]))
        return 0
    if command == "run":
        base, work, wanted = Path(argv[1]), Path(argv[2]), argv[3]
        case = next(c for c in CASES if c.id == wanted)
        failures, message, status = run_case(apps, base, work, case)
        print(f"{case.id}: {case.what}\nexit status {status}\nmessage:\n{message}\n")
        if failures:
            print("FAILED:\n  " + "\n  ".join(failures))
            return 1
        print("OK: non-zero exit, no signal, the message names what it must")
        return 0
    if command == "doc":
        base, work = Path(argv[1]), Path(argv[2])
        setup(apps, base)
        print(DOC_HEADER)
        print("| # | test (ctest -R) | application | bad input | exit | message (case path cut) | meets the standard |")
        print("|---|---|---|---|---|---|---|")
        for n, case in enumerate(CASES, 1):
            failures, message, status = run_case(apps, base, work, case)
            text = error_line(message, (work / case.id).resolve()).replace("|", "\\|")
            verdict = "yes" if not failures else "**no**: " + "; ".join(f for f in failures if not f.startswith("stdout"))
            if case.disabled:
                verdict += f" (known defect: {case.disabled})"
            test = f"reliability.{'DISABLED_' if case.disabled else ''}{case.id}"
            print(f"| {n} | `{test}` | {case.app} | {case.what} | {status} | `{text}` | {verdict} |")
        print(DOC_FOOTER)
        return 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
