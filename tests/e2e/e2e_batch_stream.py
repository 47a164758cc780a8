#!/usr/bin/env python3
"""End-to-end: a batch streams its rows as instances finish, and every way of stopping it and
going on ends with the files of an uninterrupted run, byte for byte (Example 2's robot with slack
cables, a 4 x 4 grid: four searches per instance, families.csv too):
- stopped by max_boxes (serially and under mpirun -np 3), then resumed into the same folder and
  into another one, with the other rank count: the resumed run says how many instances were
  written before (more than none) and searches none of them again;
- killed (SIGKILL of the whole mpirun -np 3 job) after a checkpoint, then resumed serially: the
  killed run's temporary folder is taken over and removed;
- a stopped run's rows changed before the resume: refused with one error line naming the file,
  exit status 2; put back, the resume goes on;
- under mpirun -np 3 uninterrupted: every search sent in a chunk (whole instances, reported by
  the workers), and with N = 300 some chunks leave boxes (those instances go on in box jobs and
  are reported by the master): the serial files either way;
- instances.csv has each instance once, in order, and solutions.csv no row twice.

Usage: e2e_batch_stream.py CDPR_DGP MPIRUN_CDPR SOURCE_DIR
"""
import csv
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import kill_session, launcher_env, run_group, session_members  # noqa: E402
from verdict import finish  # noqa: E402

TIMEOUT_S = 600
FILES = ("solutions.csv", "instances.csv", "families.csv")


def main():
    binary, launcher, source = (os.path.abspath(a) for a in sys.argv[1:4])
    env = launcher_env(binary)
    failures = []
    with open(os.path.join(source, "configs", "example2_map.yaml"), encoding="utf-8") as f:
        config = re.sub(r"grid: \{.*\}", "grid: {rho1: [4.0, 10.0, 4], rho2: [10.0, 10.0, 1], rho3: [6.0, 12.0, 4]}", f.read())
    serial, mpi = [binary], [launcher, "-np", "3"]

    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-stream-") as cwd:
        with open(os.path.join(cwd, "map.yaml"), "w", encoding="utf-8") as f:
            f.write(config + "checkpoint:\n  interval: 0.2\n")

        def run(cmd, *args, expect=0):
            r = run_group(cmd + ["solve", "map.yaml", *args], TIMEOUT_S, env=env, cwd=cwd)
            if r.timed_out or r.returncode != expect:
                failures.append(f"{' '.join(args)}: exit status {r.returncode} (expected {expect}; timed out: "
                                f"{r.timed_out}): {r.stderr.strip()[:400]!r}")
            return r

        def files(out):
            return {name: open(os.path.join(cwd, out, name), "rb").read() for name in FILES}

        def same_as_full(out, what):
            got = files(out)
            for name in FILES:
                if got[name] != full[name]:
                    failures.append(f"{what}: {name} differs from the uninterrupted run's")
            ids = [row["instance"] for row in csv.DictReader(open(os.path.join(cwd, out, "instances.csv")))]
            if ids != [str(k) for k in range(16)]:
                failures.append(f"{what}: instances.csv lists {ids}")
            keys = [(row["instance"], row["id"]) for row in csv.DictReader(open(os.path.join(cwd, out, "solutions.csv")))]
            if len(keys) != len(set(keys)):
                failures.append(f"{what}: solutions.csv has a row twice")

        def written_before(r, what):
            m = re.search(r"resuming from \S+: (\d+) instances written before", r.stdout)
            if not m or int(m.group(1)) == 0:
                failures.append(f"{what}: no instance written before: {r.stdout.splitlines()[1:2]!r}")

        run(serial, "--out", "full", "--quiet")
        full = files("full")
        boxes = int(open(os.path.join(cwd, "full", "summary.json")).read().split('"boxes": ')[1].split(",")[0])

        # Under mpirun the instances go out in chunks, searched and reported by the workers; with
        # small jobs some instances outgrow their chunk, go on in box jobs and are reported by
        # the master. Either way: the serial files.
        for n, what in (("10000", "every instance reported by a worker"), ("300", "some reported by the master")):
            run(mpi, "--out", f"np3_N{n}", "--quiet", "--trace", "--bisections-per-job", n)
            same_as_full(f"np3_N{n}", f"mpirun -np 3, N = {n} ({what})")
            trace = list(csv.DictReader(open(os.path.join(cwd, f"np3_N{n}", "trace.csv"))))
            chunked = sum(int(r["searches"]) for r in trace)
            left = sum(int(r["residual_boxes"]) for r in trace if int(r["searches"]) > 0)
            if chunked != 64 or (left == 0) != (n == "10000"):
                failures.append(f"mpirun -np 3, N = {n}: {chunked} of 64 searches sent in chunks, {left} boxes left by them")

        for name, cmd, other in (("serial", serial, mpi), ("mpi", mpi, serial)):
            cut = f"cut_{name}"
            run(cmd, "--out", cut, "--quiet", "--set", f"solver.max_boxes={boxes // 2}", expect=3)
            shutil.copytree(os.path.join(cwd, cut), os.path.join(cwd, cut + "_kept"))
            shutil.copy(os.path.join(cwd, cut + ".checkpoint"), os.path.join(cwd, cut + "_kept.checkpoint"))
            r = run(other, "--out", f"{cut}_elsewhere", "--resume", f"{cut}.checkpoint")
            written_before(r, f"{name} stopped, resumed elsewhere")
            same_as_full(f"{cut}_elsewhere", f"{name} stopped, resumed into another folder")
            r = run(cmd, "--out", cut, "--resume", f"{cut}.checkpoint")
            written_before(r, f"{name} stopped, resumed")
            same_as_full(cut, f"{name} stopped, resumed into its folder")

        # Rows changed after a stop: refused, then accepted once put back.
        shutil.rmtree(os.path.join(cwd, "cut_serial"))
        shutil.copytree(os.path.join(cwd, "cut_serial_kept"), os.path.join(cwd, "cut_serial"))
        shutil.copy(os.path.join(cwd, "cut_serial_kept.checkpoint"), os.path.join(cwd, "cut_serial.checkpoint"))
        path = os.path.join(cwd, "cut_serial", "solutions.csv")
        kept = open(path, "rb").read()
        lines = kept.split(b"\n")
        lines[1] = lines[1].replace(b",", b";", 1)
        open(path, "wb").write(b"\n".join(lines))
        r = run(serial, "--out", "cut_serial", "--resume", "cut_serial.checkpoint", expect=2)
        if "solutions.csv changed since the checkpoint" not in r.stderr or len(r.stderr.strip().splitlines()) != 1:
            failures.append(f"changed rows: not one error line naming the file: {r.stderr.strip()!r}")
        open(path, "wb").write(kept)
        run(serial, "--out", "cut_serial", "--resume", "cut_serial.checkpoint", "--quiet")
        same_as_full("cut_serial", "rows put back, resumed")

        # The whole mpirun job killed after a checkpoint that holds written instances.
        proc = subprocess.Popen(mpi + ["solve", "map.yaml", "--out", "killed", "--quiet"], cwd=cwd, env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        deadline = time.monotonic() + TIMEOUT_S
        checkpoint = os.path.join(cwd, "killed.checkpoint")
        written_at = None  # the checkpoint's time when an instance's rows were seen
        while time.monotonic() < deadline and proc.poll() is None:
            stamp = os.stat(checkpoint).st_mtime_ns if os.path.exists(checkpoint) else 0
            if written_at is None:
                rows = glob.glob(os.path.join(cwd, "killed.tmp-*", "instances.csv"))
                if rows and len(open(rows[0]).read().splitlines()) >= 2:
                    written_at = stamp
            elif stamp > written_at:
                break  # a checkpoint taken after those rows
            time.sleep(0.01)
        for pid in session_members(proc.pid):  # mpirun and every rank at once: nothing may tidy up
            os.kill(pid, signal.SIGKILL)
        proc.wait()
        kill_session(proc.pid)
        if proc.returncode != -signal.SIGKILL:
            failures.append(f"the job to kill ended by itself (exit status {proc.returncode})")
        left = glob.glob(os.path.join(cwd, "killed.tmp-*"))
        if len(left) != 1:
            failures.append(f"the killed job left {len(left)} temporary folders")
        r = run(serial, "--out", "killed", "--resume", "killed.checkpoint")
        written_before(r, "killed and resumed")
        same_as_full("killed", "killed and resumed")
        if glob.glob(os.path.join(cwd, "killed.tmp-*")):
            failures.append("the killed job's temporary folder is still there after the resume")
        solutions = len(full["solutions.csv"].splitlines()) - 1
        print(f"  16 instances, {solutions} solutions: stopped serially and under -np 3, resumed here and elsewhere, "
              "killed and resumed, tampered: as uninterrupted")
    finish(failures)


if __name__ == "__main__":
    main()
