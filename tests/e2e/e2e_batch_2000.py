#!/usr/bin/env python3
"""End-to-end: a batch of 2,000 instances (Example 2's robot, tension_max 0.8 N, a 40 x 50 grid
of rho1 x rho3) gives exactly the results of solving each instance alone, checked on 50 of them
drawn at random (seeded), and the same solutions serially and under mpirun -np 3: every row of
solutions.csv (point within 1e-9, status, meeting enclosures) and every row of instances.csv
(status, counts); and a serial run killed (SIGKILL) part-way and resumed from its checkpoint
(written every second) ends with the same rows. Under AddressSanitizer (some ten times slower) the grid is 10 x 20 and 10 are
solved alone.

Usage: e2e_batch_2000.py CDPR_DGP MPIRUN_CDPR SOURCE_DIR
"""
import csv
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import compare_solutions, launcher_env, read_solutions, run_group  # noqa: E402
from verdict import finish  # noqa: E402

TIMEOUT_S = 900


def main():
    binary, launcher, source = (os.path.abspath(a) for a in sys.argv[1:4])
    env = launcher_env(binary)
    sanitized = "libasan" in subprocess.run(["ldd", binary], capture_output=True, text=True).stdout
    n1, n3, alone_count = (10, 20, 10) if sanitized else (40, 50, 50)
    failures = []
    with open(os.path.join(source, "configs", "example2.yaml"), encoding="utf-8") as f:
        base = f.read().replace("tension_max: 2.0", "tension_max: 0.8")
    single_line = next(line for line in base.splitlines() if line.strip().startswith("lengths:"))
    grid = f"  batch:\n    grid: {{rho1: [7.0, 8.0, {n1}], rho2: [10.0, 10.0, 1], rho3: [9.0, 10.0, {n3}]}}"
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-batch2000-") as cwd:
        with open(os.path.join(cwd, "batch.yaml"), "w", encoding="utf-8") as f:
            f.write(base.replace(single_line, grid))
        t0 = time.monotonic()
        for out, cmd in (("serial", [binary]), ("mpi", [launcher, "-np", "3"])):
            r = run_group(cmd + ["solve", "batch.yaml", "--out", out, "--quiet"], TIMEOUT_S, env=env, cwd=cwd)
            if r.timed_out or r.returncode != 0:
                failures.append(f"{out}: exit status {r.returncode} (timed out: {r.timed_out}): {r.stderr.strip()!r}")
                finish(failures)
            if out == "serial":
                serial_s = time.monotonic() - t0
        serial = read_solutions(os.path.join(cwd, "serial", "solutions.csv"))
        mpi = read_solutions(os.path.join(cwd, "mpi", "solutions.csv"))
        # Killed at about 20 % of the serial time, then resumed.
        with open(os.path.join(cwd, "killed.yaml"), "w", encoding="utf-8") as f:
            f.write(base.replace(single_line, grid) + "checkpoint:\n  interval: 1\n")
        proc = subprocess.Popen([binary, "solve", "killed.yaml", "--out", "killed", "--quiet"], cwd=cwd,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        checkpoint = os.path.join(cwd, "killed.checkpoint")
        deadline = time.monotonic() + TIMEOUT_S
        while not os.path.exists(checkpoint) and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)  # the first checkpoint (every second), then about a fifth of the run (less
        time.sleep(0.2 * serial_s)  # than the whole even if the serial run met a busier machine)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        if proc.returncode != -signal.SIGKILL:
            failures.append(f"the run to kill ended by itself (exit status {proc.returncode}) before SIGKILL")
        r = subprocess.run([binary, "solve", "killed.yaml", "--out", "killed", "--resume", "killed.checkpoint"],
                           cwd=cwd, capture_output=True, text=True, timeout=TIMEOUT_S)
        resuming = next((line for line in r.stdout.splitlines() if line.startswith("cdpr-dgp: resuming from")), "")
        if " 0 boxes to search" in resuming or "boxes to search" not in resuming:
            failures.append(f"the checkpoint of the killed run holds no work left: {resuming!r}")
        if r.returncode != 0:
            failures.append(f"resumed after SIGKILL: exit status {r.returncode}: {r.stderr.strip()!r}")
        else:
            resumed = read_solutions(os.path.join(cwd, "killed", "solutions.csv"))
            failures.extend(f"killed and resumed against serial: {p}" for p in compare_solutions(serial, resumed)[:10])

        def instances(out):
            with open(os.path.join(cwd, out, "instances.csv"), newline="", encoding="utf-8") as f:
                return list(csv.DictReader(f))

        failures.extend(f"mpirun -np 3 against serial: {p}" for p in compare_solutions(serial, mpi)[:10])
        rows = instances("serial")
        if len(rows) != n1 * n3 or any(r["status"] != "complete" for r in rows):
            failures.append(f"serial instances.csv: {len(rows)} rows, statuses {sorted({r['status'] for r in rows})}")
        counts = ["instance", "rho1", "rho2", "rho3", "status", "solutions", "certified", "uncertain"]
        if [[r[c] for c in counts] for r in rows] != [[r[c] for c in counts] for r in instances("mpi")]:
            failures.append("instances.csv differs between serial and mpirun -np 3 (beyond boxes)")
        by_instance = {}
        for r in serial:
            by_instance.setdefault(r["instance"], []).append(r)
        for k in sorted(random.Random(20261215).sample(range(n1 * n3), alone_count)):
            lengths = [float(rows[k][f"rho{i}"]) for i in (1, 2, 3)]
            name = f"alone{k}"
            with open(os.path.join(cwd, name + ".yaml"), "w", encoding="utf-8") as f:
                f.write(base.replace(single_line, "  lengths: " + json.dumps(lengths)))
            r = subprocess.run([binary, "solve", name + ".yaml", "--out", name, "--quiet"], cwd=cwd, capture_output=True,
                               text=True, timeout=TIMEOUT_S)
            if r.returncode != 0:
                failures.append(f"instance {k} alone: exit status {r.returncode}: {r.stderr.strip()!r}")
                continue
            alone = read_solutions(os.path.join(cwd, name, "solutions.csv"))
            mine = by_instance.get(str(k), [])
            failures.extend(f"instance {k} {lengths}: {p}" for p in compare_solutions(alone, mine))
        total = sum(int(r["solutions"]) for r in rows)
        print(f"  {n1 * n3} instances, {total} solutions; serial = mpirun -np 3; {alone_count} solved alone, the same")
    finish(failures)


if __name__ == "__main__":
    main()
