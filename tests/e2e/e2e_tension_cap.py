#!/usr/bin/env python3
"""End-to-end: no silent cap on the tensions. A population robot (data/heavy_tension.yaml) has an
equilibrium with tau1 = 3.38 |load|, which a cap of 2 |load| (the old default) dropped.

- By default (no search.tension_max) every equilibrium is found, that one included, with the
  formulation (R1, the default) recorded in summary.json, and no cap count.
- R2 and R3 asked for explicitly without a cap find the same equilibria.
- With --tension-max 2 |load| it is not found, and the run's final line says that the tensions
  were capped and how many boxes the cap discarded (summary.json stats.discarded_beyond_cap).

Usage: e2e_tension_cap.py CDPR_DGP SOURCE_DIR
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def solve(binary, config, out, *extra):
    r = subprocess.run([binary, "solve", config, "--out", out, *extra], capture_output=True, text=True, timeout=600)
    summary = json.load(open(os.path.join(out, "summary.json"), encoding="utf-8")) if r.returncode == 0 else {}
    rows = list(csv.DictReader(open(os.path.join(out, "solutions.csv"), encoding="utf-8"))) if r.returncode == 0 else []
    return r, summary, rows


def main():
    binary, source = sys.argv[1:3]
    config = os.path.join(source, "tests", "e2e", "data", "heavy_tension.yaml")
    known = [float(v) for v in open(config, encoding="utf-8").read().split("# known: ")[1].split("\n")[0].split()]
    failures = []

    def has_known(rows):
        names = [f"{c}{i}" for i in (1, 2, 3) for c in "xyz"] + ["tau1", "tau2", "tau3"]
        return any(all(abs(float(row[n]) - k) < 1e-6 * max(1.0, abs(k)) for n, k in zip(names, known)) for row in rows)

    with tempfile.TemporaryDirectory() as tmp:
        r, summary, rows = solve(binary, config, os.path.join(tmp, "default"))
        if r.returncode != 0:
            failures.append(f"default: exit {r.returncode}: {r.stderr.strip()}")
        else:
            if not has_known(rows):
                failures.append(f"default: the known equilibrium (tau1 {known[9]:.3f} N) is not among {len(rows)} solutions")
            if summary["formulation"] != {"used": "R1", "chosen_by": "default"}:
                failures.append(f"default: formulation {summary['formulation']}")
            if "above the cap" in r.stdout:
                failures.append(f"default: a cap count without a cap: {r.stdout.strip().splitlines()[-1:]}")
            count = len(rows)
            print(f"  default: {count} equilibria, the known one among them, {summary['formulation']}")
            for f in ("R2", "R3"):
                rf, sf, rows_f = solve(binary, config, os.path.join(tmp, f), "--formulation", f)
                if rf.returncode != 0 or len(rows_f) != count or not has_known(rows_f):
                    failures.append(f"{f} without a cap: exit {rf.returncode}, {len(rows_f)} solutions (want {count})")

        text = open(config, encoding="utf-8").read()
        load = math.sqrt(sum(float(v) ** 2 for v in text.split("load: [")[1].split("]")[0].split(",")))
        cap = repr(2 * load)
        r, summary, rows = solve(binary, config, os.path.join(tmp, "capped"), "--tension-max", cap)
        if r.returncode != 0:
            failures.append(f"capped: exit {r.returncode}: {r.stderr.strip()}")
        else:
            if has_known(rows):
                failures.append("capped: the equilibrium above the cap was reported")
            lines = r.stdout.strip().splitlines()
            discarded = summary["stats"]["discarded_beyond_cap"]
            want = f" boxes ({discarded} discarded for needing a tension above the cap of {cap} N, search.tension_max); written to "
            if not lines or want not in lines[-1]:
                failures.append(f"capped: want the final line to hold {want!r}, got {lines[-1:]}")
            print(f"  capped at {cap} N: {len(rows)} equilibria, {discarded} boxes discarded beyond the cap")
    finish(failures)


if __name__ == "__main__":
    main()
