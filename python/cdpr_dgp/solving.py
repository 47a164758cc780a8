"""solve() and solve_batch(): the config they build, and the call into the C++ core."""
from __future__ import annotations

import json
import operator
import os

from typing import Any, Mapping, Optional, Sequence, Union

from . import _core
from .config import Config
from .result import Result
from .robot import Robot

# Keyword argument -> the config key it sets (docs/user-guide.md, "Configuration").
_KEYS = {
    "formulation": "solver.formulation",
    "epsilon": "solver.epsilon",
    "tension_max": "search.tension_max",
    "domain": "search.domain",
    "max_time": "solver.max_time",
    "slack_cables": "search.slack_cables",
}


def _set(data, dotted, value):
    node = data
    *sections, last = dotted.split(".")
    for s in sections:
        if not isinstance(node.get(s), dict):
            node[s] = {}
        node = node[s]
    node[last] = value


def _plain(value):
    """numpy scalars and arrays as Python numbers and lists (json cannot write them)."""
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _lengths(value, what):
    """Three lengths as given (the core checks their values, with the command line's messages)."""
    try:
        triple = list(value)
    except TypeError:
        raise ValueError(f"{what}: expected 3 cable lengths [rho1, rho2, rho3], got {value!r}") from None
    if len(triple) != 3:
        raise ValueError(f"{what}: expected 3 cable lengths [rho1, rho2, rho3], got {len(triple)} values")
    for v in triple:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ValueError(f"{what}: expected 3 numbers, got {v!r}")
    return triple


def _config(robot, lengths, batch, kwargs, options):
    """The config (a dict of the YAML keys) and, per key that an argument set, that argument's name."""
    if isinstance(robot, Config):
        data = robot.copy().data
        name = robot.name
        if lengths is not None:
            data["cables"] = {}
    elif isinstance(robot, Robot):
        data, name = {"robot": robot.as_config()}, "python"
        if lengths is None:
            raise ValueError("lengths: the cable lengths are needed with a Robot")
    else:
        raise ValueError(f"robot: expected a cdpr_dgp.Robot or a cdpr_dgp.Config, got {type(robot).__name__}")
    set_by = {}
    if lengths is not None:
        if batch:
            rows = [_lengths(t, f"lengths[{k}]") for k, t in enumerate(_plain(lengths))]
            if not rows:
                raise ValueError("lengths: expected at least one triple of cable lengths")
            data["cables"] = {"batch": {"lengths": rows}}
        else:
            data["cables"] = {"lengths": _lengths(_plain(lengths), "lengths")}
        set_by["cables"] = "lengths"
    for arg, value in kwargs.items():
        if value is not None:
            _set(data, _KEYS[arg], _plain(value))
            set_by[_KEYS[arg]] = arg
    for key, value in (options or {}).items():
        if not isinstance(key, str) or not key:
            raise ValueError(f"options: keys are config key paths such as 'solver.shaving', got {key!r}")
        _set(data, key, _plain(value))
        set_by[key] = f"options[{key!r}]"
    return data, name, set_by


def _run(data, name, set_by, workers):
    try:
        text = json.dumps(data, allow_nan=False)
    except ValueError:
        raise ValueError("a number is not finite (inf or nan): every number of a config must be finite") from None
    try:
        return Result(_core.solve(text, name, workers))
    except ValueError as e:
        message = str(e)
        # The message starts with the key path; name the argument that set it.
        for key in sorted(set_by, key=len, reverse=True):
            if message.startswith(key) and message[len(key):len(key) + 1] in (":", ".", "["):
                raise ValueError(f"{set_by[key]}: {message}") from None
        if message.startswith("robot.") or message.startswith("robot:"):
            raise ValueError(f"robot: {message}") from None
        raise


def solve(robot: Union[Robot, Config], lengths: Optional[Sequence[float]] = None, *,
          formulation: Optional[str] = None, epsilon: Optional[float] = None, tension_max: Optional[float] = None,
          domain: Optional[Mapping[str, Sequence[float]]] = None, slack_cables: Optional[bool] = None,
          max_time: Optional[float] = None, options: Optional[Mapping[str, Any]] = None) -> Result:
    """Every equilibrium of `robot` (a Robot) with cable lengths `lengths` ([rho1, rho2, rho3], m),
    or of a Config (load_config; `lengths` then replaces its cables). Returns a Result.

    None means the command line's default for each argument (docs/user-guide.md,
    "Configuration"): formulation "R1", "R2" or "R3" (solver.formulation); epsilon, the width
    in m below which a box is a solution (solver.epsilon); tension_max, a cap on every tension in
    N (search.tension_max; default none: tensions in [0, inf)); domain, bounds of the unknowns,
    {"x1": [lo, hi], ..., "tau3": [lo, hi]} in the base frame (search.domain); max_time, seconds
    after which the search stops, with status "incomplete" (solver.max_time); options, any other
    config key by its path, {"solver.shaving": True}; slack_cables=True also finds the
    equilibria with one cable slack (search.slack_cables: the taut and slack1..3 columns). A batch config (cables.batch) is solved as the
    command line does, one instance after the other.

    Raises ValueError for bad input, naming the argument and the config key; Ctrl-C
    (KeyboardInterrupt) stops the search at its next chunk of bisections when solve is called
    from Python's main thread (Python runs signal handlers there only).
    """
    data, name, set_by = _config(robot, lengths, False, dict(formulation=formulation, epsilon=epsilon,
                                 tension_max=tension_max, domain=domain, max_time=max_time,
                                 slack_cables=slack_cables), options)
    return _run(data, name, set_by, 1)


def solve_batch(robot: Union[Robot, Config], lengths: Optional[Sequence[Sequence[float]]] = None, *,
                workers: Optional[int] = None, formulation: Optional[str] = None, epsilon: Optional[float] = None,
                tension_max: Optional[float] = None, domain: Optional[Mapping[str, Sequence[float]]] = None,
                slack_cables: Optional[bool] = None, max_time: Optional[float] = None,
                options: Optional[Mapping[str, Any]] = None) -> Result:
    """Every equilibrium for each triple of `lengths` (an N x 3 array, m), on `workers` threads
    (default: os.cpu_count()) with the GIL released, each taking the next instance. Returns one
    Result whose `solutions` table has an instance column (0-based, in the order of `lengths`)
    and rho1, rho2, rho3 in front, whose `instances` gives each instance's status and counts, and
    whose files are those of a cables.batch run of the command line. Each instance's solutions
    are exactly those of solve() on it alone, whatever `workers`.

    The other arguments are solve()'s. max_time counts from the call for all instances together;
    with workers > 1, solver.max_boxes (options) counts per instance.
    """
    if workers is None:
        workers = os.cpu_count() or 1
    try:
        count = None if isinstance(workers, bool) else operator.index(workers)
    except TypeError:
        count = None
    if count is None or count < 1:
        raise ValueError(f"workers: expected a whole number >= 1, got {workers!r}")
    workers = count
    if lengths is None and isinstance(robot, Config) and "batch" not in robot.data.get("cables", {}):
        raise ValueError("lengths: solve_batch needs the lengths, or a Config with cables.batch (use solve for one instance)")
    data, name, set_by = _config(robot, lengths, True, dict(formulation=formulation, epsilon=epsilon,
                                 tension_max=tension_max, domain=domain, max_time=max_time,
                                 slack_cables=slack_cables), options)
    return _run(data, name, set_by, workers)
