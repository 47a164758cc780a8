#!/usr/bin/env python3
"""End-to-end: `cdpr-dgp solve CONFIG --out TMP/out` must exit 0, print the table, and write a
solutions.csv matching the expected rows and a summary.json with every schema-2 key.

Usage: e2e_solve.py CDPR_DGP CONFIG.yaml EXPECTED.txt [SOLVE_OPTION ...]
"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
NAMES = ["x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3", "tau1", "tau2", "tau3"]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def expected_count(path):
    with open(path, encoding="utf-8") as f:
        return sum(1 for line in f if line.split("#", 1)[0].strip())


def check_summary(path, n):
    with open(path, encoding="utf-8") as f:
        s = json.load(f)
    for key in ["schema", "status", "counts", "stats", "time", "domain", "config", "provenance"]:
        if key not in s:
            fail(f"summary.json lacks '{key}'")
    if s["schema"] != 2 or s.get("csv_schema") != 3:
        fail(f"schema {s['schema']}, csv_schema {s.get('csv_schema')}, not 2 and 3")
    if s["status"] != "complete":
        fail(f"status is {s['status']}")
    if s["counts"] != {"solutions": n, "certified": n, "uncertain": 0, "boundary": 0, "verified": n}:
        fail(f"counts are {s['counts']}, expected {n} certified")
    for key in ["boxes", "bisections", "contractions", "newton_steps", "discarded"]:
        if not isinstance(s["stats"].get(key), int):
            fail(f"stats.{key} missing or not an integer")
    for key in ["total_s", "solve_s"]:
        if not isinstance(s["time"].get(key), (int, float)) or s["time"][key] < 0:
            fail(f"time.{key} missing or negative")
    if not 2 < s.get("memory", {}).get("max_rss_mb", 0) < 64 * 1024:
        fail(f"memory.max_rss_mb missing or implausible: {s.get('memory')}")
    for frame in ["searched_canonical", "requested"]:
        box = s["domain"].get(frame, {})
        if list(box) != NAMES or any(len(b) != 2 or b[0] > b[1] for b in box.values()):
            fail(f"domain.{frame} is not a box over {NAMES}: {box}")
    if "robot" not in s["config"] or "cables" not in s["config"]:
        fail("config does not hold the config as read")
    for key in ["version", "git_commit", "compiler", "flags", "build_type", "host", "date"]:
        if key not in s["provenance"]:
            fail(f"provenance.{key} missing")
    if "pending" in s:
        fail("a complete run has no 'pending'")


def main():
    if len(sys.argv) < 4:
        fail(__doc__)
    binary, config, expected = sys.argv[1:4]
    options = sys.argv[4:]
    n = expected_count(expected)
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-") as tmp:
        out = os.path.join(tmp, "out")
        run = subprocess.run([binary, "solve", config, "--out", out] + options, capture_output=True, text=True,
                             timeout=900)
        sys.stdout.write(run.stdout)
        if run.returncode != 0:
            fail(f"exit status {run.returncode}, stderr: {run.stderr}")
        if sorted(os.listdir(tmp)) != ["out", "out.checkpoint"]:  # the final checkpoint sits beside the folder
            fail(f"left behind: {os.listdir(tmp)}")
        files = sorted(os.listdir(out))
        if files != ["solutions.csv", "summary.json"]:
            fail(f"output files are {files}")
        lines = run.stdout.splitlines()
        table_rows = [l for l in lines
                      if len(l.split()) == 12 and l.split()[0].isdigit() and l.split()[1] in ("certified", "uncertain")]
        if len(table_rows) != n:
            fail(f"the terminal table has {len(table_rows)} rows, expected {n}")
        if max(len(l) for l in lines if not l.startswith("cdpr-dgp: solving") and " in " not in l) > 100:
            fail("the terminal table is wider than 100 columns")
        if f"{n} solutions (all certified)" not in run.stdout:
            fail("no count line in the terminal output")
        check = subprocess.run([sys.executable, os.path.join(HERE, "check_solutions.py"),
                                os.path.join(out, "solutions.csv"), expected], capture_output=True, text=True)
        sys.stdout.write(check.stdout)
        if check.returncode != 0:
            fail("solutions.csv does not match " + expected)
        check_summary(os.path.join(out, "summary.json"), n)
    print("PASS")


if __name__ == "__main__":
    main()
