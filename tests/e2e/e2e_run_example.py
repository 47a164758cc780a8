#!/usr/bin/env python3
"""End-to-end: scripts/run-example, in a copy of scripts/ and configs/, with a stub `cmake` first
on PATH that records its arguments, prints a hundred lines as a build does and "builds"
build/cdpr-dgp as a link to the real binary; the solve is the real one (scripts/mpirun-cdpr).

- no build/: run-example configures it, then builds the target cdpr-dgp alone; stdout is the
  solver's output (6 solutions), stderr two lines, the build's output in build/run-example-build.log;
- build/ configured already (tests on, as scripts/test leaves it): no configure, the cache untouched;
- a failing build: the exit status is cmake's, nothing on stdout, the log's end on stderr.

Usage: e2e_run_example.py CDPR_DGP SOURCE_DIR
"""
import json
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import run_group  # noqa: E402
from verdict import finish  # noqa: E402

STUB_CMAKE = """#!{python}
import json, os, sys
args = sys.argv[1:]
with open(os.environ["STUB_CMAKE_RECORD"], "a") as f:
    f.write(json.dumps(args) + "\\n")
if args[0] == "--build":
    for i in range(1, 101):
        print(f"[{{i}}/100] Building CXX object src/CMakeFiles/unit{{i}}.cpp.o")
    if os.environ.get("STUB_BUILD_FAILS"):
        sys.stdout.flush()
        print("unit100.cpp:1:2: error: broken on purpose", file=sys.stderr)
        sys.exit(1)
    if not os.path.exists("build/cdpr-dgp"):
        os.symlink({binary!r}, "build/cdpr-dgp")
else:
    print("-- Configuring done")
    os.makedirs("build", exist_ok=True)
    with open("build/CMakeCache.txt", "w") as f:
        f.write("CDPR_BUILD_TESTS:BOOL=ON\\n")
"""
CONFIGURE = ["-S", ".", "-B", "build", "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"]
BUILD = ["--build", "build", "--target", "cdpr-dgp"]
CACHE = "# scripts/test's build\nCDPR_BUILD_TESTS:BOOL=ON\n"


def main():
    binary, source = os.path.abspath(sys.argv[1]), sys.argv[2]
    failures = []

    def check(ok, message):
        if not ok:
            failures.append(message)

    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-run-example-") as tmp:
        tree, stubs, record = os.path.join(tmp, "tree"), os.path.join(tmp, "stubs"), os.path.join(tmp, "cmake.jsonl")
        for d in ["scripts", "configs"]:
            shutil.copytree(os.path.join(source, d), os.path.join(tree, d), ignore=shutil.ignore_patterns("__pycache__"))
        os.makedirs(stubs)
        with open(os.path.join(stubs, "cmake"), "w", encoding="utf-8") as f:
            f.write(STUB_CMAKE.format(python=sys.executable, binary=binary))
        os.chmod(os.path.join(stubs, "cmake"), 0o755)
        env = {k: v for k, v in os.environ.items() if not k.startswith(("CDPR_", "SLURM_"))}
        env.update(PATH=stubs + os.pathsep + env.get("PATH", ""), STUB_CMAKE_RECORD=record)
        log = os.path.join(tree, "build", "run-example-build.log")
        cache = os.path.join(tree, "build", "CMakeCache.txt")

        def run_example(name, extra_env=None):
            if os.path.exists(record):
                os.remove(record)
            out = os.path.join(tmp, name)
            r = run_group([os.path.join(tree, "scripts", "run-example"), "--out", out], 300,
                          env=dict(env, **(extra_env or {})))
            calls = []
            if os.path.exists(record):
                with open(record, encoding="utf-8") as f:
                    calls = [json.loads(line) for line in f]
            logged = ""
            if os.path.exists(log):
                with open(log, encoding="utf-8") as f:
                    logged = f.read()
            print(f"--- {name}: exit status {r.returncode}, cmake calls {calls}\nstderr:\n{r.stderr}")
            check(not r.timed_out, f"{name}: timed out")
            check("Building CXX" not in r.stdout, f"{name}: the build's lines reached stdout")
            check("[100/100] Building CXX" in logged, f"{name}: the build's output is not in {log}")
            return r, calls, out

        # No build/ yet.
        r, calls, out = run_example("fresh")
        check(r.returncode == 0, f"fresh: exit status {r.returncode}")
        check(calls == [CONFIGURE, BUILD], f"fresh: cmake called with {calls}, expected {[CONFIGURE, BUILD]}")
        check(r.stdout.startswith("cdpr-dgp: solving") and "6 solutions (all certified)" in r.stdout,
              f"fresh: stdout is not the solver's output: {r.stdout!r}")
        lines = r.stderr.splitlines()
        check(len(lines) == 2 and lines[0] == "cdpr-dgp: configuring build/ ..."
              and lines[1].startswith("cdpr-dgp: building the solver"), f"fresh: stderr {lines}")
        check(os.path.exists(os.path.join(out, "summary.json")), "fresh: --out did not reach cdpr-dgp")

        # build/ configured by scripts/test: built as it is.
        os.makedirs(os.path.dirname(cache), exist_ok=True)
        with open(cache, "w", encoding="utf-8") as f:
            f.write(CACHE)
        r, calls, _ = run_example("configured")
        check(r.returncode == 0 and "6 solutions (all certified)" in r.stdout,
              f"configured: exit status {r.returncode}, stdout {r.stdout!r}")
        check(calls == [BUILD], f"configured: cmake called with {calls}, expected {[BUILD]}")
        check("configuring" not in r.stderr, "configured: configured again")
        with open(cache, encoding="utf-8") as f:
            check(f.read() == CACHE, "configured: CMakeCache.txt changed")

        # A failing build.
        r, calls, _ = run_example("failing", {"STUB_BUILD_FAILS": "1"})
        check(r.returncode == 1, f"failing: exit status {r.returncode}, expected cmake's 1")
        check(r.stdout == "", f"failing: stdout {r.stdout!r}")
        lines = r.stderr.splitlines()
        check("the build failed" in r.stderr and lines[-1:] == ["unit100.cpp:1:2: error: broken on purpose"]
              and len(lines) <= 25 and "[1/100]" not in r.stderr,
              f"failing: stderr is not the log's end in a few lines: {lines}")
    finish(failures)


if __name__ == "__main__":
    main()
