#!/usr/bin/env python3
"""End-to-end: an uncertain box says what it is. Example 1 with epsilon 0.5 (far too coarse: 6
equilibria exist) leaves an uncertain box: its stability must be `undecided` (it may hold several
equilibria or none), its eigenvalues empty (nan), and the final line must say that the count is a
lower bound ("at least 1 equilibrium: 1 certified, N uncertain box(es) that may hold more").

Usage: e2e_uncertain.py CDPR_DGP SOURCE_DIR
"""
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def main():
    binary, source = sys.argv[1:3]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "coarse")
        r = subprocess.run([binary, "solve", os.path.join(source, "configs", "example1.yaml"), "--epsilon", "0.5",
                            "--out", out], capture_output=True, text=True, timeout=300)
        rows = list(csv.DictReader(open(os.path.join(out, "solutions.csv"), encoding="utf-8")))
        certified = sum(row["status"] == "certified" for row in rows)
        uncertain = [row for row in rows if row["status"] == "uncertain"]
        if r.returncode != 0 or not uncertain:
            failures.append(f"exit {r.returncode}, {len(uncertain)} uncertain rows (expected some); {r.stderr.strip()!r}")
        for row in uncertain:
            if row["stability"] != "undecided" or row["eig1"] != "nan":
                failures.append(f"uncertain row {row['id']}: stability {row['stability']}, eig1 {row['eig1']}")
        box = "box" if len(uncertain) == 1 else "boxes"
        want = (f"at least {certified} equilibri{'um' if certified == 1 else 'a'}: {certified} certified, "
                f"{len(uncertain)} uncertain {box} that may hold more (or none)")
        if want not in r.stdout:
            failures.append(f"the final line lacks {want!r}: {r.stdout.strip().splitlines()[-1:]!r}")
        else:
            print("  " + want)
    finish(failures)


if __name__ == "__main__":
    main()
