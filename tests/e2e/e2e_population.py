#!/usr/bin/env python3
"""End-to-end: a subset of the robot population benchmark (scripts/population) as a check. On 20
random robots (seed 1000), R1, R2 and R3, with tension_max 10 |load| and without a cap (the
default; R1 then prunes the boxes whose tensions nothing bounds with the tension directions and
R3's equations): every run must hold the robot's known equilibrium, every certified solution
must pass the independent equilibrium check, and the formulations of each setting must return
the same set. Every run must complete within its cap of 30 s (about 15 times the slowest of these
runs here, room for sanitizers and a loaded machine).

Usage: e2e_population.py CDPR_DGP SOURCE_DIR
"""
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def main():
    binary, source = sys.argv[1:3]
    failures = []
    for formulations, tensions in ((["R1", "R2", "R3"], "10"), (["R1", "R2", "R3"], "none")):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([sys.executable, os.path.join(source, "scripts", "population"), "--count", "20", "--seed",
                                "1000", "--formulations", *formulations, "--tensions", tensions, "--cap", "30", "--jobs",
                                "2", "--check", "--binary", binary, "--out", tmp],
                               capture_output=True, text=True, timeout=1200)
            print(r.stdout)
            if r.returncode != 0:
                failures.append(f"scripts/population --check, tensions {tensions}: exit status {r.returncode}; "
                                f"{r.stderr.strip()[-500:]}")
            with open(os.path.join(tmp, "runs.csv"), newline="", encoding="utf-8") as f:
                rows = list(csv.DictReader(f))
            if len(rows) != 20 * len(formulations):
                failures.append(f"{len(rows)} runs, expected 20 robots x {len(formulations)} formulations")
            for row in rows:
                what = f"robot {row['robot']} {row['formulation']} tensions {tensions}"
                if row["status"] != "complete":
                    failures.append(f"{what}: {row['status']} within 30 s")
                if row["status"] == "complete" and row["known_found"] != "1":
                    failures.append(f"{what}: the known equilibrium is missing")
                if row.get("check_failures") not in ("0", None, ""):
                    failures.append(f"{what}: {row['check_failures']} solutions fail the independent check")
    finish(failures)


if __name__ == "__main__":
    main()
