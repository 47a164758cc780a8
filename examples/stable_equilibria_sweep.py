#!/usr/bin/env python3
"""A notebook-sized study with cdpr_dgp: sweep the first cable length of the paper's Example 1
robot (a 1 kg platform: load 9.81 N) and plot how many equilibria it has, and how many are stable.

Usage: python examples/stable_equilibria_sweep.py [--out sweep.png] [--count 41]
(needs the cdpr_dgp module, numpy and matplotlib: pip install '.[plot]').
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import cdpr_dgp

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("--out", default="sweep.png", help="the picture to write (PNG)")
parser.add_argument("--count", type=int, default=41, help="how many values of rho1")
args = parser.parse_args()

s2 = 2 ** 0.5
robot = cdpr_dgp.Robot(base=[[0, 0, 0], [10, 0, 0], [0, 12, 0]],                 # A1..A3 (m)
                       platform=[[0, 0, 0], [s2, 0, 0], [s2 / 2, s2 / 2, 1]],     # B1'..B3' (m)
                       center_of_mass=[s2 / 2, s2 / 2, 0],                        # G' (m)
                       load=[0, 0, 9.81])                                         # N, at G
rho1 = np.linspace(6.5, 8.5, args.count)
lengths = np.column_stack([rho1, np.full_like(rho1, 10.0), np.full_like(rho1, 9.5)])

result = cdpr_dgp.solve_batch(robot, lengths)  # one thread per core; tensions in [0, inf)
assert result.complete, result.status

s = result.solutions
equilibria = np.array([np.sum(s["instance"] == k) for k in range(len(rho1))])
stable = np.array([np.sum((s["instance"] == k) & (s["stability"] == "stable")) for k in range(len(rho1))])
uncertain = result.counts["uncertain"]
print(f"{len(rho1)} instances, {len(s)} equilibria ({uncertain} uncertain), "
      f"{result.stats['boxes']} boxes, {result.summary['time']['total_s']:.1f} s")
for r, n, k in zip(rho1, equilibria, stable):
    print(f"  rho1 = {r:.3f} m: {n} equilibria, {k} stable")

fig, ax = plt.subplots(figsize=(7, 3.5))
ax.step(rho1, equilibria, where="mid", label="equilibria")
ax.step(rho1, stable, where="mid", label="stable", color="tab:green")
ax.set_xlabel("rho1 (m)  [rho2 = 10 m, rho3 = 9.5 m]")
ax.set_ylabel("count")
ax.set_title("Example 1's robot, load 9.81 N: equilibria along rho1")
ax.legend()
fig.tight_layout()
fig.savefig(args.out, dpi=110)
print(f"written to {args.out}")
