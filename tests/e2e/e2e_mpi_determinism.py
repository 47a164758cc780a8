#!/usr/bin/env python3
"""End-to-end: the distributed solver gives the serial solver's solutions. Solves CONFIG serially
(the binary alone), then under scripts/mpirun-cdpr for each RUN ("K:N" = K ranks, N bisections per
job); each run must exit 0 with a complete summary.json and a solutions.csv with the serial rows
in the same sorted order, every coordinate within 1e-9 of the serial one, the same status per
row and enclosures meeting the serial ones.

Usage: e2e_mpi_determinism.py CDPR_DGP MPIRUN_CDPR CONFIG.yaml [--certified M] [--formulation F] RUN...
  --certified M   the serial run must also find exactly M solutions, all certified
  --formulation F passed to every solve
"""
import argparse
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import compare_solutions, launcher_env, read_solutions, run_group  # noqa: E402
from verdict import finish

TIMEOUT_S = 300


def solve(args, out, env=None):
    r = run_group(args + ["--out", out, "--quiet"], TIMEOUT_S, env=env)
    what = " ".join(os.path.basename(a) if i == 0 else a for i, a in enumerate(args))
    if r.timed_out:
        return None, f"{what}: no answer in {TIMEOUT_S} s (killed)"
    if r.returncode != 0:
        return None, f"{what}: exit status {r.returncode}, stderr: {r.stderr.strip()!r}"
    if r.stdout or r.stderr:
        return None, f"{what} --quiet printed: stdout {r.stdout!r}, stderr {r.stderr!r}"
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    if summary["status"] != "complete":
        return None, f"{what}: status {summary['status']}"
    print(f"  {what}: {summary['counts']['solutions']} solutions in {r.wall_s:.2f} s "
          f"(solve {summary['time']['solve_s']:.2f} s, {summary['stats']['boxes']} boxes)")
    return (read_solutions(os.path.join(out, "solutions.csv")), summary), None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("binary")
    p.add_argument("launcher")
    p.add_argument("config")
    p.add_argument("--certified", type=int)
    p.add_argument("--formulation")
    p.add_argument("runs", nargs="+")
    a = p.parse_args()
    env = launcher_env(a.binary)
    failures = []
    extra = ["--formulation", a.formulation] if a.formulation else []
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-mpi-") as tmp:
        ref, err = solve([a.binary, "solve", a.config] + extra, os.path.join(tmp, "serial"))
        if err:
            print("FAIL: serial run: " + err)
            sys.exit(1)
        rows, summary = ref
        if a.certified is not None:
            statuses = [r["status"] for r in rows]
            if statuses != ["certified"] * a.certified:
                print(f"FAIL: the serial run found {statuses}, expected {a.certified} certified")
                sys.exit(1)
        for run in a.runs:
            k, _, n = run.partition(":")
            args = [a.launcher, "-np", k, "solve", a.config] + extra + (["--bisections-per-job", n] if n else [])
            got, err = solve(args, os.path.join(tmp, f"k{k}-n{n or 'default'}"), env)
            if err:
                failures.append(err)
                continue
            cand_rows, cand_summary = got
            for problem in compare_solutions(rows, cand_rows):
                failures.append(f"K={k} N={n or 'default'}: {problem}")
            if cand_summary["counts"] != summary["counts"]:
                failures.append(f"K={k} N={n or 'default'}: counts {cand_summary['counts']}, serially {summary['counts']}")
            par = cand_summary.get("parallel")
            if int(k) == 1 and par is not None:
                failures.append("K=1: summary.json has a parallel section")
            if int(k) > 1 and (par is None or par.get("ranks_total") != int(k)):
                failures.append(f"K={k}: summary.json's parallel section is {par}")
            elif int(k) > 1 and n and par.get("bisections_per_job") != int(n):
                failures.append(f"K={k} N={n}: summary.json says {par.get('bisections_per_job')} bisections per job")
    finish(failures)


if __name__ == "__main__":
    main()
