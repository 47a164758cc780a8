"""Workspace maps (cdpr_dgp.map_plot, shared with scripts/plot_map): the grid read from a batch's
files, the axes and slices chosen, and what each cell shows: a count, "no equilibrium" for 0, and
"not decided" (masked, never a count) for an instance whose search did not complete."""
import os

import numpy as np
import pytest

import cdpr_dgp
from cdpr_dgp import map_plot

CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")

INSTANCES_CSV = """instance,rho1,rho2,rho3,status,solutions,certified,uncertain,boxes,pending_boxes,taut123,taut23,taut13,taut12
0,7,10,9,complete,3,3,0,10,0,2,1,0,0
1,7,10,9.5,complete,0,0,0,10,0,0,0,0,0
2,7,10,10,incomplete,1,1,0,10,5,1,0,0,0
3,7.5,10,9,complete,2,2,0,10,0,0,0,1,1
4,7.5,10,9.5,complete,4,4,0,10,0,4,0,0,0
5,7.5,10,10,complete,1,1,0,10,0,0,0,0,1
"""
SOLUTIONS_CSV = "instance,rho1,rho2,rho3,id,stability\n" + "".join(
    f"{k},0,0,0,{i},{s}\n" for k, i, s in [(0, 1, "stable"), (0, 2, "unstable"), (0, 3, "stable"), (2, 1, "stable"),
                                           (3, 1, "unstable"), (3, 2, "undecided"), (4, 1, "stable"), (5, 1, "stable")])


def test_instances_from_csv_counts_stable_equilibria_and_taut_sets():
    inst = map_plot.instances_from_csv(INSTANCES_CSV, SOLUTIONS_CSV, slack=True)
    assert [i["stable"] for i in inst] == [2, 0, 1, 0, 1, 1]
    assert inst[3]["taut"] == {"123": 0, "23": 0, "13": 1, "12": 1}
    assert inst[2]["status"] == "incomplete" and inst[0]["rho"] == [7.0, 10.0, 9.0]
    assert "taut" not in map_plot.instances_from_csv(INSTANCES_CSV, SOLUTIONS_CSV, slack=False)[0]
    with pytest.raises(ValueError, match="missing columns"):
        map_plot.instances_from_csv("instance,rho1\n0,1\n", SOLUTIONS_CSV, slack=False)
    with pytest.raises(ValueError, match="instance 9"):
        map_plot.instances_from_csv(INSTANCES_CSV, SOLUTIONS_CSV + "9,0,0,0,1,stable\n", slack=False)


def test_map_data_picks_the_axes_with_most_values_and_caps_the_slices():
    inst = map_plot.instances_from_csv(INSTANCES_CSV, SOLUTIONS_CSV, slack=False)
    d = map_plot.map_data(inst)
    assert (d["x"], d["y"], d["z"]) == ("rho3", "rho1", "rho2")  # rho3: 3 values, rho1: 2, rho2: 1
    assert d["grid"] and d["xs"] == [9.0, 9.5, 10.0] and d["ys"] == [7.0, 7.5] and d["zs"] == [10.0]
    assert d["cells"][10.0][(2, 0)] is inst[2]
    d = map_plot.map_data(inst, x="rho1", y="rho2", slices=2)
    assert d["z"] == "rho3" and d["zs"] == [9.0, 10.0] and d["all_zs"] == [9.0, 9.5, 10.0]
    assert not map_plot.map_data(inst[:5])["grid"]  # one combination missing: not a grid
    with pytest.raises(ValueError):
        map_plot.map_data(inst, x="rho4")
    with pytest.raises(ValueError):
        map_plot.map_data(inst, x="rho1", y="rho1")


def panel_values(fig, k=0):
    """The values drawn in panel k (rows: y, columns: x), masked where not decided."""
    return fig.axes[k].collections[0].get_array().reshape(-1)


def test_each_cell_shows_its_count_zero_as_none_and_an_incomplete_instance_as_not_decided():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    inst = map_plot.instances_from_csv(INSTANCES_CSV, SOLUTIONS_CSV, slack=True)
    figs = dict(map_plot.figures(inst, "t", slack=True))
    assert sorted(figs) == ["solutions", "stable", "taut"]
    # x = rho3 (9, 9.5, 10), y = rho1 (7, 7.5): row-major over y, then x.
    v = panel_values(figs["solutions"])
    assert list(np.ma.getmaskarray(v)) == [False, False, True, False, False, False]
    assert list(v.filled(-1)) == [3, 0, -1, 2, 4, 1]
    assert list(panel_values(figs["stable"]).filled(-1)) == [2, 0, -1, 0, 1, 1]
    # the counts' colour scale puts 0 below its first bound: drawn in the "no equilibrium" colour
    mesh = figs["solutions"].axes[0].collections[0]
    assert mesh.norm(0.0) < 0 and mesh.norm(1.0) >= 0
    # the taut sheet: one panel per taut set (123, 23, 13, 12) for the one slice
    taut = figs["taut"]
    assert [a.get_title() for a in taut.axes[:4]] == [f"taut {s} · ρ2 = 10 m" for s in ("123", "23", "13", "12")]
    assert list(panel_values(taut, 3).filled(-1)) == [0, 0, -1, 1, 0, 1]
    for f in figs.values():
        plt.close(f)


def test_plot_map_of_a_batch_result_and_refusal_of_a_single_instance():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    robot = cdpr_dgp.load_config(os.path.join(CONFIGS, "example2.yaml")).robot
    batch = cdpr_dgp.solve_batch(robot, [[7.5, 10.0, 9.5], [7.5, 10.0, 9.6], [7.6, 10.0, 9.5], [7.6, 10.0, 9.6]],
                                 tension_max=2.0, workers=1)
    figs = dict(cdpr_dgp.plot_map(batch))
    assert sorted(figs) == ["solutions", "stable"]
    c = [i["solutions"] for i in batch.instances]
    # two values each of rho1 and rho3: x = rho1 (the first), y = rho3; rows over rho3
    assert list(panel_values(figs["solutions"]).filled(-1)) == [c[0], c[2], c[1], c[3]]
    plt.close("all")
    with pytest.raises(ValueError, match="batch"):
        cdpr_dgp.plot_map(cdpr_dgp.solve(robot, [7.5, 10.0, 9.5], tension_max=2.0))


def test_plot_path_of_a_path_result_and_refusal_of_a_grid(tmp_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open(os.path.join(CONFIGS, "example2_path.yaml"), encoding="utf-8") as f:
        text = f.read()
    head, rest = text.split("    path:", 1)
    config = tmp_path / "short.yaml"
    config.write_text(head + "    path: [[7.0, 10.0, 9.0], [7.1, 10.0, 9.0], [7.2, 10.0, 9.0]]\n" + rest[rest.index("search:"):])
    result = cdpr_dgp.solve(cdpr_dgp.load_config(str(config)))
    branches = result.branches
    assert branches is not None and len(branches) == len(result.solutions)
    assert result.summary["path"]["segments"] == 2
    linked = [r for r in branches if str(r["next"]).isdigit()]
    assert len(linked) == result.summary["path"]["links"] > 0
    fig = cdpr_dgp.plot_path(result)
    lines = [l for l in fig.axes[0].get_lines() if len(l.get_xdata()) == 2]  # one line per link
    assert len(lines) == len(linked)
    plt.close("all")
    with pytest.raises(ValueError, match="path"):
        cdpr_dgp.plot_path(cdpr_dgp.solve(cdpr_dgp.load_config(os.path.join(CONFIGS, "example2.yaml"))))
