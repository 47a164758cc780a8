#!/usr/bin/env python3
"""Runs tests/python with pytest on the module built in BUILD/python (ctest "python: module").

Usage: run_pytest.py BUILD_PYTHON_DIR [BINARY] [pytest arguments]. pytest, numpy and matplotlib
come from the project's virtual environment (scripts/venv_setup.py installs scripts/requirements.txt
into it on first use); the module must be built for that Python (the venv's is the system's)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import venv_setup  # noqa: E402

venv_setup.ensure("run_pytest", ["pytest", "numpy", "matplotlib", "pyarrow"], sys.argv[1:])
import pytest  # noqa: E402

module_dir, rest = sys.argv[1], sys.argv[2:]
if rest and not rest[0].startswith("-"):
    os.environ["CDPR_BINARY"] = rest.pop(0)
sys.path.insert(0, os.path.abspath(module_dir))
sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", HERE, *rest]))
