#!/usr/bin/env python3
"""End-to-end: no solution is not an error. Cables too short to hold the platform, and a domain
that holds no equilibrium, finish with exit 0, status "complete", 0 solutions, and say so.

Usage: e2e_no_solution.py CDPR_DGP SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def main():
    binary, source = sys.argv[1], sys.argv[2]
    with open(os.path.join(source, "configs", "example1.yaml"), encoding="utf-8") as f:
        good = f.read()
    variants = {
        "short.yaml": good.replace("lengths: [7.5, 10.0, 9.5]", "lengths: [1.0, 1.0, 1.0]"),
        "empty_domain.yaml": good.replace("  tension_max: 2.0", "  tension_max: 2.0\n  domain: {z1: [0, 0.5]}"),
    }
    failures = []
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-none-") as cwd:
        for name, text in variants.items():
            if text == good:
                failures.append(f"{name}: the variant did not change example1.yaml")
                continue
            with open(os.path.join(cwd, name), "w", encoding="utf-8") as f:
                f.write(text)
            r = subprocess.run([binary, "solve", name, "--out", "out"], cwd=cwd, capture_output=True, text=True,
                               timeout=300)
            if r.returncode != 0:
                failures.append(f"{name}: exit status {r.returncode}; stderr {r.stderr!r}")
                continue
            with open(os.path.join(cwd, "out", "summary.json"), encoding="utf-8") as f:
                s = json.load(f)
            if s["status"] != "complete" or s["counts"]["solutions"] != 0:
                failures.append(f"{name}: status {s['status']}, {s['counts']['solutions']} solutions")
            if "No equilibrium: the whole domain was searched" not in r.stdout:
                failures.append(f"{name}: does not say there is no solution: {r.stdout!r}")
            with open(os.path.join(cwd, "out", "solutions.csv"), encoding="utf-8") as f:
                rows = f.read().splitlines()
            if len(rows) != 1 or not rows[0].startswith("id,"):
                failures.append(f"{name}: solutions.csv is not a header only: {rows[:3]}")
            print(f"{name}: {r.stdout.strip().splitlines()[-2]}")
    finish(failures)


if __name__ == "__main__":
    main()
