"""Drawings of equilibrium poses with matplotlib, shared by scripts/plot_poses and
cdpr_dgp.plot_poses: each pose shows the base triangle A1A2A3, the cables AiBi (width growing with
the tension), the platform triangle B1B2B3, the centre of mass G and the load arrow, in the
config's base frame (m); stable poses green, unstable red, undecided orange. When the load points
along +z (as in the paper's examples) the z axis is drawn downwards.

A robot is a dict with base, platform, center_of_mass, load (the config's robot section); a
solution a dict with id, b (three points), tau (three tensions), stability, eig1 (or None), g
(G's position, or None: fitted from b) and taut (the taut cables, "123" when left out): a slack
cable is drawn dashed and grey.
"""
import math

COLOURS = {"stable": "tab:green", "unstable": "tab:red", "undecided": "tab:orange"}


def center_of_mass(robot, b):
    import numpy as np
    P = np.array(robot["platform"]) - robot["platform"][0]
    M = np.array(b) - b[0]
    u, _, vt = np.linalg.svd(M.T @ P)
    d = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt))])
    R = u @ d @ vt
    return list(np.array(b[0]) + R @ (np.array(robot["center_of_mass"]) - robot["platform"][0]))


# --- drawing ----------------------------------------------------------------------------------

def scene_limits(robot, solutions, arrow):
    pts = [p for p in robot["base"]]
    for s in solutions:
        pts += s["b"] + [s["g"], [g + arrow * l for g, l in zip(s["g"], unit(robot["load"]))]]
    lo = [min(p[k] for p in pts) for k in range(3)]
    hi = [max(p[k] for p in pts) for k in range(3)]
    half = max(h - l for l, h in zip(lo, hi)) / 2 * 1.05
    mid = [(l + h) / 2 for l, h in zip(lo, hi)]
    return [(m - half, m + half) for m in mid]


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def scene_size(robot, solutions):
    pts = robot["base"] + [p for s in solutions for p in s["b"]]
    return max(max(p[k] for p in pts) - min(p[k] for p in pts) for k in range(3))


def draw(ax, robot, s, limits, arrow, small):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    colour = COLOURS.get(s["stability"], "tab:gray")
    A, B, G = robot["base"], s["b"], s["g"]
    ax.add_collection3d(Poly3DCollection([A], facecolors="lightgray", edgecolors="dimgray", alpha=0.5, linewidths=1))
    ax.add_collection3d(Poly3DCollection([B], facecolors=colour, edgecolors="black", alpha=0.45, linewidths=1.2))
    tmax = max(s["tau"]) or 1.0
    for i in range(3):
        if str(i + 1) not in s.get("taut", "123"):
            ax.plot(*zip(A[i], B[i]), color="gray", linestyle="--", linewidth=1.0)
        else:
            ax.plot(*zip(A[i], B[i]), color="tab:blue", linewidth=0.8 + 2.2 * s["tau"][i] / tmax)
        if not small:
            ax.text(*A[i], f" A{i + 1}", fontsize=8, color="dimgray")
            ax.text(*B[i], f" B{i + 1}", fontsize=8)
            mid = [(a + b) / 2 for a, b in zip(A[i], B[i])]
            ax.text(*mid, f" τ{i + 1}={s['tau'][i]:.3f}", fontsize=7, color="tab:blue")
    ax.scatter(*[[c] for c in G], color="black", s=18 if small else 30, depthshade=False)
    d = unit(robot["load"])
    ax.quiver(*G, *[arrow * c for c in d], color="black", linewidth=1.5, arrow_length_ratio=0.25)
    if not small:
        ax.text(*G, "  G", fontsize=8)
    for k, (lo, hi) in enumerate(limits):
        (ax.set_xlim, ax.set_ylim, ax.set_zlim)[k](lo, hi)
    if robot["load"][2] > 0:  # the load along +z: draw it pointing down
        ax.invert_zaxis()
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (m)", fontsize=7 if small else 9)
    ax.set_ylabel("y (m)", fontsize=7 if small else 9)
    ax.set_zlabel("z (m)", fontsize=7 if small else 9)
    ax.tick_params(labelsize=6 if small else 8)
    eig = f", eig1 = {s['eig1']:.3g} N/m" if s["eig1"] is not None else ""
    taut = f", taut {s['taut']}" if s.get("taut", "123") != "123" else ""
    ax.set_title(f"solution {s['id']}: {s['stability'].upper() if s['stability'] == 'stable' else s['stability']}{eig}{taut}",
                 color=colour, fontsize=9 if small else 11, fontweight="bold" if s["stability"] == "stable" else "normal")


def figures(robot, solutions, title, columns=3):
    """One figure per solution, then the overview sheet (all of them): a list of figures."""
    import matplotlib.pyplot as plt
    for s in solutions:
        if s["g"] is None:
            s["g"] = center_of_mass(robot, s["b"])
    arrow = 0.15 * scene_size(robot, solutions) if solutions else 1.0
    limits = scene_limits(robot, solutions, arrow)
    out = []
    for s in solutions:
        fig = plt.figure(figsize=(6.4, 6.0))
        draw(fig.add_subplot(projection="3d"), robot, s, limits, arrow, small=False)
        out.append(fig)
    n = max(len(solutions), 1)
    cols = min(columns, n)
    rows = math.ceil(n / cols)
    fig = plt.figure(figsize=(4.2 * cols, 4.0 * rows + 0.5))
    for k, s in enumerate(solutions):
        draw(fig.add_subplot(rows, cols, k + 1, projection="3d"), robot, s, limits, arrow, small=True)
    stable = sum(s["stability"] == "stable" for s in solutions)
    fig.suptitle(f"{title}: {len(solutions)} equilibria, {stable} stable (green)", fontsize=13)
    fig.tight_layout()
    out.append(fig)
    return out
