"""Branches along a path batch (cables.batch.path) with matplotlib, shared by scripts/plot_path and
cdpr_dgp.plot_path: each equilibrium of each instance drawn against the distance along the path,
the proved links between consecutive instances (branches.csv) as lines, stable and unstable in two
colours (dotted where the proof does not show that the equilibrium stays in the searched set
along the segment), and the ends of branches marked: appears, vanishes (proved to leave the searched set
within the segment) and unmatched (no link proved: the branch may go on).

path_from_csv() needs nothing but the standard library; figure() needs matplotlib.
"""
import math

try:  # in the package
    from .map_plot import read_csv_rows
except ImportError:  # loaded by scripts/plot_path from its file, map_plot.py beside it
    from map_plot import read_csv_rows

STABILITY_COLOURS = {"stable": "tab:blue", "unstable": "tab:red"}
OTHER_COLOUR = "0.55"


def path_from_csv(instances_text, solutions_text, branches_text):
    """A dict with `s` (per instance, the distance along the path in length space, m), `complete`
    (per instance), `points` ({(instance, id): solutions.csv row}) and `rows` (branches.csv).
    ValueError on a missing column or a row that names no solution."""
    instances = read_csv_rows(instances_text, "instances.csv", ["instance", "rho1", "rho2", "rho3", "status"])
    if len(instances) < 2:
        raise ValueError("instances.csv: a path has at least 2 instances")
    s, complete, last = [], [], None
    for row in instances:
        rho = [float(row[f"rho{i}"]) for i in (1, 2, 3)]
        s.append(0.0 if last is None else s[-1] + math.dist(rho, last))
        complete.append(row["status"] == "complete")
        last = rho
    points = {(int(r["instance"]), int(r["id"])): r for r in read_csv_rows(solutions_text, "solutions.csv", ["instance", "id"])}
    branch_rows = read_csv_rows(branches_text, "branches.csv", ["instance", "id", "branch", "previous", "next", "stability", "change"])
    ids = {(int(r["instance"]), int(r["id"])) for r in branch_rows}
    for r in branch_rows:
        k = int(r["instance"])
        if (k, int(r["id"])) not in points:
            raise ValueError(f"branches.csv: instance {k} has no solution {r['id']} in solutions.csv")
        if r["next"].isdigit() and (k + 1, int(r["next"])) not in ids:
            raise ValueError(f"branches.csv: instance {k} solution {r['id']} links to a solution {r['next']} that is not there")
    return {"s": s, "complete": complete, "points": points, "rows": branch_rows}


def figure(path, y="gz", title=""):
    """The figure: `y` is a numeric column of solutions.csv (default gz, the height of G)."""
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    points, s = path["points"], path["s"]
    if points and y not in next(iter(points.values())):
        raise ValueError(f"solutions.csv has no column {y}")

    def value(k, i):
        return float(points[(k, i)][y])

    fig, ax = plt.subplots(figsize=(9, 5.2))
    fig.subplots_adjust(left=0.1, right=0.97, top=0.9, bottom=0.2)
    for k, done in enumerate(path["complete"]):
        if not done:  # its solutions are only those found before the stop
            ax.axvspan(s[k] - 0.02 * (s[-1] or 1), s[k] + 0.02 * (s[-1] or 1), color="0.88", zorder=0)
    for r in path["rows"]:
        k, i = int(r["instance"]), int(r["id"])
        colour = STABILITY_COLOURS.get(r["stability"], OTHER_COLOUR)
        if r["next"].isdigit():
            j = int(r["next"])
            same = r["change"] != "stability"
            style = ":" if r.get("stays") == "0" else "-" if same else "--"
            ax.plot([s[k], s[k + 1]], [value(k, i), value(k + 1, j)], color=colour if same else OTHER_COLOUR,
                    linestyle=style, linewidth=1.6, zorder=2)
        ax.plot(s[k], value(k, i), "o", color=colour, markersize=3.5, zorder=3)
        for side, word, marker in (("previous", "appears", "^"), ("next", "vanishes", "v")):
            if r[side] == word:
                ax.plot(s[k], value(k, i), marker, markerfacecolor="none", markeredgecolor="black", markersize=9, zorder=4)
        if "unmatched" in (r["previous"], r["next"]):
            ax.plot(s[k], value(k, i), "x", color="black", markersize=7, zorder=4)
    ax.set_xlabel("distance along the path in cable lengths (m)")
    ax.set_ylabel(y)
    legend = [Line2D([], [], color=STABILITY_COLOURS["stable"], label="stable"),
              Line2D([], [], color=STABILITY_COLOURS["unstable"], label="unstable"),
              Line2D([], [], color=OTHER_COLOUR, linestyle="--", label="stability changes"),
              Line2D([], [], color="black", linestyle=":", label="may leave the searched set"),
              Line2D([], [], marker="^", linestyle="none", markerfacecolor="none", markeredgecolor="black", label="appears"),
              Line2D([], [], marker="v", linestyle="none", markerfacecolor="none", markeredgecolor="black", label="vanishes"),
              Line2D([], [], marker="x", linestyle="none", color="black", label="unmatched (no link proved)")]
    fig.legend(handles=legend, loc="lower center", ncol=4, fontsize=8, frameon=False)
    ax.set_title(" · ".join(t for t in (title, "proved branches along the path") if t), fontsize=11)
    return fig
