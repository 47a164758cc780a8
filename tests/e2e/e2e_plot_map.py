#!/usr/bin/env python3
"""End-to-end: solve a 3 x 3 grid batch of Example 2's robot with slack cables, then
`scripts/plot_map OUT` must write map_solutions.png, map_stable.png and map_taut.png (valid PNGs)
into OUT/map/ and list them; the same on a run that a box limit stopped part-way (its incomplete
instances read as such); bad input is refused with exit 2 and one line.

Skipped (exit 77, CTest's SKIP_RETURN_CODE) when the script reports that it could not set up its
Python environment (exit 3), with the reason printed.

Usage: e2e_plot_map.py CDPR_DGP SOURCE_DIR
"""
import importlib.util
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from e2e_plot_poses import SKIP, check_png, fail  # noqa: E402

GRID = "    grid: {rho1: [7.3, 7.7, 3], rho2: [10.0, 10.0, 1], rho3: [9.3, 9.7, 3]}\n"


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    binary, source = sys.argv[1:]
    script = os.path.join(source, "scripts", "plot_map")
    spec = importlib.util.spec_from_file_location("map_plot", os.path.join(source, "python", "cdpr_dgp", "map_plot.py"))
    map_plot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(map_plot)
    with open(os.path.join(source, "configs", "example2_map.yaml"), encoding="utf-8") as f:
        text = f.read()
    lines = [GRID if line.startswith("    grid:") else line for line in text.splitlines(keepends=True)]
    with tempfile.TemporaryDirectory(prefix="cdpr-map-") as tmp:
        config = os.path.join(tmp, "grid.yaml")
        with open(config, "w", encoding="utf-8") as f:
            f.write("".join(lines))
        with open(os.path.join(tmp, "limited.yaml"), "w", encoding="utf-8") as f:
            f.write("".join(lines) + "solver:\n  max_boxes: 40000\n")
        runs = {}
        for name, cfg, status in (("full", config, 0), ("limited", os.path.join(tmp, "limited.yaml"), 3)):
            out = os.path.join(tmp, name)
            r = subprocess.run([binary, "solve", cfg, "--out", out, "--quiet"], capture_output=True, text=True,
                               timeout=600)
            if r.returncode != status:
                fail(f"cdpr-dgp solve {name}: exit status {r.returncode} (expected {status}), stderr: {r.stderr}")
            with open(os.path.join(out, "instances.csv"), encoding="utf-8") as f:
                instances_text = f.read()
            with open(os.path.join(out, "solutions.csv"), encoding="utf-8") as f:
                runs[name] = (out, map_plot.instances_from_csv(instances_text, f.read(), slack=True))
        full, limited = runs["full"][1], runs["limited"][1]
        if len(full) != 9 or any(i["status"] != "complete" for i in full):
            fail(f"the full run: {[(i['rho'], i['status']) for i in full]}")
        if not any(i["solutions"] > 0 for i in full) or not all(sum(i["taut"].values()) == i["solutions"] for i in full):
            fail(f"the full run's counts per taut set do not add up: {full}")
        undecided = [i for i in limited if i["status"] != "complete"]
        if not undecided or len(undecided) == len(limited):
            fail(f"the limited run should stop part-way: {[i['status'] for i in limited]}")
        data = map_plot.map_data(full)
        if not data["grid"] or (data["x"], data["y"], data["z"]) != ("rho1", "rho3", "rho2"):
            fail(f"map_data: {data['x']}, {data['y']}, {data['z']}, grid {data['grid']}")
        for name in ("full", "limited"):
            out = runs[name][0]
            plot = subprocess.run([sys.executable, script, out], capture_output=True, text=True, timeout=1200)
            if plot.returncode == 3:
                print("SKIP: plot_map could not set up its Python environment: " + plot.stderr.strip())
                sys.exit(SKIP)
            if plot.returncode != 0:
                fail(f"plot_map {name}: exit status {plot.returncode}, stdout {plot.stdout!r}, stderr {plot.stderr!r}")
            want = [os.path.join(out, "map", f"map_{k}.png") for k in ("solutions", "stable", "taut")]
            if plot.stdout.split() != want:
                fail(f"plot_map {name} listed {plot.stdout.split()}, expected {want}")
            for p in want:
                check_png(p)
        # Bad input, each refused with exit 2 and one line naming the problem.
        single = os.path.join(tmp, "single")
        r = subprocess.run([binary, "solve", os.path.join(source, "configs", "example2.yaml"), "--out", single, "--quiet"],
                           capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            fail(f"cdpr-dgp solve example2: exit status {r.returncode}")
        for args, needle in (([single], "batch"), ([tmp], "summary.json"),
                             ([runs["full"][0], "--x", "rho1", "--y", "rho1"], "differ"),
                             ([runs["full"][0], "--slices", "0"], "slices")):
            bad = subprocess.run([sys.executable, script, *args], capture_output=True, text=True, timeout=60)
            if bad.returncode != 2 or needle not in bad.stderr or len(bad.stderr.strip().splitlines()) != 1:
                fail(f"plot_map {args}: exit {bad.returncode}, stderr {bad.stderr!r} (expected 2 and {needle!r})")
    print("PASS")


if __name__ == "__main__":
    main()
