#!/usr/bin/env python3
"""End-to-end: bad input exits 2 with one
line `cdpr-dgp: error: ...` on stderr and creates no output folder; --help, --version and check on
a good config exit 0.

Usage: e2e_bad_input.py CDPR_DGP SOURCE_DIR
"""
import os
import resource
import subprocess
import sys
import tempfile
from verdict import finish

failures = []


def run(binary, args, cwd, address_space=None):
    limit = (lambda: resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))) if address_space else None
    return subprocess.run([binary] + args, capture_output=True, text=True, cwd=cwd, timeout=60, preexec_fn=limit)


def expect_error(binary, cwd, args, needle, address_space=None):
    before = sorted(os.listdir(cwd))
    r = run(binary, args, cwd, address_space)
    lines = r.stderr.splitlines()
    what = " ".join(args)
    if r.returncode != 2:
        failures.append(f"'{what}': exit status {r.returncode}, expected 2 (stderr: {r.stderr!r})")
    elif len(lines) != 1 or not lines[0].startswith("cdpr-dgp: error: "):
        failures.append(f"'{what}': stderr is not one 'cdpr-dgp: error:' line: {r.stderr!r}")
    elif needle not in lines[0]:
        failures.append(f"'{what}': stderr lacks {needle!r}: {lines[0]!r}")
    if r.stdout:
        failures.append(f"'{what}': printed on stdout: {r.stdout!r}")
    after = sorted(os.listdir(cwd))
    if after != before:
        failures.append(f"'{what}': created {sorted(set(after) - set(before))}")


def main():
    binary, source = sys.argv[1], sys.argv[2]
    example = os.path.join(source, "configs", "example2.yaml")
    with open(example, encoding="utf-8") as f:
        good = f.read()
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-bad-") as cwd:
        def write(name, text):
            with open(os.path.join(cwd, name), "w", encoding="utf-8") as f:
                f.write(text)
        write("typo.yaml", good.replace("  lengths:", "  lenghts:"))
        typo_line = next(i for i, l in enumerate(good.splitlines(), 1) if l.startswith("  lengths:"))
        write("unreachable.yaml", good.replace("  tension_max: 2.0", "  tension_max: 2.0\n  domain: {x1: [100, 200]}"))
        write("syntax.yaml", "robot: [1, 2\n")
        write("r3_names.yaml", good.replace("  formulation: R1", "  formulation: R1\n  hc4_equations: [5a, 15]"))
        os.mkdir(os.path.join(cwd, "precious"))
        write("precious/notes.txt", "keep me\n")

        expect_error(binary, cwd, ["check", "typo.yaml"],
                     f"typo.yaml:{typo_line}: cables.lenghts: unknown key (did you mean 'lengths'?)")
        expect_error(binary, cwd, ["solve", "typo.yaml"], f"typo.yaml:{typo_line}: cables.lenghts")
        expect_error(binary, cwd, ["solve", "typo.yaml", "--out", "out"], "cables.lenghts")
        expect_error(binary, cwd, ["solve", example, "--set", "solver.epsilon=0", "--out", "out"],
                     "--set solver.epsilon=0: solver.epsilon: must be > 0")
        expect_error(binary, cwd, ["solve", example, "--epsilon", "-1"], "--set solver.epsilon=-1")
        expect_error(binary, cwd, ["check", example, "--tension-max", "many"], "--set search.tension_max=many")
        expect_error(binary, cwd, ["solve", example, "--set", "solver.epsilon"], "--set needs KEY=VALUE")
        expect_error(binary, cwd, ["solve", example, "--formulation", "R4"], "R1, R2 or R3 (r1, r2, r3 also do)")
        expect_error(binary, cwd, ["check", "unreachable.yaml"], "search.domain.x1")
        expect_error(binary, cwd, ["solve", "unreachable.yaml"], "search.domain.x1")
        expect_error(binary, cwd, ["check", "syntax.yaml"], "syntax.yaml:2: YAML syntax error")
        expect_error(binary, cwd, ["check", "missing.yaml"], "missing.yaml: cannot read the config file")
        expect_error(binary, cwd, ["solve", example, "--out", "precious"], "refusing to write into it")
        expect_error(binary, cwd, ["solve", example, "--out"], "--out needs a folder name")
        expect_error(binary, cwd, ["solve"], "solve needs a config file")
        expect_error(binary, cwd, ["check", "a.yaml", "b.yaml"], "takes one config file")
        expect_error(binary, cwd, ["sovle", "a.yaml"], "unknown command 'sovle'")
        expect_error(binary, cwd, ["check", example, "--frobnicate"], "unknown option '--frobnicate'")
        expect_error(binary, cwd, [], "no command given")
        expect_error(binary, cwd, ["solve", example, "--formulation", "R4"], "--formulation needs R1, R2 or R3 (r1, r2, r3 also do), got 'R4'")
        expect_error(binary, cwd, ["check", "r3_names.yaml"], "unknown equation '15' for formulation R1")
        with open(os.path.join(cwd, "precious", "notes.txt"), encoding="utf-8") as f:
            if f.read() != "keep me\n":
                failures.append("--out precious changed the folder")

        r = run(binary, ["check", example], cwd)
        if r.returncode != 0 or not r.stdout.startswith(example + ": ok\n") or len(r.stdout.splitlines()) != 4:
            failures.append(f"check on a good config: status {r.returncode}, stdout {r.stdout!r}")
        # check shows the domain it will search, a tension's own bound included.
        r = run(binary, ["check", example, "--set", "search.domain={tau1: [0, 100]}", "--tension-max", "40"], cwd)
        lines = r.stdout.splitlines()
        if (r.returncode != 0 or "tensions tau1 [0, 100], tau2 [0, 40], tau3 [0, 40] N" not in r.stdout or len(lines) != 4
                or "tau1 [0, 100]" not in lines[2] or not lines[3].startswith("searched box (canonical frame")
                or "x2 [0, 20]" not in lines[2]):
            failures.append(f"check with a tension's own bound: status {r.returncode}, stdout {r.stdout!r}")
        r = run(binary, ["--help"], cwd)
        for word in ["solve", "check", "--out", "--quiet", "--formulation", "--help", "--version", "Exit status"]:
            if r.returncode != 0 or word not in r.stdout:
                failures.append(f"--help: status {r.returncode} or no mention of {word}")
        r = run(binary, ["--version"], cwd)
        if r.returncode != 0 or not r.stdout.startswith("cdpr-dgp "):
            failures.append(f"--version: status {r.returncode}, stdout {r.stdout!r}")
        leftovers = sorted(set(os.listdir(cwd)) - {"typo.yaml", "unreachable.yaml", "syntax.yaml", "r3_names.yaml",
                                                 "precious"})
        if leftovers:
            failures.append(f"left behind: {leftovers}")

    finish(failures)


if __name__ == "__main__":
    main()
