#!/usr/bin/env python3
"""End-to-end: solve Example 2, then `scripts/plot_poses OUT` must write one valid PNG per
solution and an overview sheet into OUT/poses/ and list them on stdout.

Skipped (exit 77, CTest's SKIP_RETURN_CODE) when the script reports that it could not set up its
Python environment (exit 3: no python3 -m venv, or no network for pip), with the reason printed.

Usage: e2e_plot_poses.py CDPR_DGP SOURCE_DIR
"""
import csv
import os
import struct
import subprocess
import sys
import tempfile

SKIP = 77
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(PNG_MAGIC):
        fail(f"{path} does not start with the PNG signature")
    # The first chunk is IHDR: length 13, then width and height, both > 0.
    length, kind = struct.unpack(">I4s", data[8:16])
    width, height = struct.unpack(">II", data[16:24])
    if kind != b"IHDR" or length != 13 or width < 100 or height < 100:
        fail(f"{path}: bad IHDR ({kind!r}, {width}x{height})")
    if not data.endswith(b"IEND\xaeB`\x82"):
        fail(f"{path}: no IEND chunk at the end (truncated?)")
    return width, height


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    binary, source = sys.argv[1:]
    with tempfile.TemporaryDirectory(prefix="cdpr-plot-") as tmp:
        out = os.path.join(tmp, "example2")
        run = subprocess.run([binary, "solve", os.path.join(source, "configs", "example2.yaml"), "--out", out, "--quiet"],
                             capture_output=True, text=True, timeout=600)
        if run.returncode != 0:
            fail(f"cdpr-dgp solve: exit status {run.returncode}, stderr: {run.stderr}")
        with open(os.path.join(out, "solutions.csv"), newline="", encoding="utf-8") as f:
            ids = [row["id"] for row in csv.DictReader(f)]
        if len(ids) != 5:
            fail(f"Example 2 has {len(ids)} solutions, expected 5")
        plot = subprocess.run([sys.executable, os.path.join(source, "scripts", "plot_poses"), out],
                              capture_output=True, text=True, timeout=1200)
        if plot.returncode == 3:
            print("SKIP: plot_poses could not set up its Python environment: " + plot.stderr.strip())
            sys.exit(SKIP)
        if plot.returncode != 0:
            fail(f"plot_poses: exit status {plot.returncode}, stdout {plot.stdout!r}, stderr {plot.stderr!r}")
        poses = os.path.join(out, "poses")
        want = [f"solution_{i}.png" for i in ids] + ["overview.png"]
        if sorted(os.listdir(poses)) != sorted(want):
            fail(f"{poses} holds {sorted(os.listdir(poses))}, expected {sorted(want)}")
        listed = plot.stdout.split()
        if listed != [os.path.join(poses, w) for w in want]:
            fail(f"plot_poses listed {listed}")
        sizes = {w: check_png(os.path.join(poses, w)) for w in want}
        single, sheet = sizes["solution_1.png"], sizes["overview.png"]
        if sheet[0] <= single[0]:
            fail(f"the overview ({sheet}) is not wider than one pose ({single})")
        # Bad input: a folder that is not a run is refused with exit 2, before any environment work.
        bad = subprocess.run([sys.executable, os.path.join(source, "scripts", "plot_poses"), tmp],
                             capture_output=True, text=True, timeout=60)
        if bad.returncode != 2 or "solutions.csv" not in bad.stderr:
            fail(f"plot_poses on a folder without a run: exit {bad.returncode}, stderr {bad.stderr!r}")
    print("PASS")


if __name__ == "__main__":
    main()
