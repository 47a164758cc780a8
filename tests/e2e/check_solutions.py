#!/usr/bin/env python3
"""Checks a solutions.csv against expected rows.

Usage: check_solutions.py SOLUTIONS.csv EXPECTED.txt [--tolerance 0.002] [--allow-uncertain]

EXPECTED.txt: one solution per line, the 12 numbers x1 y1 z1 x2 y2 z2 x3 y3 z3 tau1 tau2 tau3
separated by blanks; '#' starts a comment. Passes (exit 0) when every expected row matches a
distinct CSV row within the tolerance on every coordinate, the CSV has no other row, and every
row is certified. Prints what is wrong otherwise (exit 1).
"""
import argparse
import csv
import sys

NAMES = ["x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3", "tau1", "tau2", "tau3"]


def read_expected(path):
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            values = [float(v) for v in line.split()]
            if len(values) != len(NAMES):
                raise SystemExit(f"{path}:{number}: expected {len(NAMES)} numbers, got {len(values)}")
            rows.append(values)
    return rows


def read_solutions(path):
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        missing = [n for n in ["id", "status"] + NAMES if n not in (reader.fieldnames or [])]
        if missing:
            raise SystemExit(f"{path}: missing columns {missing}")
        return [row for row in reader]


def distance(row, expected):
    return max(abs(float(row[n]) - e) for n, e in zip(NAMES, expected))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("solutions")
    parser.add_argument("expected")
    parser.add_argument("--tolerance", type=float, default=0.002)
    parser.add_argument("--allow-uncertain", action="store_true")
    args = parser.parse_args()

    expected = read_expected(args.expected)
    rows = read_solutions(args.solutions)
    problems = []
    used = set()
    for k, e in enumerate(expected, 1):
        best = min(((distance(r, e), i) for i, r in enumerate(rows) if i not in used), default=None)
        if best is None or best[0] > args.tolerance:
            near = f" (nearest row differs by {best[0]:.4g})" if best else ""
            problems.append(f"expected row {k} {e} not found within {args.tolerance}{near}")
            continue
        used.add(best[1])
    for i, r in enumerate(rows):
        if i not in used:
            problems.append(f"extra row id {r['id']}: " + " ".join(r[n] for n in NAMES))
        if r["status"] != "certified" and not args.allow_uncertain:
            problems.append(f"row id {r['id']} is {r['status']}, not certified")
    ids = [r["id"] for r in rows]
    if ids != [str(i) for i in range(1, len(rows) + 1)]:
        problems.append(f"ids are not 1..{len(rows)}: {ids}")
    points = [[float(r[n]) for n in NAMES] for r in rows]
    if points != sorted(points):
        problems.append("rows are not sorted by (x1, y1, ..., tau3)")

    if problems:
        print(f"{args.solutions}: {len(problems)} problem(s):")
        for p in problems:
            print("  " + p)
        return 1
    print(f"{args.solutions}: all {len(expected)} expected solutions found, certified, no extra row")
    return 0


if __name__ == "__main__":
    sys.exit(main())
