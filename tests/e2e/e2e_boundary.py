#!/usr/bin/env python3
"""End-to-end: equilibria on a bound of the requested domain are reported, flagged, by every
formulation, serially and under mpirun. For CONFIG, each run must be complete and its
solutions.csv must hold exactly the EXPECTED rows (every coordinate within 1e-8, all certified,
the `boundary` column as expected), each an equilibrium by an independent check (below), with
its point inside the requested box.

Usage: e2e_boundary.py CDPR_DGP MPIRUN_CDPR CONFIG.yaml EXPECTED.txt RUN...
  RUN: "F" (formulation F, serial) or "F:K" (formulation F under mpirun -np K)

EXPECTED.txt: per line the 12 numbers x1 .. tau3 and the boundary text ("-": none).
Every row must pass the independent check of scripts/equilibrium_check.py (the config's own
numbers, not the solver's equations).
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import NAMES, launcher_env, read_solutions, run_group  # noqa: E402
from verdict import finish  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import equilibrium_check  # noqa: E402

TIMEOUT_S = 300


def read_config(path):
    """The few keys these configs use, parsed without PyYAML (flow lists of numbers)."""
    import ast
    import re
    text = open(path, encoding="utf-8").read()
    def value(key):
        m = re.search(r"^\s*" + key + r":\s*(\[.*\])", text, re.M)
        return ast.literal_eval(m.group(1))
    return {k: value(k) for k in ["base", "platform", "center_of_mass", "load", "lengths"]}


def read_expected(path):
    rows = []
    for line in open(path, encoding="utf-8"):
        line = line.split("#", 1)[0].split()
        if line:
            rows.append(([float(v) for v in line[:12]], "" if line[12] == "-" else line[12]))
    return rows


def main():
    if len(sys.argv) < 6:
        print(__doc__)
        return 2
    binary, launcher, config, expected_file = sys.argv[1:5]
    robot = read_config(config)
    expected = read_expected(expected_file)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for run in sys.argv[5:]:
            formulation, _, ranks = run.partition(":")
            out = os.path.join(tmp, run.replace(":", "_"))
            args = ([launcher, "-np", ranks] if ranks else []) + [binary if not ranks else "", "solve", config]
            args = [a for a in args if a] + ["--formulation", formulation, "--out", out, "--quiet"]
            r = run_group(args, TIMEOUT_S, env=launcher_env(binary))
            if r.timed_out or r.returncode != 0:
                failures.append(f"{run}: exit status {r.returncode} (timed out: {r.timed_out}), stderr {r.stderr.strip()!r}")
                continue
            summary = json.load(open(os.path.join(out, "summary.json"), encoding="utf-8"))
            rows = read_solutions(os.path.join(out, "solutions.csv"))
            n_bound = sum(1 for _, bnd in expected if bnd)
            want = {"solutions": len(expected), "certified": len(expected), "uncertain": 0, "boundary": n_bound,
                    "verified": len(expected)}
            got = {k: summary["counts"].get(k) for k in want}
            if summary["status"] != "complete" or got != want:
                failures.append(f"{run}: status {summary['status']}, counts {summary['counts']}, expected {want}")
            used = set()
            for point, bnd in expected:
                match = [k for k, row in enumerate(rows) if k not in used
                         and max(abs(x - y) for x, y in zip(row["_point"], point)) <= 1e-8]
                if not match:
                    failures.append(f"{run}: expected equilibrium {point} ({bnd or 'inside'}) not reported")
                    continue
                row = rows[match[0]]
                used.add(match[0])
                if row["status"] != "certified" or row["boundary"] != bnd:
                    failures.append(f"{run}: row {row['id']} is {row['status']} with boundary {row['boundary']!r}, "
                                    f"expected certified with {bnd!r}")
            for k, row in enumerate(rows):
                if k not in used:
                    failures.append(f"{run}: extra row {row['id']}: {row['_point']}")
                for p in equilibrium_check.problems(robot, row["_point"]):
                    failures.append(f"{run}: row {row['id']}: {p}")
                for n, v in zip(NAMES, row["_point"]):
                    lo, hi = summary["domain"]["requested"][n]
                    if not lo <= v <= hi:
                        failures.append(f"{run}: row {row['id']}: {n} = {v} outside the requested [{lo}, {hi}]")
            print(f"  {run}: {len(rows)} solutions, counts {summary['counts']}")
    finish(failures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
