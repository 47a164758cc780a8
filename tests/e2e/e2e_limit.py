#!/usr/bin/env python3
"""End-to-end: a max_boxes limit stops the run with exit 3, status "incomplete" and a
pending.csv of the unexplored boxes; a later complete run into the same folder replaces it
whole (no pending.csv left), and the default folder is results/<config name>/ with the
checkpoint results/<config name>.checkpoint next to it. A max_time-limited run's checkpoint
(its solutions and pending boxes), resumed without the limit, gives the full answer.

Usage: e2e_limit.py CDPR_DGP SOURCE_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import compare_solutions, read_solutions  # noqa: E402


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    binary, source = sys.argv[1], sys.argv[2]
    with open(os.path.join(source, "configs", "example2.yaml"), encoding="utf-8") as f:
        good = f.read()
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-limit-") as cwd:
        with open(os.path.join(cwd, "limited.yaml"), "w", encoding="utf-8") as f:
            f.write(good + "  max_boxes: 20\n")
        with open(os.path.join(cwd, "full.yaml"), "w", encoding="utf-8") as f:
            f.write(good)

        r = subprocess.run([binary, "solve", "limited.yaml", "--quiet"], cwd=cwd, capture_output=True, text=True,
                           timeout=120)
        if r.returncode != 3:
            fail(f"limited run: exit status {r.returncode}, expected 3; stderr {r.stderr!r}")
        if r.stdout or r.stderr:
            fail(f"--quiet printed: {r.stdout!r} {r.stderr!r}")
        out = os.path.join(cwd, "results", "limited")
        files = sorted(os.listdir(out))
        if files != ["pending.csv", "solutions.csv", "summary.json"]:
            fail(f"limited run wrote {files}")
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            s = json.load(f)
        with open(os.path.join(out, "pending.csv"), newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        if s["status"] != "incomplete" or s["pending"]["stopped_by"] != "max_boxes":
            fail(f"summary: status {s['status']}, pending {s.get('pending')}")
        if rows[0][:4] != ["x1_lo", "x1_hi", "y1_lo", "y1_hi"] or len(rows[0]) != 24:
            fail(f"pending.csv header {rows[0]}")
        if len(rows) - 1 != s["pending"]["boxes"] or len(rows) < 2:
            fail(f"pending.csv has {len(rows) - 1} boxes, summary says {s['pending']['boxes']}")
        if any(float(row[i]) > float(row[i + 1]) for row in rows[1:] for i in range(0, 24, 2)):
            fail("pending.csv holds a box with lo > hi")

        r = subprocess.run([binary, "solve", "full.yaml", "--out", out, "--quiet"], cwd=cwd, capture_output=True,
                           text=True, timeout=300)
        if r.returncode != 0:
            fail(f"full run: exit status {r.returncode}; stderr {r.stderr!r}")
        files = sorted(os.listdir(out))
        if files != ["solutions.csv", "summary.json"]:
            fail(f"the full run did not replace the limited one whole: {files}")
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            if json.load(f)["status"] != "complete":
                fail("full run not complete")
        if sorted(os.listdir(os.path.join(cwd, "results"))) != ["limited", "limited.checkpoint"]:
            fail(f"left behind: {os.listdir(os.path.join(cwd, 'results'))}")

        # max_time, then --resume without the limit: the full run's solutions.
        with open(os.path.join(cwd, "timed.yaml"), "w", encoding="utf-8") as f:
            f.write(good + "  max_time: 0.02\n")
        r = subprocess.run([binary, "solve", "timed.yaml", "--quiet"], cwd=cwd, capture_output=True, text=True,
                           timeout=120)
        if r.returncode != 3:
            fail(f"max_time run: exit status {r.returncode}, expected 3; stderr {r.stderr!r}")
        with open(os.path.join(cwd, "results", "timed", "summary.json"), encoding="utf-8") as f:
            s = json.load(f)
        if s["pending"]["stopped_by"] != "max_time" or s["checkpoint"]["file"] != "results/timed.checkpoint":
            fail(f"max_time run: pending {s['pending']}, checkpoint {s['checkpoint']}")
        r = subprocess.run([binary, "solve", "full.yaml", "--resume", "results/timed.checkpoint", "--out", "resumed",
                            "--quiet"], cwd=cwd, capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            fail(f"resumed run: exit status {r.returncode}; stderr {r.stderr!r}")
        problems = compare_solutions(read_solutions(os.path.join(out, "solutions.csv")),
                                     read_solutions(os.path.join(cwd, "resumed", "solutions.csv")))
        if problems:
            fail("the resumed max_time run differs from the full run: " + "; ".join(problems))
        print(f"max_time run stopped with {s['pending']['boxes']} boxes pending and "
              f"{s['counts']['solutions']} solutions; resumed: the full run's solutions")
    print("PASS")


if __name__ == "__main__":
    main()
