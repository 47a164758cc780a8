#!/usr/bin/env python3
"""End-to-end: search.slack_cables (--slack-cables) on the paper's Example 2. The all-taut
solutions are those of the run without it; every two-taut solution (taut 23, 13 or 12) has its
slack cable's tension 0 and slack margin rho_j - |b_j - A_j| >= 0, and passes an equilibrium check
that shares nothing with the solver (scripts/equilibrium_check.py: the taut cables' lengths, the
slack cable's inequality, force and moment balance with the taut cables); the counts per taut
set are in summary.json; mpirun -np 3 gives the serial solutions; a max_boxes limit stops the
run part-way (pending.csv has a taut column) and --resume finishes it with the same solutions.
Across the taut/slack transition: the equilibria hanging on cables 1 and 2 do not depend on
rho3, so a batch over rho3 below 9.5 must have exactly those of the rho3 = 9.5 run whose cable 3
distance d3 = 9.5 - slack3 is below rho3, at the same poses: the counts change at those d3. At
rho3 = d3 itself the pose is on the border (tau3 = 0 with cable 3 exactly at its length): found
by the all-taut search and by the one with cable 3 slack, it is reported once, with both flags.

Usage: e2e_slack_cables.py CDPR_DGP MPIRUN_CDPR SOURCE_DIR
"""
import csv
import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from equilibrium_check import problems  # noqa: E402
from mpi_common import compare_solutions, launcher_env, read_solutions, run_group  # noqa: E402
from verdict import finish  # noqa: E402

TIMEOUT_S = 300
NAMES = ["x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3", "tau1", "tau2", "tau3"]
ROBOT = {"base": [[0, 0, 0], [10, 0, 0], [0, 12, 0]],
         "platform": [[0, 0, 0], [9.899494936611665, 0, 0], [4.949747468305833, 4.949747468305833, 7]],
         "center_of_mass": [4.949747468305833, 4.949747468305833, 0], "load": [0, 0, 1],
         "lengths": [7.5, 10.0, 9.5]}


def main():
    binary, launcher, source = (os.path.abspath(a) for a in sys.argv[1:4])
    env = launcher_env(binary)
    failures = []
    config = os.path.join(source, "configs", "example2.yaml")
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-slack-") as cwd:
        def solve(cmd, out, extra=(), expect=0):
            r = run_group(cmd + ["solve", config, "--out", out, "--quiet", *extra], TIMEOUT_S, env=env, cwd=cwd)
            if r.timed_out or r.returncode != expect:
                failures.append(f"{' '.join(cmd[-3:])} {out}: exit status {r.returncode} (expected {expect}; "
                                f"timed out: {r.timed_out}); {r.stderr.strip()!r}")
                return None
            return read_solutions(os.path.join(cwd, out, "solutions.csv"))

        taut_only = solve([binary], "taut")
        full = solve([binary], "full", ["--slack-cables"])
        if taut_only is None or full is None:
            finish(failures)
        taut_rows = [dict(r, id=str(k)) for k, r in enumerate((r for r in full if r["taut"] == "123"), 1)]
        failures += [f"all-taut rows: {p}" for p in compare_solutions(taut_only, taut_rows)]
        by_taut = {t: 0 for t in ("123", "23", "13", "12")}
        for r in full:
            by_taut[r["taut"]] += 1
            if r["taut"] == "123":
                continue
            slack = "123".index(next(c for c in "123" if c not in r["taut"]))
            point = [float(r[n]) for n in NAMES]
            margin = float(r[f"slack{slack + 1}"])
            distance = sum((point[3 * slack + k] - ROBOT["base"][slack][k]) ** 2 for k in range(3)) ** 0.5
            if r["status"] != "certified" or margin < 0 or abs(margin - (ROBOT["lengths"][slack] - distance)) > 1e-12:
                failures.append(f"row {r['id']} (taut {r['taut']}): {r['status']}, slack margin {margin} for distance {distance}")
            failures += [f"row {r['id']} (taut {r['taut']}): {p}" for p in problems(ROBOT, point, 1e-8, slack)]
        two_taut = sum(by_taut[t] for t in ("23", "13", "12"))
        print(f"  Example 2 with slack cables: {len(full)} solutions, per taut set {by_taut}")
        if two_taut == 0:
            failures.append("no two-taut solution on Example 2")
        with open(os.path.join(cwd, "full", "summary.json"), encoding="utf-8") as f:
            s = json.load(f)
        if s["counts"].get("taut") != by_taut:
            failures.append(f"summary.json counts.taut {s['counts'].get('taut')}, the rows say {by_taut}")
        # The one-cable families: Example 2 has one inverted family per cable (G above b_i, an
        # arc each); their poses hang on one cable: b_i = A_i + rho_i along the load.
        with open(os.path.join(cwd, "full", "families.csv"), newline="", encoding="utf-8") as f:
            families = list(csv.DictReader(f))
        print(f"  families.csv: {[(r['cable'], r['kind'], r['status']) for r in families]}")
        if [(r["cable"], r["kind"], r["status"]) for r in families] != [(c, "inverted", "certified") for c in "123"] or \
                s["counts"].get("family_arcs") != len(families):
            failures.append(f"families.csv {families}, counts.family_arcs {s['counts'].get('family_arcs')}")
        for r in families:
            i = int(r["cable"]) - 1
            b = [float(r[f"{c}{i + 1}"]) for c in "xyz"]
            want = [ROBOT["base"][i][k] + ROBOT["lengths"][i] * ROBOT["load"][k] for k in range(3)]
            if max(abs(x - y) for x, y in zip(b, want)) > 1e-12 or float(r[f"tau{i + 1}"]) != 1.0:
                failures.append(f"family {r['family']}: b{i + 1} = {b}, not {want}, or tau{i + 1} = {r[f'tau{i + 1}']}")
        d3 = sorted(ROBOT["lengths"][2] - float(r["slack3"]) for r in full if r["taut"] == "12")
        grid = [x for x in (min(d3) - 0.5 + k * (ROBOT["lengths"][2] - min(d3) + 0.5) / 14 for k in range(15))
                if all(abs(x - d) > 1e-6 for d in d3)]
        batch = os.path.join(cwd, "transition.yaml")
        with open(config, encoding="utf-8") as f:
            text = f.read().replace("  lengths: [7.5, 10.0, 9.5]", "  batch:\n    lengths: " +
                                    json.dumps([[7.5, 10.0, x] for x in grid]))
        with open(batch, "w", encoding="utf-8") as f:
            f.write(text)
        with open(os.path.join(cwd, "border.yaml"), "w", encoding="utf-8") as f:
            f.write(open(config, encoding="utf-8").read().replace("  lengths: [7.5, 10.0, 9.5]",
                                                                  f"  lengths: [7.5, 10.0, {d3[0]!r}]"))
        r = run_group([binary, "solve", "border.yaml", "--out", "border", "--quiet", "--slack-cables"], TIMEOUT_S,
                      env=env, cwd=cwd)
        ref = min((r for r in full if r["taut"] == "12"), key=lambda r: 9.5 - float(r["slack3"]))
        if r.returncode != 0:
            failures.append(f"border: exit {r.returncode}: {r.stderr.strip()!r}")
        else:
            rows = read_solutions(os.path.join(cwd, "border", "solutions.csv"))
            at = [x for x in rows if max(abs(a - b) for a, b in zip(x["_point"][:9], ref["_point"][:9])) < 1e-8]
            print(f"  border rho3 = {d3[0]!r}: {[(x['taut'], x['boundary']) for x in at]}")
            if len(at) != 1 or "tau3>=0" not in at[0]["boundary"] or "slack3>=0" not in at[0]["boundary"]:
                failures.append(f"border rho3 = {d3[0]!r}: the border equilibrium is reported as "
                                f"{[(x['taut'], x['status'], x['boundary']) for x in at]}, not once with both flags")
        r = run_group([binary, "solve", batch, "--out", "transition", "--quiet", "--slack-cables"], TIMEOUT_S,
                      env=env, cwd=cwd)
        if r.returncode != 0:
            failures.append(f"transition batch: exit {r.returncode}: {r.stderr.strip()!r}")
        else:
            rows = read_solutions(os.path.join(cwd, "transition", "solutions.csv"))
            reference = [r for r in full if r["taut"] == "12"]
            counts = []
            for k, rho3 in enumerate(grid):
                mine = [r for r in rows if r["instance"] == str(k) and r["taut"] == "12"]
                want = [ref for ref, d in zip(sorted(reference, key=lambda r: 9.5 - float(r["slack3"])), d3) if d < rho3]
                counts.append(len(mine))
                if len(mine) != len(want) or any(min(max(abs(a - b) for a, b in zip(m["_point"][:9], w["_point"][:9]))
                                                     for m in mine) > 1e-9 for w in want):
                    failures.append(f"transition: rho3 = {rho3}: {len(mine)} equilibria on cables 1, 2, expected "
                                    f"{len(want)} (d3 = {d3})")
            print(f"  transition over rho3 {grid[0]:.3f} .. {grid[-1]:.3f}: taut 12 counts {counts}, d3 = {d3}")
        mpi = solve([launcher, "-np", "3"], "mpi", ["--slack-cables"])
        if mpi is not None:
            failures += [f"mpirun -np 3: {p}" for p in compare_solutions(full, mpi)]
        if solve([binary], "limited", ["--slack-cables", "--max-boxes", "4000"], expect=3) is not None:
            with open(os.path.join(cwd, "limited", "pending.csv"), newline="", encoding="utf-8") as f:
                pending = list(csv.DictReader(f))
            if not pending or set(r["taut"] for r in pending) - set(by_taut):
                failures.append(f"pending.csv of the limited run: {len(pending)} rows, taut {set(r.get('taut') for r in pending)}")
            resumed = solve([binary], "limited", ["--slack-cables", "--resume", "limited.checkpoint"])
            if resumed is not None:
                failures += [f"resumed: {p}" for p in compare_solutions(full, resumed)]
    finish(failures)


if __name__ == "__main__":
    main()
