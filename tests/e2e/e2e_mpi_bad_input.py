#!/usr/bin/env python3
"""End-to-end: bad input under MPI. With K=3 ranks, a config with a typo, a YAML syntax error or
a missing file, an --out folder that must not be replaced and an unknown option give exit status 2, exactly one
`cdpr-dgp: error: ...` line on stderr (rank 0 alone reports; the other ranks say nothing),
nothing on stdout, and no output folder. Through scripts/mpirun-cdpr that line is all of stderr
(the config and the command line are checked before mpirun starts); through a bare mpirun, mpirun may add notes of its
own, but our program still prints one line.

Usage: e2e_mpi_bad_input.py CDPR_DGP MPIRUN_CDPR SOURCE_DIR
"""
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import launcher_env, run_group  # noqa: E402
from verdict import finish

TIMEOUT_S = 120
failures = []


def bare_mpirun(k):
    cmd = [shutil.which("mpirun") or "mpirun", "-np", str(k), "--bind-to", "none", "--oversubscribe"]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd


def expect_error(cmd, cwd, env, needle, only_line):
    before = sorted(os.listdir(cwd))
    r = run_group(cmd, TIMEOUT_S, env=env, cwd=cwd)
    what = " ".join(os.path.basename(c) if i == 0 else c for i, c in enumerate(cmd))
    print(f"  {r.wall_s:5.2f} s  {' '.join(cmd[cmd.index('solve'):])}  ({'launcher' if cmd[0].endswith('mpirun-cdpr') else 'mpirun'})")
    ours = [l for l in r.stderr.splitlines() if l.startswith("cdpr-dgp")]
    if r.timed_out:
        failures.append(f"'{what}': no answer in {TIMEOUT_S} s (killed)")
    elif r.returncode != 2:
        failures.append(f"'{what}': exit status {r.returncode}, expected 2 (stderr: {r.stderr!r})")
    elif len(ours) != 1 or not ours[0].startswith("cdpr-dgp: error: "):
        failures.append(f"'{what}': {len(ours)} lines from cdpr-dgp on stderr, expected one error line: {r.stderr!r}")
    elif needle not in ours[0]:
        failures.append(f"'{what}': the error lacks {needle!r}: {ours[0]!r}")
    elif only_line and r.stderr.splitlines() != ours:
        failures.append(f"'{what}': stderr holds more than our line: {r.stderr!r}")
    if r.stdout:
        failures.append(f"'{what}': printed on stdout: {r.stdout!r}")
    after = sorted(os.listdir(cwd))
    if after != before:
        failures.append(f"'{what}': created {sorted(set(after) - set(before))}")


def main():
    binary, launcher, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
    example = os.path.abspath(os.path.join(source, "configs", "example2.yaml"))
    with open(example, encoding="utf-8") as f:
        good = f.read()
    env = launcher_env(binary)
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-mpi-bad-") as cwd:
        with open(os.path.join(cwd, "typo.yaml"), "w", encoding="utf-8") as f:
            f.write(good.replace("  lengths:", "  lenghts:"))
        with open(os.path.join(cwd, "syntax.yaml"), "w", encoding="utf-8") as f:
            f.write("robot: [1, 2\n")
        with open(os.path.join(cwd, "r1_names.yaml"), "w", encoding="utf-8") as f:
            f.write(good.replace("  formulation: R1", "  formulation: R1\n  hc4_equations: [5a, 10a]"))
        os.mkdir(os.path.join(cwd, "precious"))
        with open(os.path.join(cwd, "precious", "notes.txt"), "w", encoding="utf-8") as f:
            f.write("keep me\n")
        typo_line = next(i for i, l in enumerate(good.splitlines(), 1) if l.startswith("  lengths:"))

        launch = [launcher, "-np", "3"]
        # The config is checked before mpirun starts: our line is all of stderr.
        expect_error(launch + ["solve", "typo.yaml", "--out", "out"], cwd, env,
                     f"typo.yaml:{typo_line}: cables.lenghts: unknown key", True)
        expect_error(launch + ["solve", "syntax.yaml"], cwd, env, "syntax.yaml:2: YAML syntax error", True)
        expect_error(launch + ["solve", "missing.yaml", "--quiet"], cwd, env, "missing.yaml: cannot read the config file", True)
        # --formulation is part of the check: R1's equation names are not R3's.
        expect_error(launch + ["solve", "r1_names.yaml", "--formulation", "R3"], cwd, env,
                     "unknown equation '10a' for formulation R3", True)
        expect_error(launch + ["solve", example, "--formulation", "R5"], cwd, env, "--formulation needs R1, R2 or R3", True)
        # A bad command line: cdpr-dgp alone answers, without mpirun.
        expect_error(launch + ["solve", example, "--frobnicate"], cwd, env, "unknown option '--frobnicate'", True)
        expect_error(launch + ["solve", example, "--bisections-per-job", "0"], cwd, env, "--bisections-per-job needs", True)
        expect_error(launch + ["solve"], cwd, env, "solve needs a config file", True)
        # Found by rank 0 only once mpirun runs: mpirun's notes may follow our line.
        expect_error(launch + ["solve", example, "--out", "precious"], cwd, env, "refusing to write into it", False)
        # A bare mpirun: every rank reads the config, rank 0 alone reports.
        mpirun = bare_mpirun(3) + [binary]
        expect_error(mpirun + ["solve", "typo.yaml", "--out", "out"], cwd, env, "cables.lenghts: unknown key", False)
        expect_error(mpirun + ["solve", example, "--frobnicate"], cwd, env, "unknown option '--frobnicate'", False)
        with open(os.path.join(cwd, "precious", "notes.txt"), encoding="utf-8") as f:
            if f.read() != "keep me\n" or os.listdir(os.path.join(cwd, "precious")) != ["notes.txt"]:
                failures.append("--out precious changed the folder")
        r = run_group([launcher, "-np", "0", "solve", example], TIMEOUT_S, env=env, cwd=cwd)
        if r.returncode != 2 or len(r.stderr.splitlines()) != 1 or "whole number" not in r.stderr:
            failures.append(f"launcher -np 0: status {r.returncode}, stderr {r.stderr!r}")
    finish(failures)


if __name__ == "__main__":
    main()
