"""Robot: the geometry and load of a 3-3 robot, as the config's `robot` section."""
from __future__ import annotations

import math
from typing import Any, Dict, List, Sequence


def _point(value: Any, what: str) -> List[float]:
    try:
        p = [float(v) for v in value]
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected a point [x, y, z] of 3 numbers, got {value!r}") from None
    if len(p) != 3:
        raise ValueError(f"{what}: expected a point [x, y, z] of 3 numbers, got {len(p)} numbers")
    if not all(math.isfinite(v) for v in p):
        raise ValueError(f"{what}: expected finite numbers, got {p}")
    return p


def _points(value: Any, what: str) -> List[List[float]]:
    try:
        items = list(value)
    except TypeError:
        raise ValueError(f"{what}: expected 3 points [[x, y, z], [x, y, z], [x, y, z]], got {value!r}") from None
    if len(items) != 3:
        raise ValueError(f"{what}: expected 3 points [[x, y, z], [x, y, z], [x, y, z]], got {len(items)}")
    return [_point(p, f"{what}[{i}]") for i, p in enumerate(items)]


class Robot:
    """A 3-3 cable robot (docs/user-guide.md, "Configuration", section robot).

    base: the cable exit points A1..A3 in the base frame (m); platform: the attachment points
    B1'..B3' in the platform frame (m); center_of_mass: G' in the platform frame (m); load: the
    force applied at G in the base frame (N), gravity included. Any sequence of numbers works
    (lists, numpy arrays); the shapes are checked here, the geometry (distinct points, a
    non-zero load) when solving, with the command line's messages.
    """

    def __init__(self, base: Sequence[Sequence[float]], platform: Sequence[Sequence[float]],
                 center_of_mass: Sequence[float], load: Sequence[float]) -> None:
        self.base = _points(base, "base")
        self.platform = _points(platform, "platform")
        self.center_of_mass = _point(center_of_mass, "center_of_mass")
        self.load = _point(load, "load")

    def as_config(self) -> Dict[str, Any]:
        """The config's robot section (a dict of lists)."""
        return {"base": self.base, "platform": self.platform, "center_of_mass": self.center_of_mass,
                "load": self.load}

    @classmethod
    def from_config(cls, robot: Dict[str, Any]) -> "Robot":
        return cls(robot["base"], robot["platform"], robot["center_of_mass"], robot["load"])

    def __repr__(self):
        return (f"Robot(base={self.base}, platform={self.platform}, center_of_mass={self.center_of_mass}, "
                f"load={self.load})")
