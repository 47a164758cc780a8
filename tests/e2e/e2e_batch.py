#!/usr/bin/env python3
"""End-to-end: a batch of instances (cables.batch) gives, for each instance, the solutions of
solving that instance alone: serially, under mpirun (3 ranks: the master's list mixes the
instances' boxes), and when a max_boxes limit stops the batch part-way and --resume finishes it.
Also checks instances.csv and summary.json's instances section, and that a batch of 20,000
instances is checked and started within a 3 GB address space (problems are built when searched,
not all up front), every instance not reached pending with its whole domain.

Usage: e2e_batch.py CDPR_DGP MPIRUN_CDPR SOURCE_DIR
"""
import csv
import json
import os
import resource
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import compare_solutions, launcher_env, read_solutions, run_group  # noqa: E402
from verdict import finish  # noqa: E402

TIMEOUT_S = 300
LENGTHS = [[7.5, 10.0, 9.5], [7.6, 10.1, 9.4], [7.4, 9.9, 9.6]]


def main():
    binary, launcher, source = (os.path.abspath(a) for a in sys.argv[1:4])
    env = launcher_env(binary)
    failures = []
    with open(os.path.join(source, "configs", "example2.yaml"), encoding="utf-8") as f:
        base = f.read()
    single_line = next(line for line in base.splitlines() if line.strip().startswith("lengths:"))
    batch_text = base.replace(single_line, "  batch:\n    lengths: " + json.dumps(LENGTHS))
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-batch-") as cwd:
        def write(name, text):
            with open(os.path.join(cwd, name), "w", encoding="utf-8") as f:
                f.write(text)

        def solve(cmd, config, out, extra=(), expect=0):
            r = run_group(cmd + ["solve", config, "--out", out, "--quiet", *extra], TIMEOUT_S, env=env, cwd=cwd)
            if r.timed_out or r.returncode != expect:
                failures.append(f"{' '.join(cmd[-3:])} solve {config} {' '.join(extra)}: exit status {r.returncode}"
                                f" (expected {expect}; timed out: {r.timed_out}); {r.stderr.strip()!r}")
                return False
            return True

        write("batch.yaml", batch_text)
        write("limited.yaml", batch_text + "  max_boxes: 12000\n")  # stops in the second of ~8,000 boxes each
        alone = []
        for k, lengths in enumerate(LENGTHS):
            write(f"alone{k}.yaml", base.replace(single_line, "  lengths: " + json.dumps(lengths)))
            solve([binary], f"alone{k}.yaml", f"alone{k}")
            alone.append(read_solutions(os.path.join(cwd, f"alone{k}", "solutions.csv")))

        def check_batch(out, what):
            rows = read_solutions(os.path.join(cwd, out, "solutions.csv"))
            for k in range(len(LENGTHS)):
                mine = [r for r in rows if r["instance"] == str(k)]
                if any([float(r[f"rho{i + 1}"]) for i in range(3)] != LENGTHS[k] for r in mine):
                    failures.append(f"{what}: instance {k} rows carry other cable lengths")
                failures.extend(f"{what}: instance {k}: {p}" for p in compare_solutions(alone[k], mine))
            with open(os.path.join(cwd, out, "instances.csv"), newline="", encoding="utf-8") as f:
                inst = list(csv.DictReader(f))
            counts = [int(i["solutions"]) for i in inst]
            if counts != [len(a) for a in alone] or any(i["status"] != "complete" for i in inst):
                failures.append(f"{what}: instances.csv {inst}")
            with open(os.path.join(cwd, out, "summary.json"), encoding="utf-8") as f:
                s = json.load(f)
            if s["instances"]["count"] != len(LENGTHS) or s["counts"]["solutions"] != sum(counts):
                failures.append(f"{what}: summary instances {s.get('instances', {}).get('count')}, counts {s['counts']}")
            print(f"  {what}: {counts} solutions per instance, as alone")

        if solve([binary], "batch.yaml", "serial"):
            check_batch("serial", "serial batch")
        if solve([launcher, "-np", "3"], "batch.yaml", "mpi"):
            check_batch("mpi", "mpirun -np 3 batch")
        if solve([binary], "limited.yaml", "limited", expect=3):
            with open(os.path.join(cwd, "limited", "instances.csv"), newline="", encoding="utf-8") as f:
                statuses = [i["status"] for i in csv.DictReader(f)]
            print(f"  limited batch: instance statuses {statuses}")
            if "incomplete" not in statuses:
                failures.append(f"limited batch: no instance incomplete: {statuses}")
            if solve([launcher, "-np", "3"], "batch.yaml", "resumed", ["--resume", "limited.checkpoint"]):
                check_batch("resumed", "limited batch resumed by mpirun -np 3")
        large_batch(binary, launcher, env, base.replace(single_line, "  batch:\n    grid: {rho1: [7, 8, 100], rho2: [10, 10, 1],"
                                                        " rho3: [9, 10, 200]}") + "  max_boxes: 3000\n", cwd, failures)
    finish(failures)


def large_batch(binary, launcher, env, text, cwd, failures):
    """20,000 instances: 4 GB of problems if all were built (~200 kB each); here none is built but
    the ones searched, so check and a solve stopped by max_boxes fit in 3 GB of address space."""
    with open(os.path.join(cwd, "large.yaml"), "w", encoding="utf-8") as f:
        f.write(text)
    sanitized = "libasan" in subprocess.run(["ldd", binary], capture_output=True, text=True).stdout
    # AddressSanitizer needs terabytes of address space: no limit there.
    limit = None if sanitized else (lambda: resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30)))
    runs = [([binary, "check", "large.yaml"], 0, limit), ([binary, "solve", "large.yaml", "--out", "large", "--quiet"], 3, limit),
            ([launcher, "-np", "3", "solve", "large.yaml", "--out", "large3", "--quiet"], 3, None)]
    for cmd, expect, preexec in runs:
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, env=env, timeout=TIMEOUT_S, preexec_fn=preexec)
        if r.returncode != expect:
            failures.append(f"large batch: {' '.join(cmd[-5:])}: exit status {r.returncode}, expected {expect}: {r.stderr!r}")
    for out in ("large", "large3"):
        try:
            with open(os.path.join(cwd, out, "instances.csv"), newline="", encoding="utf-8") as f:
                rows = list(csv.DictReader(f))
            with open(os.path.join(cwd, out, "pending.csv"), newline="", encoding="utf-8") as f:
                pending = {r["instance"] for r in csv.DictReader(f)}
        except OSError as e:
            failures.append(f"large batch {out}: {e}")
            continue
        unreached = [r for r in rows if r["boxes"] == "0"]
        if (len(rows) != 20000 or len(unreached) < 19000 or any(r["status"] != "incomplete" or r["pending_boxes"] != "1"
                                                                 for r in unreached)
                or not {r["instance"] for r in unreached} <= pending):
            failures.append(f"large batch {out}: {len(rows)} rows, {len(unreached)} not reached, first {rows[:1]}")
        print(f"  large batch {out}: {len(rows)} instances, {len(unreached)} not reached, each pending with one box")


if __name__ == "__main__":
    main()
