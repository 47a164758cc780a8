#!/usr/bin/env python3
"""End-to-end: the phase after the search obeys the limits, and --resume finishes it.

Example 1 with R3 and epsilon 0.5 leaves uncertain pose boxes, whose lift to R1 runs R1 searches
after the search. With solver.max_boxes a little above the search's own box count, the search
completes and the lift is stopped: exit status 3, status `incomplete`, pending.stopped_in `report`,
the final line says so; --resume (the printed command) then ends `complete` with exactly the
solutions of an uninterrupted run.

Usage: e2e_lift_limits.py CDPR_DGP SOURCE_DIR
"""
import csv
import json
import os
import shlex
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def rows(out):
    with open(os.path.join(out, "solutions.csv"), encoding="utf-8") as fh:
        return [{k: v for k, v in r.items() if k != "id"} for r in csv.DictReader(fh)]


def summary(out):
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as fh:
        return json.load(fh)


def main():
    binary, source = (os.path.abspath(a) for a in sys.argv[1:3])
    config = os.path.join(source, "configs", "example1.yaml")
    base = ["--formulation", "R3", "--epsilon", "0.5"]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        whole = os.path.join(tmp, "whole")
        r = subprocess.run([binary, "solve", config, "--out", whole, "--quiet", *base], capture_output=True, text=True,
                           timeout=300)
        if r.returncode != 0:
            finish([f"uninterrupted run: exit {r.returncode}: {r.stderr.strip()}"])
        search_boxes = summary(whole)["stats"]["boxes"]
        want = rows(whole)

        out = os.path.join(tmp, "stopped")
        r = subprocess.run([binary, "solve", config, "--out", out, *base, "--max-boxes", str(search_boxes + 500)],
                           capture_output=True, text=True, timeout=300, cwd=tmp)
        s = summary(out)
        pending = s.get("pending", {})
        if r.returncode != 3 or s["status"] != "incomplete" or pending.get("stopped_in") != "report":
            failures.append(f"stopped in the lift: exit {r.returncode}, status {s['status']}, pending {pending}")
        if s["stats"]["boxes"] != search_boxes:
            failures.append(f"the search should have completed: {s['stats']['boxes']} boxes, want {search_boxes}")
        line = [ln for ln in r.stdout.splitlines() if ln.startswith("INCOMPLETE")]
        if not line or "while reporting the solutions" not in line[0] or "go on with: " not in line[0]:
            failures.append(f"the INCOMPLETE line: {line}")
        else:
            print("  " + line[0])
            resume = shlex.split(line[0].split("go on with: ", 1)[1])
            resume[0] = binary  # the printed command names the binary as it was started
            r2 = subprocess.run(resume + ["--quiet"], capture_output=True, text=True, timeout=300, cwd=tmp)
            if r2.returncode != 0 or summary(out)["status"] != "complete":
                failures.append(f"resume: exit {r2.returncode}, {r2.stderr.strip()}")
            elif rows(out) != want:
                failures.append(f"resumed: {len(rows(out))} rows, not the uninterrupted run's {len(want)}")
            else:
                print(f"  resumed: complete, the same {len(want)} solutions as the uninterrupted run")
    finish(failures)


if __name__ == "__main__":
    main()
