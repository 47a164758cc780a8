#!/usr/bin/env python3
"""The documentation's configs and commands: every shipped config is valid and every command of
the documents runs.

Usage: test_docs.py SOURCE_DIR BUILD_DIR [--list]

(a) Configs. Every configs/*.yaml passes `build/cdpr-dgp check`; every configs/sweeps/*.yaml
    passes `scripts/sweep FILE --dry-run` (the sweep script's own validation: its keys, its
    values, and that each config it names is a YAML file).

(b) Commands. Every command of the fenced ```sh blocks of README.md and docs/*.md (README first,
    then docs/user-guide.md, performance.md, scaling.md, development.md, then any other, in
    document order; a line ending in a backslash goes on on the next) runs with `bash -c` in a
    scratch copy of the repository (build/, results/, .venv/ and .git left out), whose build/ is
    a symlink to BUILD_DIR, so results/ are written in the scratch copy. It must exit with
    status 0, or with N where its comment says `# exit status N`. Commands run in document
    order, so one that reads an earlier one's output (scripts/plot on sweep.csv, --resume of a
    checkpoint, scripts/plot_poses) finds it.

    Skipped, as placeholders: a command with an argument that names a file the scratch copy does
    not have when the command's turn comes (an earlier command may have made it: a venv's
    bin/pip). An argument is a path when it holds a '/' or ends in .yaml, .yml, .csv, .json,
    .checkpoint or .png; it is not checked when it is an output (the value of --out, -o or
    --csv, or under results/) or under build/ (a missing binary there is a failure). An
    absolute path (/opt/openmpi) names another machine's files and is always a placeholder.

    Changed, as listed in SHRINK below: long benchmarks run with smaller sizes (fewer robots,
    repetitions or runs per measurement, a shorter --max-time), the test suite's own
    commands (scripts/test, ctest) run one quick test rather than the whole suite, which holds
    this test, and the user guide's `pip install '.[plot]'` puts the module of BUILD_DIR/python
    on the venv's path instead of compiling it again (the pip install test compiles it). A
    SHRINK entry whose command is no longer in the documents fails the test before anything
    runs (the changed command would otherwise run at full size).
    `cmake -S . -B build` and `cmake --build build` run with the real SOURCE_DIR and BUILD_DIR,
    so they reconfigure and build BUILD_DIR in place (given the scratch copy's symlink, CMake
    would take BUILD_DIR for a new folder and rebuild everything).

    Environment: CDPR_VENV is the repository's .venv (where the scripts make their Python
    environment on first use; the scratch copy would make another each time); as root,
    OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM)=1 so that a bare `mpirun` runs as for any other user
    (scripts/mpirun-cdpr adds --allow-run-as-root itself).

About 3 minutes on 2 cores (more the first time, when the scripts set up .venv). Exit status: 0 all passed, 1 a failure, 77 skipped (the scripts'
Python environment cannot be set up). --list prints each command and what is done with it.
"""
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e"))
from mpi_common import run_group  # noqa: E402
from verdict import finish  # noqa: E402

SKIP = 77
COMMAND_TIMEOUT_S = 300
DOC_ORDER = ["README.md", "docs/user-guide.md", "docs/performance.md", "docs/scaling.md", "docs/development.md"]
QUICK_TEST = "--no-tests=error -R 'e2e: example2$'"

# Documented command -> the command run instead, and why.
SHRINK = {
    "scripts/test": (f"scripts/test {QUICK_TEST}", "one quick test, not the suite that holds this test"),
    "(cd build && ctest --output-on-failure)":
        (f"(cd build && ctest --output-on-failure {QUICK_TEST})", "one quick test, not the whole suite"),
    "scripts/population --count 200 --seed 2 --formulations R1 R3 --tensions none 2 100 --cap 10":
        ("scripts/population --count 2 --seed 2 --formulations R1 R3 --tensions none 2 100 --cap 10", "2 robots, not 200"),
    "scripts/sweep configs/sweeps/scaling.yaml":
        ("scripts/sweep configs/sweeps/scaling.yaml --repetitions 1", "1 repetition: 22 runs, not 94"),
    "scripts/sweep configs/sweeps/paper.yaml":
        ("scripts/sweep configs/sweeps/paper.yaml --repetitions 1", "1 repetition: 12 runs, not 36"),
    "scripts/sweep configs/sweeps/batch.yaml":
        ("scripts/sweep configs/sweeps/batch.yaml --repetitions 1", "1 repetition: 3 runs, not 9"),
    "python3 tests/bench/bench_python.py build/cdpr-dgp build/python":
        ("python3 tests/bench/bench_python.py build/cdpr-dgp build/python --reps 1", "1 run each, not 9"),
    "python3 tests/bench/bench_python.py build/cdpr-dgp build/python configs/example2.yaml":
        ("python3 tests/bench/bench_python.py build/cdpr-dgp build/python configs/example2.yaml --reps 1", "1 run each, not 9"),
    ".venv-cdpr/bin/pip install --quiet .[plot]":
        (".venv-cdpr/bin/pip install --quiet --disable-pip-version-check numpy matplotlib && "
         "echo \"$PWD/build/python\" > \"$(.venv-cdpr/bin/python -c 'import sysconfig; print(sysconfig.get_paths()[\"purelib\"])')/cdpr-build.pth\"",
         "the module of build/python, not compiled a second time: the pip install test compiles it"),
    "build/tests/bench/bench_solve": ("build/tests/bench/bench_solve --repeat 1", "1 run, not 5"),
    "build/tests/bench/bench_solve configs/example1_batch.yaml":
        ("build/tests/bench/bench_solve --repeat 1 configs/example1_batch.yaml", "1 run, not 5"),
    "scripts/bench-parallel --repeat 5":
        ("scripts/bench-parallel --repeat 1 --n 10000", "1 run per measurement, one N"),
    "scripts/bench-parallel configs/example1_batch.yaml":
        ("scripts/bench-parallel configs/example1_batch.yaml --repeat 1 --n 10000", "1 run per measurement, one N"),
    "for K in 2 3; do for r in 1 2 3; do scripts/mpirun-cdpr -np $K solve configs/example2_map.yaml --out results/model/map-K$K-r$r --trace --quiet; done; done":
        ("for K in 2 3; do scripts/mpirun-cdpr -np $K solve configs/example2_map.yaml --out results/model/map-K$K-r1 --trace --quiet; done",
         "one repetition (the full loop takes ~45 s)"),
    "scripts/bench-batch-memory --counts 1000 10000 100000 1000000 --complete 1000 --timed 120":
        ("scripts/bench-batch-memory --counts 1000 --complete 0", "one size, stopped runs only (the full one takes ~6 min)"),
    "build/tests/bench/bench_formulations":
        ("build/tests/bench/bench_formulations --repeat 1", "1 run, not 5"),
    "build/tests/bench/bench_formulations --redundant":
        ("build/tests/bench/bench_formulations --repeat 1 --redundant", "1 run, not 5"),
    "build/tests/bench/bench_formulations --formulations R2p --tension-filter-only --repeat 1 --max-time 30 configs/example2.yaml":
        ("build/tests/bench/bench_formulations --formulations R2p --tension-filter-only --repeat 1 --max-time 2 configs/example2.yaml",
         "stopped after 2 s, not 30"),
}

PATH_SUFFIXES = (".yaml", ".yml", ".csv", ".json", ".checkpoint", ".png")
OUTPUT_OPTIONS = {"--out", "-o", "--csv"}
LEFT_OUT = {"build", "results", ".venv", ".git", "__pycache__"}


def sh_commands(path):
    """(line number, command) of every command of the ```sh blocks of a Markdown file."""
    commands, block, pending = [], False, None
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            stripped = line.strip()
            if stripped.startswith("```"):
                block = stripped == "```sh" if not block else False
                continue
            if not block:
                continue
            if pending is not None:
                start, text = pending
                text += " " + stripped
            else:
                start, text = number, stripped
            if text.endswith("\\"):
                pending = (start, text[:-1].rstrip())
                continue
            pending = None
            if text and not text.startswith("#"):
                commands.append((start, text))
    return commands


def tokens(command):
    return shlex.split(command, comments=True)


def without_comment(command):
    """The command's words less a trailing comment, one blank between them: the key of SHRINK."""
    return " ".join(tokens(command))


def expected_status(command):
    m = re.search(r"\s#.*\bexit status (\d+)\b", command)
    return int(m.group(1)) if m else 0


def path_arguments(command):
    """The arguments of a command that name files (see the module's docstring), outputs left out."""
    words, paths = tokens(command), []
    for i, word in enumerate(words):
        previous = words[i - 1] if i else ""
        if previous in OUTPUT_OPTIONS:
            continue
        values = [word]
        if "=" in word and (word.startswith("-") or re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", word)):
            values = re.split(r"[;\s]+", word.split("=", 1)[1])
        elif word.startswith("-"):
            continue
        for v in values:
            if not v or "=" in v or "{" in v:
                continue
            if "/" in v or v.endswith(PATH_SUFFIXES):
                paths.append(v.strip("()"))
    return paths


def missing_file(command, root):
    """The first argument naming a file the repository lacks, or None."""
    for p in path_arguments(command):
        if os.path.isabs(p):
            return p
        first = p.split("/", 1)[0]
        if first in ("results", "build"):
            continue
        if not glob.glob(os.path.join(root, p)):
            return p
    return None


def plan(source):
    """(document, line, command, what, run) for every command; what: run, shrink, placeholder."""
    docs = [d for d in DOC_ORDER if os.path.isfile(os.path.join(source, d))]
    docs += sorted(os.path.relpath(p, source) for p in glob.glob(os.path.join(source, "docs", "*.md"))
                   if os.path.relpath(p, source) not in docs)
    steps, failures, seen = [], [], set()
    for doc in docs:
        for line, command in sh_commands(os.path.join(source, doc)):
            bare = without_comment(command)
            seen.add(bare)
            missing = missing_file(command, source)
            run, why = SHRINK.get(bare, (command, None))
            what = f"shrunk ({why}): {run}" if why else "run"
            if missing and os.path.isabs(missing):
                steps.append((doc, line, command, f"placeholder ({missing} is not in the repository)", None))
            elif missing:  # perhaps made by an earlier command: checked again when its turn comes
                steps.append((doc, line, command, f"{what}, if an earlier command makes {missing}", run))
            else:
                steps.append((doc, line, command, what, run))
    for command in SHRINK:
        if command not in seen:
            failures.append(f"SHRINK names a command no document has any more: {command}")
    return steps, failures


def real_paths_for_cmake(command, source, build):
    """cmake -S . -B build runs on the real source and build folders (see the docstring)."""
    words = tokens(command)
    if not words or words[0] != "cmake":
        return command
    out = []
    for i, w in enumerate(words):
        previous = words[i - 1] if i else ""
        if previous == "-S" and w == ".":
            w = source
        elif previous in ("-B", "--build") and w == "build":
            w = build
        out.append(shlex.quote(w))
    return " ".join(out)


def scratch_copy(source, build, where):
    root = os.path.join(where, "repo")
    shutil.copytree(source, root, symlinks=True,
                    ignore=lambda d, names: [n for n in names if n in LEFT_OUT or
                                             (d == source and n.startswith("build"))])
    os.symlink(build, os.path.join(root, "build"))
    return root


def environment(source):
    env = dict(os.environ)
    env.pop("CDPR_DGP", None)  # the scratch copy's build/cdpr-dgp
    env.setdefault("CDPR_VENV", os.path.join(source, ".venv"))
    if os.geteuid() == 0:
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return env


def tail(text, lines=15):
    return "\n    ".join(text.strip().splitlines()[-lines:])


def main():
    args = [a for a in sys.argv[1:] if a != "--list"]
    if len(args) != 2:
        print(__doc__)
        sys.exit(2)
    source, build = (os.path.realpath(a) for a in args)
    steps, failures = plan(source)
    if "--list" in sys.argv:
        for doc, line, command, what, _ in steps:
            print(f"{doc}:{line}: {command}\n    {what}")
    if failures or "--list" in sys.argv:
        finish(failures)  # a stale SHRINK: its command would run at full size
        return
    binary = os.path.join(build, "cdpr-dgp")
    if not os.access(binary, os.X_OK):
        finish([f"{binary}: no binary; build first"])
    env = environment(source)
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="cdpr-docs-") as tmp:
        root = scratch_copy(source, build, tmp)

        def run(command, timeout=COMMAND_TIMEOUT_S):
            return run_group(["bash", "-c", command], timeout, env=env, cwd=root)

        # The scripts' Python environment (PyYAML, matplotlib), made now so that a machine
        # without one skips the test instead of failing a command.
        probe = os.path.join(tmp, "probe.py")
        with open(probe, "w", encoding="utf-8") as f:
            f.write(f"import sys\nsys.path.insert(0, {os.path.join(root, 'scripts')!r})\nimport venv_setup\n"
                    "venv_setup.ensure('test_docs', ['yaml', 'matplotlib'], [])\n")
        r = run_group([sys.executable, probe], 900, env=env, cwd=root)
        if r.returncode == 3 or r.timed_out:
            print(f"SKIP: the scripts' Python environment cannot be set up: {r.stderr.strip()}")
            sys.exit(SKIP)
        if r.returncode != 0:
            finish([f"setting up the scripts' Python environment: exit {r.returncode}\n    {tail(r.stderr)}"])

        # (a) The configs.
        for config in sorted(glob.glob(os.path.join(root, "configs", "*.yaml"))):
            name = os.path.relpath(config, root)
            r = run(f"build/cdpr-dgp check {shlex.quote(name)}")
            print(f"check {name}: exit {r.returncode}")
            if r.returncode != 0:
                failures.append(f"build/cdpr-dgp check {name}: exit {r.returncode}\n    {tail(r.stderr)}")
        for sweep in sorted(glob.glob(os.path.join(root, "configs", "sweeps", "*.yaml"))):
            name = os.path.relpath(sweep, root)
            r = run(f"scripts/sweep {shlex.quote(name)} --dry-run")
            print(f"scripts/sweep {name} --dry-run: exit {r.returncode}")
            if r.returncode != 0:
                failures.append(f"scripts/sweep {name} --dry-run: exit {r.returncode}\n    {tail(r.stderr)}")

        # (b) The commands.
        for doc, line, command, what, runnable in steps:
            where = f"{doc}:{line}"
            if runnable is None:
                print(f"{where}: skipped, {what}: {command}")
                continue
            missing = missing_file(command, root)
            if missing:
                print(f"{where}: skipped, placeholder ({missing} is not in the scratch copy): {command}")
                continue
            runnable = real_paths_for_cmake(runnable, source, build)
            want = expected_status(command)
            r = run(runnable)
            status = "timed out" if r.timed_out else f"exit {r.returncode}"
            print(f"{where}: {status} in {r.wall_s:.1f} s: {runnable}")
            if r.timed_out or r.returncode != want:
                failures.append(f"{where}: `{runnable}`: {status}, expected exit {want}\n"
                                f"    stdout: {tail(r.stdout, 5)}\n    stderr: {tail(r.stderr)}")
    print(f"{len(steps)} commands ({sum(s[4] is not None for s in steps)} run) in "
          f"{time.monotonic() - start:.0f} s")
    finish(failures)


if __name__ == "__main__":
    main()
