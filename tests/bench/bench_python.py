#!/usr/bin/env python3
"""What calling cdpr_dgp.solve from Python costs over the binary, on one config (default
Example 1): REPS alternating runs of `cdpr-dgp solve CONFIG` (its summary.json total_s: from
reading the config to the files written, and solve_s: the search) and of
cdpr_dgp.solve(load_config(CONFIG)) (the wall time of the call, config to Result). Prints the
medians and the ratios; box counts must agree.

Usage: bench_python.py BINARY BUILD_PYTHON_DIR [CONFIG] [--reps N]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import venv_setup  # noqa: E402

venv_setup.ensure("bench_python", ["numpy"], sys.argv[1:])  # the module's own need
p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("binary")
p.add_argument("module_dir")
p.add_argument("config", nargs="?", default=os.path.join(ROOT, "configs", "example1.yaml"))
p.add_argument("--reps", type=int, default=9)
a = p.parse_args()
sys.path.insert(0, os.path.abspath(a.module_dir))
import cdpr_dgp  # noqa: E402

binary_total, binary_solve, python_wall, python_solve = [], [], [], []
with tempfile.TemporaryDirectory() as d:
    for k in range(a.reps):
        out = os.path.join(d, f"run{k}")
        subprocess.run([a.binary, "solve", a.config, "--out", out, "--quiet"], check=True)
        s = json.load(open(os.path.join(out, "summary.json")))
        binary_total.append(s["time"]["total_s"])
        binary_solve.append(s["time"]["solve_s"])
        boxes = s["stats"]["boxes"]
        config = cdpr_dgp.load_config(a.config)
        t = time.perf_counter()
        r = cdpr_dgp.solve(config)
        python_wall.append(time.perf_counter() - t)
        python_solve.append(r.summary["time"]["solve_s"])
        assert r.stats["boxes"] == boxes, (r.stats["boxes"], boxes)
m = statistics.median
print(f"{os.path.basename(a.config)}: {boxes} boxes, {a.reps} runs each, alternating (medians)")
print(f"  binary: total_s {m(binary_total):.4f} s, solve_s {m(binary_solve):.4f} s")
print(f"  python: solve() wall {m(python_wall):.4f} s, its solve_s {m(python_solve):.4f} s")
print(f"  python solve() wall / binary total_s = {m(python_wall) / m(binary_total):.3f}")
print(f"  python solve() wall / binary solve_s = {m(python_wall) / m(binary_solve):.3f}")
print(f"  python solve_s / binary solve_s      = {m(python_solve) / m(binary_solve):.3f}")
