#!/usr/bin/env python3
"""End-to-end: equilibria on a bound of the requested domain are reported, flagged, by every
formulation, serially and under mpirun. For CONFIG, each run must be complete and its
solutions.csv must hold exactly the EXPECTED rows (every coordinate within 1e-8, all certified,
the `boundary` column as expected), each an equilibrium by an independent check (below), with
its point inside the requested box.

Usage: e2e_boundary.py CDPR_DGP MPIRUN_CDPR CONFIG.yaml EXPECTED.txt RUN...
  RUN: "F" (formulation F, serial) or "F:K" (formulation F under mpirun -np K)

EXPECTED.txt: per line the 12 numbers x1 .. tau3 and the boundary text ("-": none).
The independent check uses the config's own numbers, not the solver's equations: the rotation is
rebuilt from the three platform points, then cable lengths, platform distances, and the force
and moment balance of the cables and the load about A1 are checked in the input frame.
"""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import NAMES, launcher_env, read_solutions, run_group  # noqa: E402
from verdict import finish  # noqa: E402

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


def sub(a, b): return [x - y for x, y in zip(a, b)]
def add(a, b): return [x + y for x, y in zip(a, b)]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def scale(s, a): return [s * x for x in a]
def norm(a): return math.sqrt(dot(a, a))


def frame(p):
    """An orthonormal frame (3 columns) built from three points."""
    u = sub(p[1], p[0])
    e1 = scale(1 / norm(u), u)
    w = cross(u, sub(p[2], p[0]))
    e3 = scale(1 / norm(w), w)
    return [e1, cross(e3, e1), e3]


def equilibrium_problems(robot, point):
    """What is wrong with point as an equilibrium of robot (empty: nothing, to 1e-9 relative)."""
    a, bp, rho, load = robot["base"], robot["platform"], robot["lengths"], robot["load"]
    b = [point[3 * i:3 * i + 3] for i in range(3)]
    tau = point[9:12]
    problems = []
    for i in range(3):
        if abs(norm(sub(b[i], a[i])) - rho[i]) > 1e-9 * rho[i]:
            problems.append(f"cable {i + 1} has length {norm(sub(b[i], a[i]))}, not {rho[i]}")
        for j in range(i + 1, 3):
            want = norm(sub(bp[j], bp[i]))
            if abs(norm(sub(b[j], b[i])) - want) > 1e-9 * want:
                problems.append(f"platform points {i + 1}, {j + 1} are {norm(sub(b[j], b[i]))} apart, not {want}")
        if tau[i] < -1e-12 * norm(load):
            problems.append(f"tau{i + 1} = {tau[i]} < 0")
    # g = b1 + R (g' - b1'), R mapping the platform frame's triad onto the posed one.
    fp, fb = frame(bp), frame(b)
    local = [dot(sub(robot["center_of_mass"], bp[0]), e) for e in fp]
    g = add(b[0], add(add(scale(local[0], fb[0]), scale(local[1], fb[1])), scale(local[2], fb[2])))
    force, moment = list(load), cross(sub(g, a[0]), load)
    for i in range(3):
        f = scale(tau[i] / rho[i], sub(a[i], b[i]))
        force = add(force, f)
        moment = add(moment, cross(sub(b[i], a[0]), f))
    size = norm(load) * (1 + max(rho))
    if norm(force) > 1e-9 * norm(load) or norm(moment) > 1e-9 * size:
        problems.append(f"not balanced: force {force}, moment {moment}")
    return problems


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
                for p in equilibrium_problems(robot, row["_point"]):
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
