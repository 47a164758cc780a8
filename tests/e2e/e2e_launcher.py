#!/usr/bin/env python3
"""End-to-end: the command lines scripts/mpirun-cdpr builds, with stub launchers (mpirun,
mpiexec, srun) first on PATH that record their arguments and CDPR_LAUNCHER instead of running
anything, and mostly a stub binary that records its `check` (exit 0, or STUB_CHECK_STATUS):

- Open MPI: -np K --bind-to none, --allow-run-as-root as root, --oversubscribe when K > nproc,
  then CDPR_MPIRUN_ARGS; MPICH: -n K -bind-to none and neither Open MPI flag (MPIRUN=mpiexec);
- the MPI found from `mpirun --version` when the binary tells nothing (the stub is a script), and
  from the libraries of the real binary (ldd) even when `mpirun --version` says otherwise;
- in a SLURM allocation: srun -n SLURM_NTASKS (else SLURM_NPROCS, else no -n), -np overriding it,
  CDPR_SRUN_ARGS and not CDPR_MPIRUN_ARGS; CDPR_LAUNCH=mpirun there, CDPR_LAUNCH=srun outside;
- CDPR_LAUNCHER as exported to the launcher in each case; a failing check runs no launcher, a
  bad CDPR_LAUNCH or CDPR_MPI_FLAVOUR is refused.

Usage: e2e_launcher.py CDPR_DGP MPIRUN_CDPR CONFIG.yaml
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from verdict import finish  # noqa: E402

# A launcher or a binary that records what it was given; a launcher answers --version.
STUB = """#!{python}
import json, os, sys
if sys.argv[1:] == ["--version"]:
    print(os.environ.get("STUB_VERSION", ""))
    sys.exit(0)
with open(os.environ["STUB_RECORD"], "a") as f:
    f.write(json.dumps([os.path.basename(sys.argv[0]), sys.argv[1:], os.environ.get("CDPR_LAUNCHER")]) + "\\n")
sys.exit(int(os.environ.get("STUB_CHECK_STATUS", "0")))
"""
OPEN_MPI_VERSION = "mpirun (Open MPI) 4.1.4\n\nReport bugs to http://www.open-mpi.org/community/help/"
HYDRA_VERSION = "HYDRA build details:\n    Version:                                 4.0.2"


def main():
    real_binary, launcher, config = (os.path.abspath(a) for a in sys.argv[1:4])
    failures = []
    cores = int(subprocess.run(["nproc"], capture_output=True, text=True, check=True).stdout)
    as_root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
    ldd = subprocess.run(["ldd", real_binary], capture_output=True, text=True).stdout
    real_flavour = "openmpi" if "libmpi.so.40" in ldd else "mpich" if "libmpich" in ldd else None

    def open_mpi(k, extra=()):
        return ["-np", str(k), "--bind-to", "none"] + as_root + (["--oversubscribe"] if k > cores else []) + list(extra)

    def mpich(k):
        return ["-n", str(k), "-bind-to", "none"]

    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-launcher-") as tmp:
        stubs, record = os.path.join(tmp, "stubs"), os.path.join(tmp, "record.jsonl")
        os.makedirs(stubs)
        for name in ["mpirun", "mpiexec", "srun", "cdpr-dgp"]:
            with open(os.path.join(stubs, name), "w", encoding="utf-8") as f:
                f.write(STUB.format(python=sys.executable))
            os.chmod(os.path.join(stubs, name), 0o755)
        stub_binary = os.path.join(stubs, "cdpr-dgp")
        base = {k: v for k, v in os.environ.items() if not k.startswith(("CDPR_", "SLURM_")) and k != "MPIRUN"}
        base.update(PATH=stubs + os.pathsep + base.get("PATH", ""), STUB_RECORD=record, STUB_VERSION=OPEN_MPI_VERSION)

        def case(name, args, env, expected, status=0, binary=stub_binary, stderr_has=None):
            """Runs the launcher with args; expected: the recorded (program, arguments,
            CDPR_LAUNCHER) of the launcher, or None when none may run."""
            if os.path.exists(record):
                os.remove(record)
            r = subprocess.run([launcher] + args, capture_output=True, text=True, timeout=60,
                               env=dict(base, CDPR_DGP=binary, **env), cwd=tmp)
            calls = []
            if os.path.exists(record):
                with open(record, encoding="utf-8") as f:
                    calls = [json.loads(line) for line in f]
            launched = [c for c in calls if c[0] != "cdpr-dgp"]
            want = [list(expected)] if expected else []
            print(f"{name}: exit status {r.returncode}, {launched}")
            if r.returncode != status:
                failures.append(f"{name}: exit status {r.returncode}, expected {status}; stderr {r.stderr!r}")
            if launched != want:
                failures.append(f"{name}: launched {launched}, expected {want}")
            if binary == stub_binary and expected and calls[:1] != [["cdpr-dgp", ["check", "--", "robot.yaml"], None]]:
                failures.append(f"{name}: the config was not checked first: {calls}")
            if stderr_has and stderr_has not in r.stderr:
                failures.append(f"{name}: stderr {r.stderr!r} lacks {stderr_has!r}")

        solve = ["solve", "robot.yaml"]
        k = cores + 1
        on = lambda tail: [stub_binary] + tail  # noqa: E731
        # Open MPI, from CDPR_MPI_FLAVOUR: the default K oversubscribes; -np 1 with extra options.
        case("Open MPI, default K", solve, {"CDPR_MPI_FLAVOUR": "openmpi"},
             ("mpirun", open_mpi(k) + on(solve), f"{launcher} -np {k}"))
        case("Open MPI, -np 1, CDPR_MPIRUN_ARGS", ["-np", "1"] + solve,
             {"CDPR_MPI_FLAVOUR": "openmpi", "CDPR_MPIRUN_ARGS": "--mca btl tcp,self"},
             ("mpirun", open_mpi(1, ["--mca", "btl", "tcp,self"]) + on(solve), f"{launcher} -np 1"))
        case("MPICH through MPIRUN=mpiexec", ["-np", str(k)] + solve, {"CDPR_MPI_FLAVOUR": "mpich", "MPIRUN": "mpiexec"},
             ("mpiexec", mpich(k) + on(solve), f"{launcher} -np {k}"))
        # Detection: a binary ldd cannot read leaves it to `mpirun --version`.
        case("MPICH from mpirun --version", ["-np", "2"] + solve, {"STUB_VERSION": HYDRA_VERSION},
             ("mpirun", mpich(2) + on(solve), f"{launcher} -np 2"))
        case("Open MPI from mpirun --version", ["-np", "2"] + solve, {},
             ("mpirun", open_mpi(2) + on(solve), f"{launcher} -np 2"))
        # The real binary: its libraries decide, whatever mpirun --version says.
        if real_flavour is None:
            failures.append(f"{real_binary} links neither libmpi.so.40 nor libmpich: {ldd}")
        else:
            options = open_mpi(2) if real_flavour == "openmpi" else mpich(2)
            lying = HYDRA_VERSION if real_flavour == "openmpi" else OPEN_MPI_VERSION
            case(f"the real binary ({real_flavour}, from ldd)", ["-np", "2", "solve", config], {"STUB_VERSION": lying},
                 ("mpirun", options + [real_binary, "solve", config], f"{launcher} -np 2"), binary=real_binary)

        # SLURM.
        slurm = {"SLURM_JOB_ID": "42", "SLURM_NTASKS": "7", "CDPR_MPIRUN_ARGS": "--mca btl tcp,self"}
        case("SLURM: srun -n SLURM_NTASKS", solve, slurm, ("srun", ["-n", "7"] + on(solve), f"{launcher} -np 7"))
        case("SLURM: -np overrides, CDPR_SRUN_ARGS", ["-np", "3"] + solve, dict(slurm, CDPR_SRUN_ARGS="--mpi=pmix"),
             ("srun", ["-n", "3", "--mpi=pmix"] + on(solve), f"{launcher} -np 3"))
        case("SLURM: SLURM_NPROCS", solve, {"SLURM_JOB_ID": "42", "SLURM_NPROCS": "4"},
             ("srun", ["-n", "4"] + on(solve), f"{launcher} -np 4"))
        case("SLURM: no task count", solve, {"SLURM_JOB_ID": "42"}, ("srun", on(solve), launcher))
        case("SLURM: CDPR_LAUNCH=mpirun", solve, dict(slurm, CDPR_LAUNCH="mpirun", CDPR_MPI_FLAVOUR="openmpi"),
             ("mpirun", open_mpi(7, ["--mca", "btl", "tcp,self"]) + on(solve), f"CDPR_LAUNCH=mpirun {launcher} -np 7"))
        case("no SLURM: CDPR_LAUNCH=srun", solve, {"CDPR_LAUNCH": "srun"},
             ("srun", on(solve), f"CDPR_LAUNCH=srun {launcher}"))

        # No launcher: a failing check, another command, bad settings.
        case("a failing check", solve, {"STUB_CHECK_STATUS": "2"}, None, status=2)
        case("check alone", ["check", "robot.yaml"], {"SLURM_JOB_ID": "42"}, None)
        case("bad CDPR_LAUNCH", solve, {"CDPR_LAUNCH": "ssh"}, None, status=2, stderr_has="CDPR_LAUNCH")
        case("bad CDPR_MPI_FLAVOUR", solve, {"CDPR_MPI_FLAVOUR": "lam"}, None, status=2, stderr_has="CDPR_MPI_FLAVOUR")
    finish(failures)


if __name__ == "__main__":
    main()
