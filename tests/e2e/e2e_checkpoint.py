#!/usr/bin/env python3
"""End-to-end: checkpoints, resume and signals on configs/example1_batch.yaml (Example 1's robot
with four cable-length instances, about 2.5 s serially; Example 1 alone is over too soon).

- A reference run: serial, uninterrupted.
- Killed runs: serial and under mpirun (3 ranks), SIGKILLed (the whole session) at seeded random
  moments, then resumed from the last checkpoint with another number of ranks: each must end
  complete with exactly the reference solutions (same rows, points within 1e-9).
- SIGUSR1 to mpirun (which forwards it): exit status 4, a message naming the resume command, a
  summary with status "interrupted", and a checkpoint that resumes to the reference solutions.
  SIGINT to a serial run: the same.
- A checkpoint of another problem, a damaged one and a missing one are refused with status 2.

Usage: e2e_checkpoint.py CDPR_DGP MPIRUN_CDPR SOURCE_DIR [SEED]
"""
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import compare_solutions, kill_session, launcher_env, read_solutions, run_group, session_members  # noqa: E402
from verdict import finish  # noqa: E402

TIMEOUT_S = 300
failures = []


def start(args, cwd, env):
    return subprocess.Popen(args, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def sigkill_session(leader):
    """SIGKILL every process of the session at once, as a crash would: mpirun and each rank (in
    process groups of their own) get no chance to react."""
    for _ in range(3):
        for pid in session_members(leader):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.05)


def wait_for_checkpoint(proc, path):
    """Waits until the run has written its first checkpoint (it is then searching, its signal
    handlers installed); False if it ended or took longer than TIMEOUT_S."""
    deadline = time.monotonic() + TIMEOUT_S
    while not os.path.exists(path):
        if proc.poll() is not None or time.monotonic() > deadline:
            return False
        time.sleep(0.01)
    return True


def wait(proc, what):
    try:
        out, err = proc.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        kill_session(proc.pid)
        out, err = proc.communicate()
        failures.append(f"{what}: no answer in {TIMEOUT_S} s (killed)")
    return proc.returncode, out, err


def solutions_match(reference, out_dir, what):
    summary_path = os.path.join(out_dir, "summary.json")
    if not os.path.exists(summary_path):
        failures.append(f"{what}: no summary.json")
        return
    with open(summary_path, encoding="utf-8") as f:
        summary = json.load(f)
    if summary["status"] != "complete":
        failures.append(f"{what}: status {summary['status']}")
    problems = compare_solutions(reference, read_solutions(os.path.join(out_dir, "solutions.csv")))
    failures.extend(f"{what}: {p}" for p in problems)


def resume(cmd, config, checkpoint, out, cwd, env, what):
    r = run_group(cmd + ["solve", config, "--resume", checkpoint, "--out", out, "--quiet"], TIMEOUT_S, env=env,
                  cwd=cwd)
    if r.timed_out or r.returncode != 0:
        failures.append(f"{what}: resume exit status {r.returncode} (timed out: {r.timed_out}); {r.stderr.strip()!r}")
        return False
    with open(os.path.join(cwd, out, "summary.json"), encoding="utf-8") as f:
        ranks = json.load(f).get("parallel", {}).get("ranks_total", 1)
    wanted = int(cmd[2]) if len(cmd) > 1 else 1
    if ranks != wanted:
        failures.append(f"{what}: the resumed run had {ranks} ranks, not {wanted}")
        return False
    return True


def main():
    binary, launcher, source = (os.path.abspath(a) for a in sys.argv[1:4])
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 20261213)
    env = launcher_env(binary)
    serial = [binary]

    def mpi(k):
        return [launcher, "-np", str(k)]

    with open(os.path.join(source, "configs", "example1_batch.yaml"), encoding="utf-8") as f:
        base = f.read()
    lengths, other_lengths = "rho1: [7.4, 7.6, 2]", "rho1: [7.4, 7.7, 2]"
    if lengths not in base:
        finish([f"configs/example1_batch.yaml no longer holds {lengths!r}"])
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-checkpoint-") as cwd:
        with open(os.path.join(cwd, "ex1.yaml"), "w", encoding="utf-8") as f:
            f.write(base + "\ncheckpoint:\n  interval: 0.1\n")
        with open(os.path.join(cwd, "other.yaml"), "w", encoding="utf-8") as f:
            f.write(base.replace(lengths, other_lengths))

        r = run_group(serial + ["solve", "ex1.yaml", "--out", "ref", "--quiet"], TIMEOUT_S, cwd=cwd)
        if r.returncode != 0:
            finish([f"reference run: exit status {r.returncode}; {r.stderr.strip()!r}"])
        reference = read_solutions(os.path.join(cwd, "ref", "solutions.csv"))
        print(f"reference: {len(reference)} solutions in {r.wall_s:.2f} s")

        # SIGKILL at random moments, then resume with another number of ranks.
        cases = [("serial", serial, mpi(3)), ("serial", serial, serial), ("serial", serial, mpi(2)),
                 ("mpirun -np 3", mpi(3), serial), ("mpirun -np 3", mpi(3), mpi(2))]
        for n, (name, cmd, again) in enumerate(cases):
            out, ckpt = f"killed{n}", f"killed{n}.checkpoint"
            moment = rng.uniform(0.0, 0.8)
            proc = start(cmd + ["solve", "ex1.yaml", "--out", out, "--quiet"], cwd, env)
            started = wait_for_checkpoint(proc, os.path.join(cwd, ckpt))
            time.sleep(moment)
            mid_run = started and proc.poll() is None
            sigkill_session(proc.pid)
            proc.communicate()
            what = f"{name} killed {moment:.2f} s after its first checkpoint{'' if mid_run else ' (had finished)'}, resumed by {' '.join(os.path.basename(a) for a in again)}"
            if not os.path.exists(os.path.join(cwd, ckpt)):
                failures.append(f"{what}: no checkpoint written")
                continue
            size = os.path.getsize(os.path.join(cwd, ckpt))
            if resume(again, "ex1.yaml", ckpt, out, cwd, env, what):
                print(f"  {what}: resumed from a {size} B checkpoint")
                solutions_match(reference, os.path.join(cwd, out), what)

        # SIGUSR1 through mpirun, SIGINT to a serial run: a clean stop with status 4.
        for name, cmd, sig in [("mpirun -np 3", mpi(3), signal.SIGUSR1), ("serial", serial, signal.SIGINT)]:
            out, ckpt = f"signal-{sig.name}", f"signal-{sig.name}.checkpoint"
            proc = start(cmd + ["solve", "ex1.yaml", "--out", out, "--quiet"], cwd, env)
            wait_for_checkpoint(proc, os.path.join(cwd, ckpt))
            time.sleep(0.3)
            what = f"{name} sent {sig.name}"
            if proc.poll() is not None:
                failures.append(f"{what}: had finished before the signal; the machine is too fast for this test")
                continue
            proc.send_signal(sig)
            rc, _, err = wait(proc, what)
            if rc != 4:
                failures.append(f"{what}: exit status {rc}, expected 4; stderr {err.strip()!r}")
            if f"--resume {ckpt}" not in err or f"interrupted by {sig.name}" not in err:
                failures.append(f"{what}: the message does not name the signal and the resume command: {err.strip()!r}")
            # The printed command continues this run into the same folder: its --out, the launcher.
            printed = err.split("resume with: ", 1)[-1].splitlines()[0] if "resume with: " in err else ""
            if f"--out {out}" not in printed or not printed.startswith(" ".join(cmd) + " solve "):
                failures.append(f"{what}: the resume command {printed!r} does not continue into {out} with {cmd}")
            if not os.path.exists(os.path.join(cwd, out, "summary.json")):
                failures.append(f"{what}: no summary.json; stderr {err.strip()!r}")
                continue
            with open(os.path.join(cwd, out, "summary.json"), encoding="utf-8") as f:
                s = json.load(f)
            if s["status"] != "interrupted" or s["pending"]["stopped_by"] != sig.name or s["pending"]["boxes"] < 1:
                failures.append(f"{what}: summary status {s['status']}, pending {s.get('pending')}")
            if resume(serial, "ex1.yaml", ckpt, out, cwd, env, what):
                print(f"  {what}: status 4, {s['pending']['boxes']} boxes pending; resumed")
                solutions_match(reference, os.path.join(cwd, out), what)

        # Refusals: another problem, a damaged file, no file.
        with open(os.path.join(cwd, "signal-SIGINT.checkpoint"), "rb") as f:
            good = f.read()
        damaged = bytearray(good)
        damaged[len(damaged) // 2] ^= 0x55
        with open(os.path.join(cwd, "damaged.checkpoint"), "wb") as f:
            f.write(bytes(damaged))
        for config, ckpt, expected in [("other.yaml", "signal-SIGINT.checkpoint", "belongs to another problem"),
                                       ("ex1.yaml", "damaged.checkpoint", "damaged"),
                                       ("ex1.yaml", "missing.checkpoint", "no such file")]:
            r = run_group(serial + ["solve", config, "--resume", ckpt, "--out", "refused", "--quiet"], TIMEOUT_S, cwd=cwd)
            if r.returncode != 2 or expected not in r.stderr or len(r.stderr.strip().splitlines()) != 1:
                failures.append(f"--resume {ckpt} with {config}: status {r.returncode}, stderr {r.stderr!r}; "
                                f"expected 2 and one line with {expected!r}")
            else:
                print(f"  refused: {r.stderr.strip()}")
        if os.path.exists(os.path.join(cwd, "refused")):
            failures.append("a refused resume left an output folder")
    finish(failures)


if __name__ == "__main__":
    main()
