#!/usr/bin/env python3
"""End-to-end: a tiny benchmark sweep of Example 2, its plots, its rerun and the trace model.

- scripts/sweep on a sweep of Example 2 with K = 1 and K = 2 (formulation R1, and R9, which the
  binary refuses), a traced K = 2 run and a weak-scaling batch run: one CSV row per run, the ok
  rows with Example 2's 5 certified solutions and one box count (the search is deterministic), the refused ones with status error
  and the binary's message, each run's summary.json kept (and trace.csv for the traced run);
- a rerun adds no row: the ok rows stay as they are, the error rows are run again and replaced;
- scripts/plot writes strong_scaling.png, formulations.png, model.png (valid PNGs) and report.md,
  which says "no data" where there is none;
- scripts/trace-model replays the trace with 1, 2 and 4 workers against the measured runs;
- bad input: an unknown sweep key and a trace-less folder are refused with status 2.

Skipped (exit 77) when a script cannot set up its Python environment (exit 3: no venv, no pip).
Every command that may start mpirun runs through mpi_common.run_group (killed on time-out).

Usage: e2e_sweep.py CDPR_DGP SOURCE_DIR
"""
import csv
import os
import sys
import tempfile

from e2e_plot_poses import check_png
from mpi_common import launcher_env, run_group
from verdict import finish

SKIP = 77


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    binary, source = sys.argv[1:]
    env = launcher_env(binary)
    scripts = os.path.join(source, "scripts")
    failures = []

    def script(name, *args, timeout=300):
        r = run_group([sys.executable, os.path.join(scripts, name), *args], timeout, env=env)
        if r.timed_out:
            finish(failures + [f"{name} {' '.join(args)}: no answer in {timeout} s"])
        if r.returncode == 3:
            print(f"SKIP: {name} could not set up its Python environment: {r.stderr.strip()}")
            sys.exit(SKIP)
        return r

    with tempfile.TemporaryDirectory(prefix="cdpr-sweep-") as tmp:
        out = os.path.join(tmp, "out")
        sweep = os.path.join(tmp, "tiny.yaml")
        example2 = os.path.join(source, "configs", "example2.yaml")
        with open(sweep, "w", encoding="utf-8") as f:
            f.write(f"output: {out}\nproblems: [{example2}]\ntimeout_s: 120\nsets:\n"
                    "  - {name: strong, ranks: [1, 2], formulations: [R1, R9]}\n"
                    "  - {name: model, ranks: [2], bisections_per_job: [1000], trace: true}\n"
                    "  - name: weak\n    ranks: [2]\n"
                    "    batch: {instances_per_worker: 1, rho1: [7.5, 7.5], rho2: [10, 10], rho3: [9.5, 9.5]}\n")
        first = script("sweep", sweep)
        if first.returncode != 1:  # the R9 rows failed
            failures.append(f"sweep: exit status {first.returncode}, expected 1; stderr {first.stderr!r}")
        csv_path = os.path.join(out, "sweep.csv")
        with open(csv_path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        runs = {(r["set"], r["formulation"], r["ranks"]): r for r in rows}
        if len(rows) != 6 or len(runs) != 6:
            failures.append(f"{len(rows)} rows, expected 6: {sorted(runs)}")
        serial_boxes = runs.get(("strong", "R1", "1"), {}).get("boxes", "")
        if not serial_boxes.isdigit() or int(serial_boxes) == 0:
            failures.append(f"serial row: boxes {serial_boxes!r}")
        for key in [("strong", "R1", "1"), ("strong", "R1", "2"), ("model", "R1", "2")]:
            r = runs.get(key, {})
            if (r.get("status"), r.get("solutions"), r.get("certified"), r.get("boxes")) != ("ok", "5", "5", serial_boxes):
                failures.append(f"row {key}: {r}")
            elif not os.path.isfile(os.path.join(r["run_dir"], "summary.json")):
                failures.append(f"row {key}: no summary.json in {r['run_dir']}")
            elif not (float(r["solve_s"]) > 0 and float(r["wall_s"]) >= float(r["solve_s"])):
                failures.append(f"row {key}: wall_s {r['wall_s']}, solve_s {r['solve_s']}")
        k2 = runs.get(("strong", "R1", "2"), {})
        if k2 and not (len(k2["rank_busy_share"].split(";")) == 2 and int(k2["messages"]) > 0 and int(k2["bytes"]) > 0):
            failures.append(f"K=2 row: rank_busy_share {k2['rank_busy_share']!r}, messages {k2['messages']}, bytes {k2['bytes']}")
        for key in [("strong", "R9", "1"), ("strong", "R9", "2")]:
            r = runs.get(key, {})
            if r.get("status") != "error" or "error" not in r.get("message", ""):
                failures.append(f"row {key} should be an error with the binary's message: {r}")
        weak = runs.get(("weak", "R1", "2"), {})
        if weak.get("instances") != "1" or not (weak.get("status") == "ok" or weak.get("message")):
            failures.append(f"weak-scaling row: {weak}")
        traced = runs.get(("model", "R1", "2"), {})
        trace_dir = traced.get("run_dir", "")
        if not os.path.isfile(os.path.join(trace_dir, "trace.csv")):
            failures.append(f"no trace.csv in {trace_dir}")

        again = script("sweep", sweep)
        with open(csv_path, newline="", encoding="utf-8") as f:
            rerows = list(csv.DictReader(f))
        if len(rerows) != len(rows):
            failures.append(f"the rerun changed the rows from {len(rows)} to {len(rerows)}")
        ok_before = [r for r in rows if r["status"] == "ok"]
        if [r for r in rerows if r["status"] == "ok"][:len(ok_before)] != ok_before:
            failures.append("the rerun changed the ok rows")
        if f"{len(ok_before)} done already" not in again.stdout:
            failures.append(f"the rerun did not skip the {len(ok_before)} ok runs: {again.stdout!r}")

        model_csv = os.path.join(tmp, "model.csv")
        measured = [runs[k]["run_dir"] for k in [("strong", "R1", "1"), ("strong", "R1", "2")] if k in runs]
        m = script("trace-model", trace_dir, "--workers", "1", "2", "4", "--measured", *measured, "--csv", model_csv)
        if m.returncode != 0 or "model error" not in m.stdout:
            failures.append(f"trace-model: exit {m.returncode}, stdout {m.stdout!r}, stderr {m.stderr!r}")
        else:
            with open(model_csv, newline="", encoding="utf-8") as f:
                predicted = {r["workers"]: float(r["solve_s"]) for r in csv.DictReader(f)}
            if sorted(predicted) != ["1", "2", "4"] or not all(t > 0 for t in predicted.values()):
                failures.append(f"trace-model --csv: {predicted}")

        plots = os.path.join(tmp, "plots")
        p = script("plot", csv_path, "--out", plots, "--model", model_csv)
        if p.returncode != 0:
            failures.append(f"plot: exit {p.returncode}, stderr {p.stderr!r}")
        else:
            want = ["strong_scaling.png", "formulations.png", "model.png", "report.md"]
            if weak.get("status") == "ok":  # a binary with cables.batch: the weak-scaling plot too
                want.insert(0, "weak_scaling.png")
            if sorted(os.listdir(plots)) != sorted(want):
                failures.append(f"{plots} holds {sorted(os.listdir(plots))}, expected {sorted(want)}")
            for name in want[:-1]:
                if os.path.exists(os.path.join(plots, name)):
                    check_png(os.path.join(plots, name))
            with open(os.path.join(plots, "report.md"), encoding="utf-8") as f:
                report = f.read()
            for text in ["## Strong scaling", "## Weak scaling", "no data", "| example2 | R1 | 10000 | 2 |",
                         "Runs without a result"]:
                if text not in report:
                    failures.append(f"report.md lacks {text!r}")

        with open(sweep, "a", encoding="utf-8") as f:
            f.write("rank: [3]\n")
        bad = script("sweep", sweep)
        if bad.returncode != 2 or "unknown keys ['rank']" not in bad.stderr:
            failures.append(f"sweep with a misspelt key: exit {bad.returncode}, stderr {bad.stderr!r}")
        bad = script("trace-model", tmp)
        if bad.returncode != 2 or "trace.csv" not in bad.stderr:
            failures.append(f"trace-model on a folder without a trace: exit {bad.returncode}, stderr {bad.stderr!r}")
    finish(failures)


if __name__ == "__main__":
    main()
