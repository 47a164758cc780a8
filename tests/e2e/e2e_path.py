#!/usr/bin/env python3
"""End-to-end: a path batch (cables.batch.path) writes branches.csv, one row per solution of
solutions.csv, whose links agree both ways (next of one is previous of the other) and whose totals
are summary.json's "path"; the same path from a CSV file (path_csv) and under mpirun -np 3 gives
the same branches.csv byte for byte; scripts/plot_path writes a valid PNG, and refuses a run that
is not a path with exit 2.

scripts/plot_path is skipped (not failed) when its Python environment cannot be set up (exit 3).

Usage: e2e_path.py CDPR_DGP MPIRUN_CDPR SOURCE_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from e2e_plot_poses import check_png  # noqa: E402
from mpi_common import launcher_env, run_group  # noqa: E402
from verdict import finish  # noqa: E402

TIMEOUT_S = 600
POINTS = [[round(7.0 + 0.1 * k, 4), 10.0, 9.0] for k in range(8)]


def main():
    binary, launcher, source = (os.path.abspath(a) for a in sys.argv[1:4])
    env = launcher_env(binary)
    failures = []
    with open(os.path.join(source, "configs", "example2_path.yaml"), encoding="utf-8") as f:
        text = f.read()
    head, rest = text.split("    path:", 1)
    tail = rest[rest.index("search:"):]
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-path-") as cwd:
        def write(name, body):
            with open(os.path.join(cwd, name), "w", encoding="utf-8") as f:
                f.write(body)

        write("path.yaml", head + "    path: " + json.dumps(POINTS) + "\n" + tail)
        write("points.csv", "rho1,rho2,rho3\n" + "".join(f"{a},{b},{c}\n" for a, b, c in POINTS))
        write("from_csv.yaml", head + "    path_csv: points.csv\n" + tail)
        runs = {"serial": [binary, "solve", "path.yaml"], "csv": [binary, "solve", "from_csv.yaml"],
                "mpi": [launcher, "-np", "3", "solve", "path.yaml"]}
        for out, cmd in runs.items():
            r = run_group(cmd + ["--out", out], TIMEOUT_S, env=env, cwd=cwd)
            if r.timed_out or r.returncode != 0:
                failures.append(f"{out}: exit status {r.returncode} (timed out: {r.timed_out}): {r.stderr.strip()!r}")
                finish(failures)
            if out == "serial" and "Path: " not in r.stdout:
                failures.append(f"serial: no Path line in the output: {r.stdout[-400:]!r}")

        def read(out, name):
            with open(os.path.join(cwd, out, name), newline="", encoding="utf-8") as f:
                return list(csv.DictReader(f))

        rows, sols = read("serial", "branches.csv"), read("serial", "solutions.csv")
        with open(os.path.join(cwd, "serial", "summary.json"), encoding="utf-8") as f:
            path = json.load(f)["path"]
        if [(r["instance"], r["id"]) for r in rows] != [(s["instance"], s["id"]) for s in sols]:
            failures.append("branches.csv rows are not those of solutions.csv")
        at = {(int(r["instance"]), int(r["id"])): r for r in rows}
        links = 0
        for (k, i), r in at.items():
            if r["next"].isdigit():
                links += 1
                other = at.get((k + 1, int(r["next"])))
                if other is None or other["previous"] != str(i) or other["branch"] != r["branch"]:
                    failures.append(f"instance {k} solution {i}: next {r['next']} does not link back: {other}")
            elif k < len(POINTS) - 1 and r["next"] not in ("vanishes", "unmatched"):
                failures.append(f"instance {k} solution {i}: next {r['next']!r}")
        counted = {"links": links, "branches": len({r["branch"] for r in rows}), "segments": len(POINTS) - 1,
                   "links_staying": sum(r["stays"] == "1" for r in rows),
                   "appears": sum(r["previous"] == "appears" for r in rows),
                   "vanishes": sum(r["next"] == "vanishes" for r in rows)}
        for key, value in counted.items():
            if path[key] != value:
                failures.append(f"summary.json path.{key} = {path[key]}, branches.csv says {value}")
        if links < 30 or counted["links_staying"] < links - 4:
            failures.append(f"only {links} links proved on a fine path of Example 2, {counted['links_staying']} staying")
        if any((r["stays"] != "") != r["next"].isdigit() for r in rows):
            failures.append("a stays value without a link, or a link without one")
        print(f"  {len(rows)} solutions, {links} links, {counted['branches']} branches; summary {path}")
        serial_text = open(os.path.join(cwd, "serial", "branches.csv"), encoding="utf-8").read()
        for out in ("csv", "mpi"):
            if open(os.path.join(cwd, out, "branches.csv"), encoding="utf-8").read() != serial_text:
                failures.append(f"{out}: branches.csv differs from the serial run's")

        script = os.path.join(source, "scripts", "plot_path")
        r = subprocess.run([sys.executable, script, os.path.join(cwd, "serial")], capture_output=True, text=True, timeout=TIMEOUT_S)
        if r.returncode == 3:
            print(f"  plot_path skipped: its Python environment could not be set up: {r.stderr.strip()}")
        elif r.returncode != 0 or r.stdout.strip() != os.path.join(cwd, "serial", "path.png"):
            failures.append(f"plot_path: exit status {r.returncode}, stdout {r.stdout!r}, stderr {r.stderr!r}")
        else:
            check_png(os.path.join(cwd, "serial", "path.png"))  # exits with the reason when it is not
        write("single.yaml", head.replace("  batch:\n", "  lengths: [7.5, 10, 9]\n") + tail)
        subprocess.run([binary, "solve", "single.yaml", "--out", "single", "--quiet"], cwd=cwd, check=False)
        for args in ([os.path.join(cwd, "single")], [os.path.join(cwd, "serial"), "--y", "nothing"]):
            r = subprocess.run([sys.executable, script] + args, capture_output=True, text=True, timeout=TIMEOUT_S)
            if r.returncode != 2 or len(r.stderr.strip().splitlines()) != 1 or not r.stderr.startswith("plot_path: error: "):
                failures.append(f"plot_path {args}: exit status {r.returncode}, stderr {r.stderr!r} (expected 2 and one line)")
    finish(failures)


if __name__ == "__main__":
    main()
