"""Where the scripts of this folder find cdpr-dgp, its launcher and their Python environment.

In a source tree: build/cdpr-dgp, scripts/mpirun-cdpr and .venv/ at its root. In an installed
copy (cmake --install: these scripts in share/cdpr-dgp/scripts), cdpr_installed.py, which only
the installation writes, names the bin folder that holds both programs, and the environment goes
to ~/.cache/cdpr-dgp/venv, since the installed folders may not be the user's to write.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from cdpr_installed import BINDIR
except ImportError:  # a source tree
    BINARY = os.path.join(HERE, "..", "build", "cdpr-dgp")
    LAUNCHER = os.path.join(HERE, "mpirun-cdpr")
    VENV = os.path.join(HERE, "..", ".venv")
else:
    BINARY = os.path.join(HERE, BINDIR, "cdpr-dgp")
    LAUNCHER = os.path.join(HERE, BINDIR, "mpirun-cdpr")
    VENV = os.path.join(os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "cdpr-dgp", "venv")
