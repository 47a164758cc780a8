"""Config: a YAML config file of the command line, read and validated."""
from __future__ import annotations

import copy
import json
import os
from typing import Any, Dict, Optional, Union

from . import _core
from .robot import Robot


class Config:
    """A config file as read (load_config): `data` holds its keys (the YAML as nested dicts and
    lists, numbers typed), `path` the file. solve(config) solves it as `cdpr-dgp solve` does;
    the keyword arguments of solve override its keys."""

    def __init__(self, data: Dict[str, Any], path: Optional[str] = None) -> None:
        self.data = data
        self.path = path

    @property
    def name(self) -> str:
        return os.path.splitext(os.path.basename(self.path))[0] if self.path else "python"

    @property
    def robot(self) -> Robot:
        return Robot.from_config(self.data["robot"])

    @property
    def lengths(self):
        """The cable lengths: one triple (cables.lengths) or a list of them (cables.batch.lengths;
        None for a batch grid)."""
        cables = self.data["cables"]
        return cables["lengths"] if "lengths" in cables else cables["batch"].get("lengths")

    def copy(self) -> "Config":
        return Config(copy.deepcopy(self.data), self.path)

    def __repr__(self):
        return f"Config({self.path!r})" if self.path else f"Config({json.dumps(self.data)})"


def load_config(path: Union[str, "os.PathLike[str]"]) -> Config:
    """Reads and validates a config file. Raises ValueError with the command line's message
    (`FILE:LINE: KEY: what is wrong`)."""
    return Config(json.loads(_core.read_config(os.fspath(path))), os.fspath(path))
