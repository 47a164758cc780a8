#!/usr/bin/env python3
"""End-to-end: the output folder is safe to reuse. Two solves into one folder at once: the second
exits 2 naming the first, which completes; a run killed with SIGKILL leaves a lock that the next
run takes over; a rerun keeps a user's files and replaces the run's own; the folder follows the
umask (022: drwxr-xr-x, 077: drwx------).

Usage: e2e_output_folder.py CDPR_DGP SOURCE_DIR
"""
import os
import signal
import stat
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402


def main():
    binary, source = sys.argv[1:3]
    slow = os.path.join(source, "configs", "example1_batch.yaml")  # about 2 s
    fast = os.path.join(source, "configs", "example2.yaml")
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        first = subprocess.Popen([binary, "solve", slow, "--out", out, "--quiet"], stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 30
        while not os.path.exists(out + ".lock") and time.monotonic() < deadline:
            time.sleep(0.02)
        second = subprocess.run([binary, "solve", fast, "--out", out, "--quiet"], capture_output=True, text=True, timeout=60)
        if second.returncode != 2 or "another cdpr-dgp run is writing into it (pid %d" % first.pid not in second.stderr:
            failures.append(f"a second run into a busy folder: exit {second.returncode}, stderr {second.stderr.strip()!r}")
        _, err = first.communicate(timeout=300)
        if first.returncode != 0 or not os.path.exists(os.path.join(out, "instances.csv")):
            failures.append(f"the first run: exit {first.returncode}, stderr {err.strip()!r}")

        # A user's files survive a rerun; the earlier run's instances.csv (a batch) does not.
        os.makedirs(os.path.join(out, "poses"))
        with open(os.path.join(out, "poses", "pose1.png"), "w", encoding="utf-8") as f:
            f.write("picture")
        with open(os.path.join(out, "notes.txt"), "w", encoding="utf-8") as f:
            f.write("mine")
        r = subprocess.run([binary, "solve", fast, "--out", out, "--quiet"], capture_output=True, text=True, timeout=120)
        kept = os.path.exists(os.path.join(out, "notes.txt")) and os.path.exists(os.path.join(out, "poses", "pose1.png"))
        if r.returncode != 0 or not kept or os.path.exists(os.path.join(out, "instances.csv")):
            failures.append(f"rerun: exit {r.returncode}, user files kept {kept}, stale instances.csv "
                            f"{os.path.exists(os.path.join(out, 'instances.csv'))}; {r.stderr.strip()!r}")

        # SIGKILL: the lock file stays, the next run takes it over.
        killed = subprocess.Popen([binary, "solve", slow, "--out", out, "--quiet"])
        deadline = time.monotonic() + 60  # the lock taken, however loaded the machine
        while not os.path.exists(out + ".lock") and killed.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        killed.send_signal(signal.SIGKILL)
        killed.wait()
        if not os.path.exists(out + ".lock"):
            failures.append("a killed run left no lock file (the test cannot tell a take-over)")
        r = subprocess.run([binary, "solve", fast, "--out", out, "--quiet"], capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            failures.append(f"after a killed run: exit {r.returncode}, {r.stderr.strip()!r}")

        for mask, want in [(0o022, 0o755), (0o077, 0o700)]:
            d = os.path.join(tmp, f"umask{mask:o}")
            r = subprocess.run(["sh", "-c", f'umask {mask:o} && exec "$0" solve "$1" --out "$2" --quiet', binary, fast, d],
                               capture_output=True, text=True, timeout=120)
            mode = stat.S_IMODE(os.stat(d).st_mode) if os.path.isdir(d) else None
            if r.returncode != 0 or mode != want:
                failures.append(f"umask {mask:03o}: exit {r.returncode}, folder mode {oct(mode) if mode else None}, "
                                f"expected {oct(want)}")
            else:
                print(f"  umask {mask:03o}: folder {oct(mode)}")
    finish(failures)


if __name__ == "__main__":
    main()
