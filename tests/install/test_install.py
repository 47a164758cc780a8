#!/usr/bin/env python3
"""The installation: `cmake --install BUILD --prefix P` into a temporary P, then

- the files a user needs are there (binary, launcher, scripts, configs, headers, CMake package);
- tests/install/consumer, built against P alone (CMAKE_PREFIX_PATH=P, find_package(cdpr_dgp)),
  solves Example 2 through the library, built in code and loaded from P's example2.yaml: 5 and 5;
- P/bin/cdpr-dgp --version, and P/bin/mpirun-cdpr check P/share/cdpr-dgp/configs/example1.yaml
  (the launcher finds the binary beside it), exit 0;
- the installed scripts find the installed programs, and a venv outside P: P's population runs
  one robot with P's binary.

Usage: test_install.py CMAKE BUILD_DIR CONSUMER_DIR GENERATOR CXX_COMPILER
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e"))
from verdict import finish  # noqa: E402

EXPECTED = [
    "bin/cdpr-dgp", "bin/mpirun-cdpr",
    "share/cdpr-dgp/configs/example1.yaml", "share/cdpr-dgp/configs/example2.yaml",
    "include/cdpr/model/dgp_problem.hpp", "include/cdpr/solve/serial_driver.hpp", "include/cdpr/io/config.hpp",
] + [f"share/cdpr-dgp/scripts/{s}" for s in [
    "sweep", "plot", "plot_poses", "population", "compare", "trace-model", "equilibrium_check.py", "venv_setup.py",
    "requirements.txt", "cdpr_paths.py", "cdpr_installed.py"]]
NOT_INSTALLED = ["include/cdpr/parallel/master.hpp"]  # the MPI layer's: its library is not installed
PATHS = "import sys; sys.path.insert(0, sys.argv[1]); import cdpr_paths as p; print(p.BINARY); print(p.LAUNCHER); print(p.VENV)"


def main():
    cmake, build, consumer, generator, cxx = sys.argv[1:6]
    failures = []

    def run(name, cmd, **kw):
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300, **kw)
        if r.returncode != 0:
            failures.append(f"{name}: exit status {r.returncode}: {' '.join(cmd)}\n{(r.stdout + r.stderr)[-3000:]}")
        return r

    with tempfile.TemporaryDirectory(prefix="cdpr-install-") as tmp:
        prefix = os.path.join(tmp, "prefix")
        env = {k: v for k, v in os.environ.items() if not k.startswith("CDPR_")}
        if run("install", [cmake, "--install", build, "--prefix", prefix]).returncode != 0:
            finish(failures)
        share = os.path.join(prefix, "share", "cdpr-dgp")
        for f in EXPECTED:
            if not os.path.isfile(os.path.join(prefix, f)):
                failures.append(f"not installed: {f}")
        for f in NOT_INSTALLED:
            if os.path.exists(os.path.join(prefix, f)):
                failures.append(f"installed: {f}")

        # A consumer of the CMake package.
        cbuild = os.path.join(tmp, "consumer")
        r = run("consumer: configure", [cmake, "-S", consumer, "-B", cbuild, "-G", generator,
                                        f"-DCMAKE_CXX_COMPILER={cxx}", "-DCMAKE_BUILD_TYPE=Release",
                                        f"-DCMAKE_PREFIX_PATH={prefix}"], env=env)
        if r.returncode == 0 and run("consumer: build", [cmake, "--build", cbuild], env=env).returncode == 0:
            example2 = os.path.join(share, "configs", "example2.yaml")
            r = run("consumer", [os.path.join(cbuild, "consumer"), example2], env=env)
            print(r.stdout, end="")
            expected = f"built in code: 5 solutions\nloaded from {example2}: 5 solutions\n"
            if r.stdout != expected:
                failures.append(f"consumer printed {r.stdout!r}, expected {expected!r}")

        # The installed programs.
        r = run("cdpr-dgp --version", [os.path.join(prefix, "bin", "cdpr-dgp"), "--version"], env=env)
        if not r.stdout.startswith("cdpr-dgp "):
            failures.append(f"cdpr-dgp --version printed {r.stdout!r}")
        run("mpirun-cdpr check", [os.path.join(prefix, "bin", "mpirun-cdpr"), "check",
                                  os.path.join(share, "configs", "example1.yaml")], env=env, cwd=tmp)

        # The installed scripts' view of where things are.
        r = run("cdpr_paths", [sys.executable, "-c", PATHS, os.path.join(share, "scripts")], env=env)
        found = [os.path.realpath(p) for p in r.stdout.split("\n")[:3]]
        want = [os.path.realpath(os.path.join(prefix, "bin", b)) for b in ["cdpr-dgp", "mpirun-cdpr"]]
        if found[:2] != want or len(found) < 3 or found[2].startswith(os.path.realpath(prefix)):
            failures.append(f"cdpr_paths in an installed copy: BINARY, LAUNCHER, VENV = {found}; expected {want} "
                            "and a venv outside the prefix")
        r = run("population", [os.path.join(share, "scripts", "population"), "--count", "1", "--formulations", "R1",
                               "--tensions", "10", "--out", os.path.join(tmp, "population"), "--check"], env=env, cwd=tmp)
        if "checks: 0 failure(s)" not in r.stdout:
            failures.append(f"population with the installed binary printed {r.stdout!r}")
    finish(failures)


if __name__ == "__main__":
    main()
