"""Workspace maps of a batch run with matplotlib, shared by scripts/plot_map and cdpr_dgp.plot_map:
heat maps of the number of equilibria (all, and stable) over two of the three cable lengths, one
panel per value of the third, and with slack cables the number per set of taut cables.

An instance is a dict with rho (three lengths), status ("complete" or not), solutions, stable
(counts) and, with slack cables, taut (the instance's count per taut set: {"123": n, "23": n,
"13": n, "12": n}). An instance whose search did not complete
is drawn as "not decided", never as a count: its count is only a lower bound.

map_data() needs nothing but the standard library; figures() needs matplotlib and numpy.
"""
import csv
import io
import math

NAMES = ("rho1", "rho2", "rho3")


def read_csv_rows(text, name, required):
    """The rows of a CSV file's text as dicts; ValueError naming the file when a column of
    `required` is missing (shared with path_plot)."""
    reader = csv.DictReader(io.StringIO(text))
    missing = [c for c in required if c not in (reader.fieldnames or [])]
    if missing:
        raise ValueError(f"{name}: missing columns {missing}")
    return list(reader)


def instances_from_csv(instances_text, solutions_text, slack):
    """The instances of a batch run from the texts of its instances.csv and solutions.csv (the
    stable count from the latter's stability column). ValueError on a missing column or value."""
    taut_columns = [f"taut{s}" for s in ("123", "23", "13", "12")] if slack else []
    instances = {}
    for row in read_csv_rows(instances_text, "instances.csv", ["instance", "rho1", "rho2", "rho3", "status", "solutions"] + taut_columns):
        inst = {"rho": [float(row[n]) for n in NAMES], "status": row["status"], "solutions": int(row["solutions"]),
                "stable": 0}
        if slack:
            inst["taut"] = {c[4:]: int(row[c]) for c in taut_columns}
        instances[int(row["instance"])] = inst
    for row in read_csv_rows(solutions_text, "solutions.csv", ["instance", "stability"]):
        k = int(row["instance"])
        if k not in instances:
            raise ValueError(f"solutions.csv: instance {k} is not in instances.csv")
        instances[k]["stable"] += row["stability"] == "stable"
    if not instances:
        raise ValueError("instances.csv: no instances")
    return [instances[k] for k in sorted(instances)]


def _key(value):
    """Lengths equal to 12 significant digits are one grid value (a grid's linspace rounding)."""
    return float(f"{value:.12g}")


def map_data(instances, x=None, y=None, slices=6):
    """The grid behind the maps: a dict with x, y, z (axis names), xs, ys (the sorted distinct
    values), zs (the slices drawn), all_zs (every distinct value of z), grid (True when every
    (x, y, z) combination is one instance), and cells[z][(i, j)] = the instance at xs[i], ys[j].
    x and y default to the two lengths with the most distinct values; slices caps the panels
    (evenly spaced, first and last kept)."""
    if not instances:
        raise ValueError("no instances")
    values = {n: sorted({_key(inst["rho"][k]) for inst in instances}) for k, n in enumerate(NAMES)}
    for name in (x, y):
        if name is not None and name not in NAMES:
            raise ValueError(f"unknown axis {name!r} (one of {', '.join(NAMES)})")
    if x is not None and x == y:
        raise ValueError(f"the two axes must differ (both {x})")
    order = sorted(NAMES, key=lambda n: (-len(values[n]), NAMES.index(n)))
    if x is None:
        x = next(n for n in order if n != y)
    if y is None:
        y = next(n for n in order if n != x)
    z = next(n for n in NAMES if n not in (x, y))
    if slices < 1:
        raise ValueError("slices must be at least 1")
    all_zs = values[z]
    if len(all_zs) <= slices:
        zs = list(all_zs)
    else:
        picks = sorted({round(k * (len(all_zs) - 1) / (slices - 1)) for k in range(slices)}) if slices > 1 else [0]
        zs = [all_zs[k] for k in picks]
    xi = {v: i for i, v in enumerate(values[x])}
    yi = {v: j for j, v in enumerate(values[y])}
    ix, iy, iz = NAMES.index(x), NAMES.index(y), NAMES.index(z)
    cells = {v: {} for v in all_zs}
    repeated = False
    for inst in instances:
        cell = (xi[_key(inst["rho"][ix])], yi[_key(inst["rho"][iy])])
        slice_cells = cells[_key(inst["rho"][iz])]
        repeated = repeated or cell in slice_cells
        slice_cells[cell] = inst
    grid = not repeated and len(instances) == len(values[x]) * len(values[y]) * len(all_zs)
    return {"x": x, "y": y, "z": z, "xs": values[x], "ys": values[y], "zs": zs, "all_zs": all_zs,
            "grid": grid, "cells": {v: cells[v] for v in zs}}


def _edges(values):
    """Cell edges around sorted values: midpoints, the outer ones mirrored (0.1 m wide for one value)."""
    if len(values) == 1:
        return [values[0] - 0.05, values[0] + 0.05]
    mids = [(a + b) / 2 for a, b in zip(values, values[1:])]
    return [2 * values[0] - mids[0]] + mids + [2 * values[-1] - mids[-1]]


def figures(instances, title="", x=None, y=None, slices=6, slack=False):
    """[(name, figure)]: ("solutions", ...), ("stable", ...) and, with slack, ("taut", ...): the
    count of equilibria per set of taut cables, one column per set, one row per slice."""
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    data = map_data(instances, x, y, slices)
    xs, ys, zs = data["xs"], data["ys"], data["zs"]
    undecided_colour, none_colour = "0.35", "0.93"
    label = {"rho1": "ρ1 (m)", "rho2": "ρ2 (m)", "rho3": "ρ3 (m)"}
    z_name = label[data["z"]][:2]
    shown = f"{len(zs)} of {len(data['all_zs'])} values of {z_name}" if len(zs) < len(data["all_zs"]) else ""
    legend = [Patch(facecolor=none_colour, edgecolor="0.6", label="no equilibrium"),
              Patch(facecolor=undecided_colour, label="not decided (search incomplete)")]

    def colours(top):
        cmap = ListedColormap(plt.get_cmap("viridis", top)(np.linspace(0, 1, top)))
        cmap = cmap.with_extremes(under=none_colour, bad=undecided_colour)
        return cmap, BoundaryNorm([k + 0.5 for k in range(0, top + 1)], top)

    def sheet(name, heading, panels, columns, top):
        """panels: [(panel title, slice value, instance -> count)]; a shared colour bar 1..top."""
        rows = math.ceil(len(panels) / columns)
        width, height = max(7.5, 3.9 * columns + 1.8), 3.3 * rows + 1.5
        fig, axes = plt.subplots(rows, columns, figsize=(width, height), squeeze=False)
        fig.subplots_adjust(left=0.9 / width, right=1 - 1.5 / width, bottom=1.1 / height, top=1 - 0.75 / height,
                            hspace=0.55, wspace=0.35)
        cmap, norm = colours(top)
        for k, (panel_title, zv, value) in enumerate(panels):
            ax = axes[k // columns][k % columns]
            grid = np.full((len(ys), len(xs)), np.nan)
            missing = np.ones((len(ys), len(xs)), dtype=bool)
            for (i, j), inst in data["cells"][zv].items():
                missing[j, i] = False
                if inst["status"] == "complete":
                    grid[j, i] = value(inst)
            ax.pcolormesh(_edges(xs), _edges(ys), np.ma.masked_invalid(grid), cmap=cmap, norm=norm,
                          edgecolors="white" if len(xs) * len(ys) <= 400 else "face", linewidth=0.3)
            if missing.any():  # a batch that is not a grid: no instance at these cells
                ax.pcolormesh(_edges(xs), _edges(ys), np.ma.masked_where(~missing, missing.astype(float)),
                              cmap=ListedColormap(["white"]), vmin=0, vmax=1)
            ax.set_title(panel_title, fontsize=10)
            ax.set_xlabel(label[data["x"]])
            ax.set_ylabel(label[data["y"]])
        for k in range(len(panels), rows * columns):
            axes[k // columns][k % columns].axis("off")
        cax = fig.add_axes([1 - 1.15 / width, 1.1 / height, 0.22 / width, 1 - 1.85 / height])
        bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax)
        bar.set_label(heading)
        step = max(1, math.ceil(top / 12))
        bar.set_ticks(list(range(1, top + 1, step)))
        fig.legend(handles=legend, loc="lower center", ncol=2, fontsize=9, frameon=False)
        fig.suptitle(" · ".join(t for t in (title, heading, shown) if t), fontsize=11)
        return name, fig

    def top(counts):
        return max([1] + [c for inst in instances if inst["status"] == "complete" for c in counts(inst)])

    columns = min(3, len(zs))
    out = []
    for name, field, heading in (("solutions", "solutions", "equilibria"), ("stable", "stable", "stable equilibria")):
        panels = [(f"{z_name} = {zv:g} m", zv, lambda inst, f=field: inst[f]) for zv in zs]
        out.append(sheet(name, heading, panels, columns, top(lambda inst, f=field: [inst[f]])))
    if slack:
        sets = ("123", "23", "13", "12")
        panels = [(f"taut {s} · {z_name} = {zv:g} m", zv, lambda inst, s=s: inst["taut"][s]) for zv in zs for s in sets]
        out.append(sheet("taut", "equilibria with these cables taut", panels, 4,
                         top(lambda inst: [inst["taut"][s] for s in sets])))
    return out
