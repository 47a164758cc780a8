"""The two-taut equilibria of a robot by multistart Newton, written apart from the solver (numpy
only): unknowns b1, b2, b3 and the two taut tensions; equations: the platform's three distances,
the taut cables' lengths, the balance of forces and of moments about the origin with the taut
cables only (G from the three points by Kabsch's rotation); kept when the tensions are >= 0 and
the slack cable is not longer than its length. It finds equilibria, it cannot prove it found them
all: tests/python/test_module.py checks that the solver has each of them, and

    python tests/python/two_taut_multistart.py 4000

prints the counts for the paper's examples (with 4000 starts per sub-problem: Example 1 none,
Example 2 4, 5, 3 with cable 1, 2, 3 slack: the solver's counts).
"""
import sys

import numpy as np


def kabsch_g(P, G, b):
    cp = P.mean(0); cb = b.mean(1)  # b: (N,3,3)
    H = np.einsum('ik,nil->nkl', P - cp, b - cb[:, None, :])
    U, S, Vt = np.linalg.svd(H)
    V = np.transpose(Vt, (0, 2, 1)); Ut = np.transpose(U, (0, 2, 1))
    d = np.sign(np.linalg.det(V @ Ut))
    D = np.tile(np.eye(3), (len(b), 1, 1)); D[:, 2, 2] = d
    R = V @ D @ Ut
    return cb + np.einsum('nkl,l->nk', R, G - cp)
def residuals(robot, slack, x):
    A = np.array(robot["base"], float); P = np.array(robot["platform"], float); G = np.array(robot["center_of_mass"], float)
    L = np.array(robot["load"], float); rho = np.array(robot["lengths"], float)
    b = x[:, :9].reshape(-1, 3, 3)
    f = []
    for (i, j) in ((1, 0), (2, 0), (2, 1)):
        f.append(((b[:, i] - b[:, j]) ** 2).sum(1) - ((P[i] - P[j]) ** 2).sum())
    taut = [i for i in range(3) if i != slack]
    force = np.tile(L, (len(x), 1)); g = kabsch_g(P, G, b); moment = np.cross(g, L)
    for t, i in enumerate(taut):
        f.append(np.linalg.norm(b[:, i] - A[i], axis=1) - rho[i])
        pull = x[:, 9 + t, None] * (A[i] - b[:, i]) / rho[i]
        force = force + pull; moment = moment + np.cross(b[:, i], pull)
    return np.column_stack(f + [force, moment])
def newton(robot, slack, x, its=80):
    for _ in range(its):
        f = residuals(robot, slack, x)
        J = np.empty((len(x), 11, 11))
        for k in range(11):
            h = x.copy(); step = 1e-7 * (1 + abs(x[:, k])); h[:, k] += step
            J[:, :, k] = (residuals(robot, slack, h) - f) / step[:, None]
        ok = np.isfinite(f).all(1) & np.isfinite(J).all((1, 2))
        dx = np.zeros_like(x)
        try:
            dx[ok] = np.linalg.solve(J[ok], -f[ok][..., None])[..., 0]
        except np.linalg.LinAlgError:
            for n in np.where(ok)[0]:
                try: dx[n] = np.linalg.solve(J[n], -f[n])
                except np.linalg.LinAlgError: dx[n] = np.nan
        x = x + np.clip(dx, -2, 2)
    f = residuals(robot, slack, x)
    conv = np.isfinite(f).all(1) & (np.abs(f).max(1) < 1e-10 * max(1, np.linalg.norm(robot["load"])))
    return x[conv]
def count(robot, slack, n, rng):
    """The distinct equilibria reached from n random starts: arrays of b1, b2, b3, the taut tensions."""
    A = np.array(robot["base"], float); rho = np.array(robot["lengths"], float)
    x = np.empty((n, 11))
    for i in range(3):
        d = rng.normal(size=(n, 3)); d /= np.linalg.norm(d, axis=1)[:, None]
        x[:, 3*i:3*i+3] = A[i] + d * rho[i] * rng.uniform(0.3, 1, size=(n, 1))
    x[:, 9:] = rng.uniform(0, 2, size=(n, 2)) * np.linalg.norm(robot["load"])
    roots = newton(robot, slack, x)
    keep = []
    for r in roots:
        if (r[9:] < -1e-12).any(): continue
        if np.linalg.norm(r[3*slack:3*slack+3] - A[slack]) > rho[slack] * (1 + 1e-12): continue
        if not any(np.abs(r[:9] - k[:9]).max() < 1e-6 for k in keep): keep.append(r)
    return keep
if __name__ == "__main__":
    rng = np.random.default_rng(1)
    for name, P, G in [("ex1", [[0,0,0],[1.4142135623730951,0,0],[0.7071067811865476,0.7071067811865476,1]], [0.7071067811865476,0.7071067811865476,0]),
                       ("ex2", [[0,0,0],[9.899494936611665,0,0],[4.949747468305833,4.949747468305833,7]], [4.949747468305833,4.949747468305833,0])]:
        robot = {"base": [[0,0,0],[10,0,0],[0,12,0]], "platform": P, "center_of_mass": G, "load": [0,0,1], "lengths": [7.5,10,9.5]}
        for slack in range(3):
            k = count(robot, slack, int(sys.argv[1]), rng)
            print(name, "slack", slack + 1, len(k), [np.round(r[9:], 4).tolist() for r in k])
