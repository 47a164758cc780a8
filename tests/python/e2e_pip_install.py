#!/usr/bin/env python3
"""pip install . works: in a fresh virtual environment it builds and installs the module from the
repository (scikit-build-core, pybind11 from PyPI), and the pytest suite passes against the
installed module with no cdpr-dgp binary (CDPR_BINARY unset: the tests comparing with the binary
are skipped), run from a folder outside the repository so nothing else is imported.

Usage: e2e_pip_install.py SOURCE_DIR WORK_DIR. WORK_DIR/venv and WORK_DIR/build (scikit-build's
build folder, kept so a second run compiles only what changed) are reused."""
import os
import shutil
import subprocess
import sys

source, work = (os.path.abspath(a) for a in sys.argv[1:3])
venv = os.path.join(work, "venv")
python = os.path.join(venv, "bin", "python")


def run(cmd, **kw):
    print("+", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, **kw)
    if r.returncode != 0:
        sys.exit(f"e2e_pip_install: failed ({r.returncode}): {' '.join(cmd)}")


if not os.path.exists(python):
    run([sys.executable, "-m", "venv", venv])
run([python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "pytest", "matplotlib"])
run([python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
     "--config-settings=build-dir=" + os.path.join(work, "build"), source])
env = {k: v for k, v in os.environ.items() if k not in ("CDPR_BINARY", "PYTHONPATH")}
env["PATH"] = os.path.join(venv, "bin") + ":/usr/bin:/bin"  # no cdpr-dgp on the PATH
outside = os.path.join(work, "run")
shutil.rmtree(outside, ignore_errors=True)
os.makedirs(outside)
tests = os.path.join(source, "tests", "python", "test_module.py")
# The installed module, not python/cdpr_dgp of the repository: --import-mode=importlib keeps
# the tests' folder off sys.path, and the package's location is checked first.
run([python, "-c", "import cdpr_dgp, sys; f = cdpr_dgp.__file__; print(f); sys.exit('site-packages' not in f)"],
    cwd=outside, env=env)
run([python, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--import-mode=importlib", tests], cwd=outside, env=env)
print("e2e_pip_install: ok")
