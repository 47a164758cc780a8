#!/usr/bin/env python3
"""End-to-end: the progress line in a log (stderr not a terminal) comes every 10 s, not every
second: the 4-instance Example 1 batch (2-3 s here, 5-10 s under sanitizers) writes no progress
line to a log, and its stdout still ends with the count line.

Usage: e2e_progress_log.py CDPR_DGP SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def main():
    binary, source = sys.argv[1:3]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        start = time.monotonic()
        r = subprocess.run([binary, "solve", os.path.join(source, "configs", "example1_batch.yaml"), "--out",
                            os.path.join(tmp, "batch")], capture_output=True, text=True, timeout=600)
        wall = time.monotonic() - start
        progress = [l for l in r.stderr.splitlines() if l.startswith("boxes ")]
        print(f"  {wall:.1f} s, {len(progress)} progress lines in the log")
        if r.returncode != 0 or "24 solutions (all certified)" not in r.stdout:
            failures.append(f"exit {r.returncode}; stdout {r.stdout[-300:]!r}")
        if wall < 10 and progress:
            failures.append(f"{len(progress)} progress lines in {wall:.1f} s of a log (expected one per 10 s): {progress[:2]}")
        if wall >= 15 and not progress:  # (between 10 and 15 s the start-up may hold back the first)
            failures.append(f"no progress line in {wall:.1f} s")
    finish(failures)


if __name__ == "__main__":
    main()
