#!/usr/bin/env python3
"""End-to-end: the search ends for any epsilon > 0. Example 2 with a 50 N load (tensions 7-53 N)
and epsilon 1e-15, below the resolution of doubles at its coordinates, with R1, R2 and R3: each
run must end (killed after 120 s otherwise; it never ended before variables stopped at 16 ulps)
complete, with the 5 equilibria certified. Prints the wall time and peak memory of each run.

Usage: e2e_tiny_epsilon.py CDPR_DGP SOURCE_DIR
"""
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def main():
    binary, source = sys.argv[1:3]
    text = open(os.path.join(source, "configs", "example2.yaml"), encoding="utf-8").read()
    text = text.replace("load: [0, 0, 1]", "load: [0, 0, 50]").replace("tension_max: 2.0", "tension_max: 100")
    text = text.replace("epsilon: 1.0e-3", "epsilon: 1.0e-15")
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        config = os.path.join(tmp, "tiny_epsilon.yaml")
        with open(config, "w", encoding="utf-8") as f:
            f.write(text)
        for formulation in ["R1", "R2", "R3"]:
            out = os.path.join(tmp, formulation)
            start = time.monotonic()
            try:
                r = subprocess.run([binary, "solve", config, "--formulation", formulation, "--out", out, "--quiet"],
                                   capture_output=True, text=True, timeout=120)
            except subprocess.TimeoutExpired:
                failures.append(f"{formulation}: no end in 120 s")
                continue
            peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
            if r.returncode != 0:
                failures.append(f"{formulation}: exit status {r.returncode}: {r.stderr.strip()}")
                continue
            s = json.load(open(os.path.join(out, "summary.json"), encoding="utf-8"))
            print(f"  {formulation}: {s['status']}, {s['counts']}, {s['stats']['boxes']} boxes, "
                  f"{time.monotonic() - start:.2f} s, peak memory of the runs so far {peak_mb:.0f} MB")
            if s["status"] != "complete" or s["counts"]["certified"] != 5 or s["counts"]["solutions"] != 5:
                failures.append(f"{formulation}: {s['status']}, {s['counts']}, expected 5 certified")
    finish(failures)


if __name__ == "__main__":
    main()
