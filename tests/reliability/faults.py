#!/usr/bin/python3
"""Faults during a demFemSolver run on a tiny case (coarse mesh, 16 hand-written particles).

  faults.py --app NAME=PATH ... sigtermRestart      WORK
  faults.py --app NAME=PATH ... sigkillRestart      WORK
  faults.py --app NAME=PATH ... secondSolverRefused WORK
  faults.py --app NAME=PATH ... fullDisk            WORK   (skips, exit 77, without a tmpfs)
  faults.py --app NAME=PATH ... existingResults     WORK
  faults.py --app NAME=PATH ... restartMatchesUninterrupted WORK
  faults.py --app NAME=PATH ... restartDuringHold   WORK

sigtermRestart: SIGTERM while the solver is in its time loop makes it write the current state
    as a complete time directory and exit 0; `demFemSolver -latestTime` then starts from that
    directory and runs on to endTime.
sigkillRestart: SIGKILL at four moments of a run that writes a time directory every few steps:
    every visible time directory stays complete, and -latestTime restarts from the newest.
secondSolverRefused: while one solver holds the case lock, a second one on the same case exits 1
    naming the first one's process and writes nothing; a lock left by a dead process is taken over.
fullDisk: the case on a small tmpfs that is full but for less room than one time directory: the
    solver stops with a non-zero exit and a message saying the disk may be full, the last good
    time directory is untouched (same bytes), and no half-written directory is left visible.
restartMatchesUninterrupted: a run stopped at its first time directory and continued with
    -latestTime ends with the same bytes in every file of its last time directory as a run never
    stopped (the actuation shortens the membrane's step three times on the way: the restart
    must take the same steps; it did not while the critical-step calibration was not saved).
restartDuringHold: a run that holds for equilibrium after endTime, restarted with -latestTime from a
    time directory written during the hold, reports the actuation as done (no negative step count or
    percentage: it printed "-366 FEM steps" and "-35.0%"), holds on to the same end and ends with
    the same bytes as the run never stopped.
restartWithObject: a sphere pressed into the finger's side (constant/objectProperties), the run
    stopped at its first time directory and continued with -latestTime: the same bytes in every file
    of the last time directory (object.state included) as the run never stopped.
existingResults: a second run from the start time over a case that has later time directories
    exits 1 naming them and the options and changes nothing; -latestTime continues from the
    latest one; -overwrite removes them (also those the new run does not write again) and runs.

Every wait below is for an event (a line of output, a process exit) with a generous limit as a
guard against a hang; nothing asserts on how long anything took.
"""
import hashlib
import os
import re
import selectors
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

sys.dont_write_bytecode = True   # no __pycache__ in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))
import reliability as rel  # noqa: E402  (the base case and its editing helpers)

SKIP = 77
GUARD = 120  # s: the longest any single wait may take before the test calls it a hang


def fail(message: str) -> None:
    print("FAILED: " + message)
    sys.exit(1)


def check(condition: bool, message: str) -> None:
    if not condition:
        fail(message)
    print("ok: " + message)


def make_case(apps: dict, directory: Path, end_time: str, write_interval: str) -> None:
    """The reliability base case with the given times and a progress line every 0.1 s."""
    rel.setup(apps, directory)
    rel.set_value(rel.CONTROL, "endTime", end_time)(directory)
    rel.set_value(rel.CONTROL, "writeInterval", write_interval)(directory)
    rel.set_value(rel.CONTROL, "progressInterval", "0.1")(directory)


def start_solver(apps: dict, case: Path, *args: str) -> subprocess.Popen:
    return subprocess.Popen([apps["demFemSolver"], "-case", str(case), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def run_solver(apps: dict, *args: str) -> subprocess.CompletedProcess:
    """demFemSolver with these arguments, run to its exit; its output captured."""
    return subprocess.run([apps["demFemSolver"], *args], capture_output=True, text=True, timeout=GUARD)


def wait_for_line(process: subprocess.Popen, pattern: str) -> str:
    """Reads the solver's stdout until a line matches; returns what was read."""
    seen = ""
    selector = selectors.DefaultSelector()
    selector.register(process.stdout, selectors.EVENT_READ)
    deadline = time.monotonic() + GUARD
    while time.monotonic() < deadline:
        if not selector.select(timeout=1.0):
            if process.poll() is not None:
                break
            continue
        line = process.stdout.readline()
        if not line:
            break
        seen += line
        if re.search(pattern, line):
            return seen
    process.kill()
    out, err = process.communicate()
    fail(f"no line matching {pattern!r} from demFemSolver (exit {process.returncode}):\n{seen}{out}\n{err}")
    return seen


def time_directories(case: Path) -> list[str]:
    names = []
    for p in case.iterdir():
        try:
            float(p.name)
            names.append(p.name)
        except ValueError:
            pass
    return sorted(names, key=float)


def check_complete(case: Path, name: str, particles: int, allow_hidden: bool = False) -> None:
    """A time directory holds every file of a restart, each with its header and row count."""
    directory = case / name
    for f in ("particles", "membrane", "fem.state", "solverState"):
        check((directory / f).is_file() and (directory / f).stat().st_size > 0, f"{name}/{f} exists and is not empty")
    lines = (directory / "particles").read_text().split("\n")
    check(lines[0] == "# softgrain particles 1" and int(lines[2]) == particles and len([l for l in lines[3:] if l.strip()]) == particles,
          f"{name}/particles has its header and {particles} rows")
    membrane = (directory / "membrane").read_text().split("\n")
    count = int(membrane[2])
    check(membrane[0] == "# softgrain membrane 1" and len([l for l in membrane[3:] if l.strip()]) == count,
          f"{name}/membrane has its header and {count} rows")
    check(re.search(r"^time\s+\S+;", (directory / "solverState").read_text(), re.M) is not None, f"{name}/solverState has its time")
    if not allow_hidden:   # a SIGKILL inside a write leaves one, hidden; the next write removes it
        hidden = [p.name for p in case.iterdir() if p.name.startswith(".") and ".writing-" in p.name]
        check(not hidden, "no half-written (hidden) time directory is left")


def sigterm_restart(apps: dict, work: Path) -> None:
    case = work / "sigtermRestart"
    make_case(apps, case, "1", "0.5")   # far longer than the test lets it run
    solver = start_solver(apps, case)
    wait_for_line(solver, r"^t = ")     # in the time loop
    solver.send_signal(signal.SIGTERM)
    out, err = solver.communicate(timeout=GUARD)
    print(out[-2000:], err)
    check(solver.returncode == 0, f"SIGTERM: exit status 0 (got {solver.returncode})")
    stopped = re.search(r"Stopped by signal 15 at t = \S+ s; wrote time directory (\S+)\.", out)
    check(stopped is not None, "SIGTERM: the solver says it stopped and which time directory it wrote")
    name = stopped.group(1)
    check(name in time_directories(case) and float(name) > 0, f"SIGTERM: time directory {name} exists")
    check_complete(case, name, 16)
    check(not (case / ".softgrain.lock").exists(), "SIGTERM: the case lock is released")

    # Restart from it and run a little further.
    rel.set_value(rel.CONTROL, "endTime", repr(float(name) + 0.001))(case)
    rel.set_value(rel.CONTROL, "writeInterval", "0.001")(case)
    restart = run_solver(apps, "-case", str(case), "-latestTime")
    print(restart.stdout[-2000:], restart.stderr)
    check(restart.returncode == 0, f"-latestTime: exit status 0 (got {restart.returncode})")
    check(f"Starting from time {name}:" in restart.stdout, f"-latestTime: starts from {name}")
    check(re.search(r"Restarted (the membrane )?from " + re.escape(name) + r"\b.*fem\.state", restart.stdout) is not None,
          "-latestTime: restores the membrane state (fem.state)")
    latest = time_directories(case)[-1]
    check(float(latest) > float(name), f"-latestTime: wrote a later time directory ({latest})")
    check_complete(case, latest, 16)


def twin_cases(apps: dict, prefix: Path, end_time: str, write_interval: str, *edits) -> dict:
    """Two copies of one case, "uninterrupted" and "restarted" (prefix-uninterrupted, ...), each edited alike."""
    cases = {}
    for name in ("uninterrupted", "restarted"):
        case = prefix.parent / (prefix.name + "-" + name)
        make_case(apps, case, end_time, write_interval)
        for edit in edits:
            edit(case)
        cases[name] = case
    return cases


def check_same_last_directory(straight: Path, restarted: Path) -> None:
    """Both runs end in the same time directory, every file of it with the same bytes."""
    last = time_directories(straight)[-1]
    check(time_directories(restarted)[-1] == last, f"both runs end in time directory {last}")
    straightFiles, restartedFiles = digest(straight / last), digest(restarted / last)
    check(straightFiles.keys() == restartedFiles.keys(), f"{last}/ holds the same files after the restart as without it")
    for f in straightFiles:
        check(straightFiles[f] == restartedFiles[f], f"{last}/{f}: the same bytes after the restart as without it")


def restart_matches_uninterrupted(apps: dict, work: Path) -> None:
    # A fast ramp, so that the membrane's stable step falls (and is recalibrated) before 0.015 s.
    cases = twin_cases(apps, work / "restartMatches", "0.03", "0.015",
                       rel.set_value("constant/actuationProperties", "actuationTime", "0.02"))
    straight = run_solver(apps, "-case", str(cases["uninterrupted"]))
    print(straight.stdout[-1500:], straight.stderr)
    check(straight.returncode == 0, f"uninterrupted run: exit status 0 (got {straight.returncode})")
    shortened = straight.stdout.count("Time steps shortened")
    check(shortened >= 2, f"the uninterrupted run shortens its step on the way ({shortened} times)")
    case = cases["restarted"]
    rel.set_value(rel.CONTROL, "endTime", "0.015")(case)
    first = run_solver(apps, "-case", str(case))
    print(first.stdout[-800:], first.stderr)
    check(first.returncode == 0, f"first half: exit status 0 (got {first.returncode})")
    check("Time steps shortened" in first.stdout, "the first half shortens (recalibrates) its step before the stop")
    rel.set_value(rel.CONTROL, "endTime", "0.03")(case)
    second = run_solver(apps, "-case", str(case), "-latestTime")
    print(second.stdout[-1500:], second.stderr)
    check(second.returncode == 0, f"-latestTime: exit status 0 (got {second.returncode})")
    check("Starting from time 0.015:" in second.stdout, "-latestTime: starts from 0.015")
    check_same_last_directory(cases["uninterrupted"], case)


def restart_during_hold(apps: dict, work: Path) -> None:
    # The actuation done by endTime, then held past it by a tolerance no run reaches, to
    # endTime + maxHoldTime.
    cases = twin_cases(apps, work / "restartDuringHold", "0.002", "0.001",
                       rel.set_value("constant/actuationProperties", "actuationTime", "0.0015"),
                       rel.set_value("constant/actuationProperties", "T1", "301"),   # -0.01: fast yet stable
                       rel.set_value(rel.CONTROL, "hold", "yes"),
                       rel.set_value(rel.CONTROL, "tolerance", "1e-30"),
                       rel.set_value(rel.CONTROL, "maxHoldTime", "0.002"))
    straight = run_solver(apps, "-case", str(cases["uninterrupted"]))
    print(straight.stdout[-1500:], straight.stderr)
    check(straight.returncode == 0, f"uninterrupted run: exit status 0 (got {straight.returncode})")
    check("maxHoldTime ran out" in straight.stdout, "the uninterrupted run holds to maxHoldTime")
    last = time_directories(cases["uninterrupted"])[-1]
    check(float(last) > 0.003, f"the uninterrupted run writes time directories during the hold (last {last})")
    case = cases["restarted"]
    first = run_solver(apps, "-case", str(case))
    check(first.returncode == 0, f"first run: exit status 0 (got {first.returncode})")
    for name in time_directories(case):
        if float(name) > 0.0030001:
            shutil.rmtree(case / name)
    second = run_solver(apps, "-case", str(case), "-latestTime")
    print(second.stdout[-2500:], second.stderr)
    check(second.returncode == 0, f"-latestTime from the hold: exit status 0 (got {second.returncode})")
    check("Starting from time 0.003:" in second.stdout, "-latestTime: starts from 0.003, inside the hold")
    check("End time 0.002 s: already reached at the start time 0.003 s" in second.stdout,
          "the restart says endTime is already reached")
    negative = re.findall(r"-\d+ (?:FEM|DEM) steps|\s-\d+\.\d%", second.stdout)
    check(not negative, f"no negative step count or percentage in the restart's output (found {negative})")
    check("maxHoldTime ran out" in second.stdout, "the restart holds to the same end, endTime + maxHoldTime")
    check_same_last_directory(cases["uninterrupted"], case)


OBJECT = """FoamFile { format ascii; class dictionary; object objectProperties; }
shape       sphere;
sphere      { radius 0.03; }
density     1200;
centre      (-0.0297 0.02 -0.024);  // 0.2 mm off the finger's outer face x = 0, then pressed 0.8 mm into it,
motion      prescribed;             // over several of its 8 mm cells
prescribed  { velocity (0.5 0 0); }
contact     { stiffness 1e8; friction 0.5; dampingRatio 0.5; maxPenetration 0.004; }
"""


def restart_with_object(apps: dict, work: Path) -> None:
    # A sphere pressed into the finger's side from 0.4 ms on: the restart must carry its pose and the
    # contact's tangential springs (object.state) for the run to continue bit for bit.
    def add_object(case: Path) -> None:
        (case / "constant" / "objectProperties").write_text(OBJECT)
    cases = twin_cases(apps, work / "restartWithObject", "0.002", "0.001", add_object)
    straight = run_solver(apps, "-case", str(cases["uninterrupted"]))
    print(straight.stdout[-1500:], straight.stderr)
    check(straight.returncode == 0, f"uninterrupted run: exit status 0 (got {straight.returncode})")
    history = (cases["uninterrupted"] / "postProcessing" / "demFemSolver" / "0" / "objectForce.dat").read_text().split("\n")
    columns = [c.split("[")[0] for c in next(line for line in history if line.startswith("# columns")).split()[2:]]
    rows = [[float(v) for v in line.split()] for line in history if line and not line.startswith("#")]
    # The record's last row before the restart time (its rows are at cycle starts).
    before = [row for row in rows if row[0] <= 0.001 + 1e-12]
    touching = before[-1][columns.index("sticking")] if before else 0
    check(touching > 0, f"just before the restart time 0.001 s the sphere touches the membrane, its springs loaded ({touching:.0f} nodes sticking)")
    check((cases["uninterrupted"] / "0.001" / "object.state").exists(), "each time directory holds object.state")
    case = cases["restarted"]
    rel.set_value(rel.CONTROL, "endTime", "0.001")(case)
    first = run_solver(apps, "-case", str(case))
    check(first.returncode == 0, f"first half: exit status 0 (got {first.returncode})")
    rel.set_value(rel.CONTROL, "endTime", "0.002")(case)
    second = run_solver(apps, "-case", str(case), "-latestTime")
    print(second.stdout[-1500:], second.stderr)
    check(second.returncode == 0, f"-latestTime: exit status 0 (got {second.returncode})")
    check_same_last_directory(cases["uninterrupted"], case)


def second_solver_refused(apps: dict, work: Path) -> None:
    case = work / "secondSolverRefused"
    make_case(apps, case, "1", "0.5")
    first = start_solver(apps, case)
    wait_for_line(first, r"^t = ")      # the lock is taken before anything is read
    before = time_directories(case)
    second = run_solver(apps, "-case", str(case))
    print(second.stderr)
    check(second.returncode == 1, f"second solver: exit status 1 (got {second.returncode})")
    check(f"the case is in use by demFemSolver (process {first.pid})" in second.stderr,
          "second solver: the message names the lock holder and its process")
    check(".softgrain.lock" in second.stderr, "second solver: the message names the lock file")
    check(first.poll() is None, "the first solver still runs")
    first.send_signal(signal.SIGTERM)
    first.communicate(timeout=GUARD)
    check(first.returncode == 0, "the first solver stops cleanly on SIGTERM")
    check(set(before) <= set(time_directories(case)), "the second solver removed nothing")
    check(not (case / ".softgrain.lock").exists(), "the lock is released when the first solver ends")

    # A lock whose process is gone (killed) is stale: the next solver takes it over.
    dead = subprocess.Popen(["true"])
    dead.wait()
    (case / ".softgrain.lock").write_text(f"{dead.pid} demFemSolver\n")
    rel.set_value(rel.CONTROL, "endTime", "0.001")(case)
    rel.set_value(rel.CONTROL, "writeInterval", "0.001")(case)
    shutil.rmtree(case / time_directories(case)[-1]) if len(time_directories(case)) > 1 else None
    third = run_solver(apps, "-case", str(case))
    print(third.stdout[-1000:], third.stderr)
    check(third.returncode == 0, f"a stale lock (dead process {dead.pid}) is taken over (exit {third.returncode})")


def sigkill_restart(apps: dict, work: Path) -> None:
    """SIGKILL at several moments of a run that writes often; after each kill every visible time
    directory is complete and `-latestTime` restarts from the newest one. The kill moments are
    drawn from a fixed seed (a short random delay after a progress or 'Wrote' line), so that some
    land inside a write; what is checked holds wherever they land."""
    import random
    chooser = random.Random(8)
    case = work / "sigkillRestart"
    make_case(apps, case, "1", "0.0002")   # a time directory every few FEM steps
    for attempt in range(4):
        solver = start_solver(apps, case, "-latestTime") if attempt else start_solver(apps, case)
        # The first kill after a first write at least (a slow build, ASan's, may print progress
        # long before it): what follows needs a time directory besides 0.
        wait_for_line(solver, r"^Wrote time directory" if attempt == 0 else r"^(t = |Wrote time directory)")
        time.sleep(chooser.uniform(0.0, 0.05))   # where the kill lands; nothing is asserted on time
        solver.kill()
        solver.communicate(timeout=GUARD)
        check(solver.returncode == -signal.SIGKILL, f"kill {attempt + 1}: the solver died of SIGKILL")
        times = time_directories(case)
        check(len(times) >= 1, f"kill {attempt + 1}: time directories {times[:3]}...{times[-3:]}")
        for name in times[1:]:
            check_complete(case, name, 16, allow_hidden=True)
    # What a kill inside writeTime leaves, planted so that it is there whatever the kills hit: a
    # partial copy (.<t>.writing-<pid>) and, for a kill between its two renames, the complete old
    # directory moved aside (.<t>.previous-<pid>) with <t> itself missing. The next write removes
    # the first and puts the second back.
    dead = subprocess.Popen(["true"])
    dead.wait()
    partial = case / f".0.0001.writing-{dead.pid}"
    partial.mkdir()
    (partial / "particles").write_text("# softgrain particles 1\n16\n1 0 0.002")
    aside_name = time_directories(case)[1]
    aside = case / f".{aside_name}.previous-{dead.pid}"
    (case / aside_name).rename(aside)
    # The lock of the killed process is stale; the restart takes it over and finishes a short run.
    latest = time_directories(case)[-1]
    rel.set_value(rel.CONTROL, "endTime", repr(float(latest) + 0.0005))(case)
    finish = run_solver(apps, "-case", str(case), "-latestTime")
    print(finish.stdout[-1500:], finish.stderr)
    check(finish.returncode == 0, f"restart after the kills: exit status 0 (got {finish.returncode})")
    check(f"Starting from time {latest}:" in finish.stdout, f"restart after the kills: starts from {latest}")
    check(float(time_directories(case)[-1]) > float(latest), "restart after the kills: writes on")
    check_complete(case, time_directories(case)[-1], 16)
    check(not partial.exists(), f"restart after the kills: the partial copy {partial.name} is removed")
    check(not aside.exists() and aside_name in time_directories(case), f"restart after the kills: {aside_name} is back in place")
    check_complete(case, aside_name, 16)
    leftovers = [p.name for p in case.iterdir() if ".writing-" in p.name or ".previous-" in p.name]
    check(not leftovers, f"restart after the kills: no leftover of an interrupted write ({leftovers})")


def digest(directory: Path) -> dict:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(directory.iterdir())}


def full_disk(apps: dict, work: Path) -> None:
    mount_point = work / "fullDisk"
    if mount_point.exists():
        subprocess.run(["umount", str(mount_point)], capture_output=True)
        shutil.rmtree(mount_point, ignore_errors=True)
    mount_point.mkdir(parents=True)
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=32m", "tmpfs", str(mount_point)], capture_output=True, text=True)
    if mounted.returncode != 0:
        print(f"SKIPPED: cannot mount a tmpfs (needs root): {mounted.stderr.strip()}")
        sys.exit(SKIP)
    try:
        case = mount_point / "case"
        make_case(apps, case, "0.001", "0.001")
        first = run_solver(apps, "-case", str(case))
        check(first.returncode == 0, f"the first run (to t = 0.001) succeeds (exit {first.returncode}): {first.stderr}")
        good = "0.001"
        check_complete(case, good, 16)
        before = digest(case / good)
        size = sum((case / good / f).stat().st_size for f in before)

        # Fill the disk, then free less room than one time directory needs (but a few pages, so
        # that the case lock itself can still be written).
        filler = mount_point / "filler"
        with open(filler, "wb") as f:
            try:
                while True:
                    f.write(b"\0" * 65536)
                    f.flush()
            except OSError:
                pass
        room = min(size // 2, 64 * 1024)
        check(room >= 16 * 1024, f"a time directory ({size} bytes) is larger than the room left ({room} bytes)")
        os.truncate(filler, max(0, filler.stat().st_size - room))

        rel.set_value(rel.CONTROL, "endTime", "0.002")(case)
        second = run_solver(apps, "-case", str(case), "-latestTime")
        print(second.stdout[-1500:], second.stderr)
        check(second.returncode not in (0,) and second.returncode > 0, f"full disk: a non-zero exit, not a signal (got {second.returncode})")
        check("disk full?" in second.stderr, "full disk: the message says the disk may be full")
        check(f"The last good time directory is {good}." in second.stderr, f"full disk: the message names the last good time {good}")
        check(time_directories(case)[-1] == good, f"full disk: no later time directory appeared after {good}")
        check(digest(case / good) == before, f"full disk: {good} is byte for byte what it was")
        hidden = [p.name for p in case.iterdir() if p.name.startswith(".") and (".writing-" in p.name or ".tmp-" in p.name)]
        check(not hidden, f"full disk: no half-written file or directory is left ({hidden})")
        check(not (case / ".softgrain.lock").exists(), "full disk: the case lock is released")
    finally:
        subprocess.run(["umount", str(mount_point)], capture_output=True)


def existing_results(apps: dict, work: Path) -> None:
    case = work / "existingResults"
    make_case(apps, case, "0.0006", "0.0002")
    first = run_solver(apps, "-case", str(case))
    check(first.returncode == 0, f"the first run succeeds (exit {first.returncode}): {first.stderr[-1500:]}")
    written = time_directories(case)
    check(written == ["0", "0.0002", "0.0004", "0.0006"], f"the first run wrote its time directories ({written})")
    before = {name: digest(case / name) for name in written}

    # Again from 0, as OpenFOAM would silently do: refused, nothing touched.
    again = run_solver(apps, "-case", str(case))
    print(again.stderr)
    check(again.returncode == 1, f"a run over existing results: exit status 1 (got {again.returncode})")
    check("3 time directories later than 0 (0.0002, 0.0004, 0.0006)" in again.stderr, "the message names the later time directories")
    for option in ("-overwrite", "-latestTime", "move them away"):
        check(option in again.stderr, f"the message names the way out '{option}'")
    check(str(case.resolve()) in again.stderr, "the message names the case")
    check({name: digest(case / name) for name in time_directories(case)} == before, "the refused run changed no time directory")
    check(not (case / ".softgrain.lock").exists(), "the refused run released the case lock")

    # A restart is not a run over existing results.
    rel.set_value(rel.CONTROL, "endTime", "0.0008")(case)
    restart = run_solver(apps, "-case", str(case), "-latestTime")
    print(restart.stdout[-800:], restart.stderr)
    check(restart.returncode == 0, f"-latestTime over existing results: exit status 0 (got {restart.returncode})")
    check(time_directories(case)[-1] == "0.0008", "-latestTime continued to 0.0008")
    check({name: digest(case / name) for name in written} == before, "-latestTime left the earlier time directories as they were")

    # -overwrite on another write grid: every later directory goes, the new ones come.
    rel.set_value(rel.CONTROL, "endTime", "0.0003")(case)
    rel.set_value(rel.CONTROL, "writeInterval", "0.0003")(case)
    overwrite = run_solver(apps, "-case", str(case), "-overwrite")
    print(overwrite.stdout[-800:], overwrite.stderr)
    check(overwrite.returncode == 0, f"-overwrite: exit status 0 (got {overwrite.returncode})")
    check("Removed the 4 time directories later than 0 (0.0002, 0.0004, 0.0006, 0.0008) (-overwrite)" in overwrite.stdout,
          "-overwrite says which time directories it removed")
    check(time_directories(case) == ["0", "0.0003"], f"-overwrite: only the new run's time directories are left ({time_directories(case)})")
    check_complete(case, "0.0003", 16)
    leftovers = [p.name for p in case.iterdir() if ".writing-" in p.name or ".previous-" in p.name]
    check(not leftovers, f"-overwrite: nothing of the removed directories is left ({leftovers})")


def main(argv: list[str]) -> int:
    apps = {}
    while len(argv) >= 2 and argv[0] == "--app":
        name, path = argv[1].split("=", 1)
        apps[name] = path
        argv = argv[2:]
    if len(argv) != 2:
        print(__doc__)
        return 2
    work = Path(argv[1])
    work.mkdir(parents=True, exist_ok=True)
    {"sigtermRestart": sigterm_restart, "sigkillRestart": sigkill_restart, "secondSolverRefused": second_solver_refused,
     "fullDisk": full_disk, "existingResults": existing_results,
     "restartMatchesUninterrupted": restart_matches_uninterrupted, "restartDuringHold": restart_during_hold,
     "restartWithObject": restart_with_object}[argv[0]](apps, work)
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
