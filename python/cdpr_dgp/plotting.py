"""plot_poses(result), plot_map(result), plot_path(result): the drawings of scripts/plot_poses,
scripts/plot_map and scripts/plot_path as matplotlib figures."""
from __future__ import annotations

from typing import Any, List, Optional, Tuple

from . import map_plot, path_plot, poses_plot


def plot_poses(result: Any, instance: int = 0, columns: int = 3, title: str = "solutions") -> List[Any]:
    """One matplotlib figure per solution of `result` (a Result), then an overview figure with
    all of them: a list of figures (close them with matplotlib.pyplot.close). For a batch result
    it draws the solutions of `instance`. Needs matplotlib."""
    robot = result.summary["config"]["robot"]
    rows = result.solutions
    if "instance" in rows.dtype.names:
        rows = rows[rows["instance"] == instance]
    solutions = []
    for r in rows:
        solutions.append({
            "id": int(r["id"]),
            "b": [[float(r[f"{c}{i}"]) for c in "xyz"] for i in (1, 2, 3)],
            "tau": [float(r[f"tau{i}"]) for i in (1, 2, 3)],
            "taut": str(r["taut"]),
            "stability": str(r["stability"]) or "n/a",
            "eig1": float(r["eig1"]),
            "g": [float(r[n]) for n in ("gx", "gy", "gz")],
        })
    return poses_plot.figures(robot, solutions, title, columns)


def plot_map(result: Any, x: Optional[str] = None, y: Optional[str] = None, slices: int = 6) -> List[Tuple[str, Any]]:
    """The workspace maps of a batch result (scripts/plot_map): a list of (name, figure) with
    names "solutions", "stable" and, with slack cables, "taut". x, y: "rho1", "rho2" or "rho3"
    (by default the two with the most distinct values); at most `slices` panels. Needs matplotlib."""
    if "instances.csv" not in result.files:
        raise ValueError("plot_map needs a batch result (cables.batch or solve_batch)")
    slack = bool(result.summary["config"].get("search", {}).get("slack_cables", False))
    instances = map_plot.instances_from_csv(result.files["instances.csv"].decode("utf-8"),
                                            result.files["solutions.csv"].decode("utf-8"), slack)
    return map_plot.figures(instances, "", x, y, slices, slack)


def plot_path(result: Any, y: str = "gz") -> Any:
    """The branches of a path result (cables.batch.path; scripts/plot_path): one matplotlib
    figure, `y` (a numeric column of solutions.csv, default gz) against the distance along the
    path, proved links as lines. Needs matplotlib."""
    if "branches.csv" not in result.files:
        raise ValueError("plot_path needs a path result (cables.batch.path or path_csv)")
    text = {n: result.files[n].decode("utf-8") for n in ("instances.csv", "solutions.csv", "branches.csv")}
    return path_plot.figure(path_plot.path_from_csv(text["instances.csv"], text["solutions.csv"], text["branches.csv"]), y)
