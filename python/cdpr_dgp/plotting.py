"""plot_poses(result): the drawings of scripts/plot_poses as matplotlib figures."""
from __future__ import annotations

from typing import Any, List

from . import poses_plot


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
