"""Result: what a solve reports, made of the files the command line writes into its output
folder (solutions.csv, summary.json, and for batches instances.csv; pending.csv when stopped)."""
from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from typing import Any, Dict, Mapping

import numpy as np

# Columns of the CSV files that are text or counts (int64); the rest are float64.
_TEXT_COLUMNS = {"status", "stability", "boundary", "taut", "kind", "previous", "next", "change"}
_INT_COLUMNS = {"id", "instance", "solutions", "certified", "uncertain", "boxes", "pending_boxes", "family", "cable", "full",
                "branch"}


def _table(text: str) -> np.ndarray:
    """A CSV file's text as a numpy structured array (one field per column, in file order)."""
    rows = list(csv.reader(io.StringIO(text)))
    header, rows = rows[0], rows[1:]
    dtype = []
    for k, name in enumerate(header):
        if name in _TEXT_COLUMNS:
            dtype.append((name, f"U{max([len(r[k]) for r in rows] + [1])}"))
        elif name in _INT_COLUMNS:
            dtype.append((name, "i8"))
        else:
            dtype.append((name, "f8"))
    out = np.zeros(len(rows), dtype=dtype)
    for k, (name, kind) in enumerate(dtype):
        column = [r[k] for r in rows]
        if kind == "f8":
            out[name] = [float(v) if v != "" else np.nan for v in column]
        elif kind == "i8":
            out[name] = [int(v) for v in column]
        else:
            out[name] = column
    return out


class Result:
    """The answer of solve() or solve_batch().

    solutions: a numpy structured array with the columns of solutions.csv (docs/user-guide.md,
        "Output"), one row per solution; batches add instance, rho1, rho2, rho3 in front.
    status: "complete", or "incomplete" when max_time (or solver.max_boxes) stopped it: then
        solutions may be missing and `pending` holds the boxes not searched.
    counts: {"certified", "uncertain", "boundary", "verified"} as in summary.json.
    stats: the search's counters (summary.json "stats").
    summary: the whole summary.json as a dict.
    instances: batches: one dict per instance (instances.csv's row, with its status), else None.
    families: with slack cables, the one-cable families (families.csv, one row per arc), else None.
    branches: paths (cables.batch.path): how each solution continues (branches.csv: instance,
        id, branch, previous, next, stability, change), else None.
    files: {name: bytes}, the output folder's files; save(dir) writes them.
    """

    def __init__(self, files: Mapping[str, bytes]) -> None:
        self.files = dict(files)
        self.summary = json.loads(self.files["summary.json"])
        self.solutions = _table(self.files["solutions.csv"].decode("utf-8"))
        self.pending = (_table(self.files["pending.csv"].decode("utf-8")) if "pending.csv" in self.files else None)
        self.families = (_table(self.files["families.csv"].decode("utf-8")) if "families.csv" in self.files else None)
        self.branches = (_table(self.files["branches.csv"].decode("utf-8")) if "branches.csv" in self.files else None)
        self.instances = None
        if "instances.csv" in self.files:
            t = _table(self.files["instances.csv"].decode("utf-8"))
            self.instances = [{n: t[n][k].item() for n in t.dtype.names} for k in range(len(t))]

    @property
    def status(self) -> str:
        return self.summary["status"]

    @property
    def complete(self) -> bool:
        return self.status == "complete"

    @property
    def counts(self) -> Dict[str, Any]:
        return self.summary["counts"]

    @property
    def stats(self) -> Dict[str, Any]:
        return self.summary["stats"]

    def dataframe(self):
        """The solutions as a pandas DataFrame (needs pandas)."""
        import pandas
        return pandas.DataFrame(self.solutions)

    def save(self, directory: "str | os.PathLike[str]") -> str:
        """Writes the output folder's files as `cdpr-dgp solve --out DIRECTORY` would: they
        replace an earlier run's (a folder holding a summary.json, or an empty one; any other
        existing folder is refused with ValueError), other files there are kept, summary.json is
        written last, each file whole (written aside, then renamed). Unlike the command line it
        takes no DIRECTORY.lock. Returns the folder."""
        directory = os.fspath(directory)
        if os.path.exists(directory):
            if not os.path.isdir(directory):
                raise ValueError(f"{directory}: exists and is not a folder")
            if os.listdir(directory) and not os.path.exists(os.path.join(directory, "summary.json")):
                raise ValueError(f"{directory}: exists, is not empty and holds no summary.json "
                                 "(not the output of a run): choose another folder")
        os.makedirs(directory, exist_ok=True)
        names = [n for n in self.files if n != "summary.json"] + ["summary.json"]  # summary.json last
        for stale in ("solutions.csv", "instances.csv", "pending.csv", "trace.csv", "summary.json"):
            if stale not in self.files and os.path.exists(os.path.join(directory, stale)):
                os.remove(os.path.join(directory, stale))
        umask = os.umask(0)
        os.umask(umask)
        for name in names:
            fd, tmp = tempfile.mkstemp(dir=directory, prefix=f".{name}.")
            try:
                with os.fdopen(fd, "wb") as f:
                    f.write(self.files[name])
                os.chmod(tmp, 0o666 & ~umask)
                os.replace(tmp, os.path.join(directory, name))
            except BaseException:
                if os.path.exists(tmp):
                    os.remove(tmp)
                raise
        return directory

    def __repr__(self):
        c = self.counts
        return (f"<cdpr_dgp.Result {self.status}: {c['certified']} certified, {c['uncertain']} uncertain, "
                f"{len(self.solutions)} rows>")
