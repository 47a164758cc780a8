"""The Python environment of the scripts in this folder (plot_poses, sweep, plot).

ensure(prog, modules, argv) returns when every module of `modules` can be imported. Otherwise it
creates a virtual environment ($CDPR_VENV, else cdpr_paths.VENV: .venv/ at the repository root)
with python3 -m venv, installs scripts/requirements.txt into it with pip (once: a marker file
remembers which requirements were installed, so a changed requirements.txt is installed again),
and runs the calling script again with the venv's Python and the same arguments. When that
cannot be done it prints the reason and exits with EXIT_NO_ENVIRONMENT (3). Scripts started
together on a fresh clone (two sweeps, or the test suite run in parallel) set it up once: the
setup holds an exclusive lock on a file beside the venv (.venv.lock), and a script that waited
for it finds the venv made.
"""
import fcntl
import importlib.util
import os
import subprocess
import sys

from cdpr_paths import VENV

HERE = os.path.dirname(os.path.abspath(__file__))
REQUIREMENTS = os.path.join(HERE, "requirements.txt")
EXIT_NO_ENVIRONMENT = 3


def _fail(prog, message):
    print(f"{prog}: error: {message}", file=sys.stderr)
    sys.exit(EXIT_NO_ENVIRONMENT)


def ensure(prog, modules, argv):
    if all(importlib.util.find_spec(m) is not None for m in modules):
        return
    venv = os.path.abspath(os.environ.get("CDPR_VENV", VENV))
    python = os.path.join(venv, "bin", "python")
    if os.path.abspath(sys.prefix) == venv:
        _fail(prog, f"{', '.join(modules)} missing from {venv} although it was set up; remove that folder and retry")
    with open(REQUIREMENTS, encoding="utf-8") as f:
        wanted = f.read()
    if not _set_up_already(venv, python, wanted):
        _lock_and_set_up(prog, venv, python, wanted)
    script = os.path.abspath(sys.argv[0])
    os.execv(python, [python, script] + list(argv))


def _set_up_already(venv, python, wanted):
    marker = os.path.join(venv, ".cdpr-requirements")
    if not (os.path.exists(marker) and os.path.exists(python)):
        return False
    with open(marker, encoding="utf-8") as f:
        return f.read() == wanted


def _lock_and_set_up(prog, venv, python, wanted):
    # (a venv already set up needs no lock, so it may sit where this user cannot write)
    try:
        os.makedirs(os.path.dirname(venv), exist_ok=True)
        lock = open(venv + ".lock", "w", encoding="utf-8")
    except OSError as e:
        _fail(prog, f"cannot open {venv}.lock: {e}")
    with lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # held until the file closes
        if _set_up_already(venv, python, wanted):  # by the script that held the lock before
            return
        print(f"{prog}: setting up {venv} (python3 -m venv, pip install -r {REQUIREMENTS})", file=sys.stderr)
        steps = [] if os.path.exists(python) else [[sys.executable, "-m", "venv", venv]]
        steps.append([python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-r", REQUIREMENTS])
        for step in steps:
            try:
                r = subprocess.run(step, capture_output=True, text=True, timeout=900)
            except (OSError, subprocess.TimeoutExpired) as e:
                _fail(prog, f"{' '.join(step)}: {e}")
            if r.returncode != 0:
                tail = (r.stderr or r.stdout).strip().splitlines()[-3:]
                _fail(prog, f"{' '.join(step)} failed (exit {r.returncode}): " + " | ".join(tail))
        with open(os.path.join(venv, ".cdpr-requirements"), "w", encoding="utf-8") as f:
            f.write(wanted)
