"""Shared helpers of the MPI end-to-end tests (Python 3 standard library only).

- run_group(): runs a command in a new session and, on time-out, stops the whole process tree:
  Open MPI puts every rank in a process group of its own, so killing mpirun's group is not
  enough; every process left in the command's session is killed too.
- launcher_env(): the environment for scripts/mpirun-cdpr with a given cdpr-dgp binary.
- read_solutions() and compare_solutions(): the determinism check of solutions.csv files.
"""
import csv
import os
import signal
import subprocess
import time

NAMES = ["x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3", "tau1", "tau2", "tau3"]


class Completed:
    def __init__(self, args, returncode, stdout, stderr, timed_out, wall_s):
        self.args, self.returncode, self.stdout, self.stderr = args, returncode, stdout, stderr
        self.timed_out, self.wall_s = timed_out, wall_s


def session_members(sid):
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="utf-8", errors="replace") as f:
                stat = f.read()
        except OSError:
            continue
        # pid (comm) state ppid pgrp session ...; comm may hold blanks and parentheses. A zombie
        # (state Z) has exited already: it only waits to be reaped.
        fields = stat[stat.rfind(")") + 2:].split()
        if len(fields) > 3 and int(fields[3]) == sid and fields[0] != "Z":
            pids.append(int(entry))
    return pids


def kill_session(leader):
    """SIGTERM the leader's process group (mpirun forwards it to the ranks), then SIGKILL every
    process still in the leader's session."""
    try:
        os.killpg(leader, signal.SIGTERM)
    except ProcessLookupError:
        pass
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and session_members(leader):
        time.sleep(0.1)
    for pid in session_members(leader):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def run_group(args, timeout, env=None, cwd=None):
    """Runs args (stdout and stderr captured as text) in a new session; on time-out kills every
    process of that session and returns with timed_out set."""
    start = time.monotonic()
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env, cwd=cwd, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        kill_session(proc.pid)
        out, err = proc.communicate()
        timed_out = True
    # A rank may outlive a mpirun that exited early; leave nothing behind in any case.
    if session_members(proc.pid):
        kill_session(proc.pid)
    return Completed(args, proc.returncode, out, err, timed_out, time.monotonic() - start)


def launcher_env(binary):
    env = dict(os.environ)
    env["CDPR_DGP"] = os.path.abspath(binary)
    return env


def read_solutions(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r["_point"] = [float(r[n]) for n in NAMES]
        r["_box"] = [(float(r[n + "_lo"]), float(r[n + "_hi"])) for n in NAMES]
    return rows


def compare_solutions(reference, candidate, tolerance=1e-9):
    """Problems (a list of strings, empty when none) of candidate rows against reference rows:
    the same number of rows in the same order, every coordinate within tolerance, the same
    status, ids 1..n (per instance in a batch: the reference's instance and id), and enclosures
    that intersect (both hold the same solution)."""
    problems = []
    if len(candidate) != len(reference):
        problems.append(f"{len(candidate)} rows, the serial run has {len(reference)}")
    for k, (r, c) in enumerate(zip(reference, candidate), 1):
        if "instance" in r and (c.get("instance"), c["id"]) != (r["instance"], r["id"]):
            problems.append(f"row {k} is instance {c.get('instance')} id {c['id']}, "
                            f"serially instance {r['instance']} id {r['id']}")
        elif "instance" not in r and c["id"] != str(k):
            problems.append(f"row {k} has id {c['id']}")
        if c["status"] != r["status"]:
            problems.append(f"row {k} is {c['status']}, serially {r['status']}")
        diff = max(abs(a - b) for a, b in zip(r["_point"], c["_point"]))
        if not diff <= tolerance:
            worst = max(range(len(NAMES)), key=lambda i: abs(r["_point"][i] - c["_point"][i]))
            problems.append(f"row {k}: {NAMES[worst]} differs by {diff:.3g} from the serial run "
                            f"({c['_point'][worst]!r} vs {r['_point'][worst]!r})")
        for n, (a, b) in zip(NAMES, zip(r["_box"], c["_box"])):
            if max(a[0], b[0]) > min(a[1], b[1]):
                problems.append(f"row {k}: the enclosures of {n} do not meet: {b} vs serial {a}")
                break
    return problems
