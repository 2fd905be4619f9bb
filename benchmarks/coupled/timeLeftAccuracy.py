#!/usr/bin/python3
"""How well a finished run's progress lines foretold its wall time.

    benchmarks/coupled/timeLeftAccuracy.py CASE [CASE ...]

For each CASE (a finished demFemSolver run with its log.demFemSolver and system/controlDict), and
at 5, 10, 17, 30, 50, 70 and 90 % of endTime: the "left" its progress line printed, the wall time
the run actually took from that line to endTime, and their ratio (below 1: the line under-read).

The log has no clock, so a line's wall time is taken from its place among the lines: they are
written one progressInterval of wall time apart, at the first cycle after it (the run's total,
from its "End:" line, spread evenly over its lines). On the 448 mm run this put the ramp's end 74.6
min after the line at 17 %, which the clock, read while it ran, put at 74 min.
"""
import re
import subprocess
import sys

FRACTIONS = (0.05, 0.10, 0.17, 0.30, 0.50, 0.70, 0.90)
LINE = re.compile(r"^t = ([0-9.eE+-]+) s  cycle (\d+) .*?(?:left ([0-9.]+) (s|min|h)|holding)")
UNIT = {"s": 1.0, "min": 60.0, "h": 3600.0}


def fail(message):
    sys.exit(f"timeLeftAccuracy: {message}")


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        fail(f"{path}: {e.strerror}")


def end_time(case):
    # The project's own dictionary reader (setDict: on PATH after . etc/bashrc), not a second parser.
    try:
        run = subprocess.run(["setDict", "-quiet", "-case", case, "-dict", "system/controlDict", "-entry", "endTime"],
                             capture_output=True, text=True)
    except OSError as e:
        fail(f"setDict: {e.strerror} (source etc/bashrc first)")
    if run.returncode != 0:
        fail(run.stderr.strip() or f"{case}/system/controlDict: setDict failed")
    return float(run.stdout)


def progress_lines(case):
    path = f"{case}/log.demFemSolver"
    text = read(path)
    m = re.search(r"^End: t = .* in ([0-9.]+) (s|min|h) wall time", text, re.M)
    if not m:
        fail(f"{path}: no 'End: ... wall time' line: the run did not finish")
    total = float(m.group(1)) * UNIT[m.group(2)]
    lines = []
    for row in text.splitlines():
        p = LINE.match(row)
        if p:
            left = float(p.group(3)) * UNIT[p.group(4)] if p.group(3) else None
            lines.append((float(p.group(1)), left))
    if len(lines) < 20:
        fail(f"{path}: {len(lines)} progress lines, too few to place them in time")
    return [(t, left, total * (i + 1) / len(lines)) for i, (t, left) in enumerate(lines)]


def main(cases):
    if not cases:
        fail("expected one or more finished cases (see the top of this file)")
    print("case  at  printed left [min]  actual [min]  printed / actual")
    for case in cases:
        endtime = end_time(case)
        lines = progress_lines(case)
        reached = [wall for t, _, wall in lines if t >= endtime * (1 - 1e-9)]
        if not reached:
            fail(f"{case}: no progress line at or past endTime {endtime}")
        for f in FRACTIONS:
            t, left, wall = min((line for line in lines if line[1] is not None), key=lambda x: abs(x[0] - f * endtime))
            actual = reached[0] - wall
            print(f"{case}  {100 * f:3.0f} %  {left / 60:8.1f}  {actual / 60:8.1f}  {left / actual:6.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
