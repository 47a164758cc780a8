#!/usr/bin/env python3
"""The checker itself: accepts a CSV holding exactly the expected rows, and rejects one with a
row missing, an extra row, a coordinate off by more than the tolerance, an uncertain row, or
rows out of order.

Usage: test_check_solutions.py EXPECTED.txt
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, HERE)
from check_solutions import NAMES, read_expected  # noqa: E402
from verdict import finish

HEADER = ["id"] + NAMES + ["status", "width", "residual"] + [f"{n}_{e}" for n in NAMES for e in ("lo", "hi")]


def csv_text(rows, statuses=None):
    lines = [",".join(HEADER)]
    for k, r in enumerate(rows):
        status = statuses[k] if statuses else "certified"
        bounds = [str(v + d) for v in r for d in (-1e-9, 1e-9)]
        lines.append(",".join([str(k + 1)] + [repr(v) for v in r] + [status, "2e-9", "1e-15"] + bounds))
    return "\n".join(lines) + "\n"


def verdict(tmp, text, expected):
    path = os.path.join(tmp, "s.csv")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return subprocess.run([sys.executable, os.path.join(HERE, "check_solutions.py"), path, expected],
                          capture_output=True, text=True).returncode


def main():
    expected = sys.argv[1]
    rows = sorted(read_expected(expected))
    off = [list(r) for r in rows]
    off[1][4] += 0.003
    cases = {
        "exact rows": (csv_text(rows), 0),
        "within tolerance": (csv_text([[v + 0.0015 for v in r] for r in rows]), 0),
        "a row missing": (csv_text(rows[:-1]), 1),
        "an extra row": (csv_text(sorted(rows + [[9.0] * 12])), 1),
        "a coordinate off by 0.003": (csv_text(off), 1),
        "an uncertain row": (csv_text(rows, ["certified"] * (len(rows) - 1) + ["uncertain"]), 1),
        "rows out of order": (csv_text(rows[::-1]), 1),
    }
    failures = []
    with tempfile.TemporaryDirectory(prefix="cdpr-check-") as tmp:
        for what, (text, want) in cases.items():
            got = verdict(tmp, text, expected)
            if got != want:
                failures.append(f"{what}: exit status {got}, expected {want}")
    finish(failures)


if __name__ == "__main__":
    main()
