"""An equilibrium check that shares nothing with the solver (Python 3 standard library only).

problems(robot, point, tolerance) lists what is wrong with `point` (x1 y1 z1 x2 y2 z2 x3 y3 z3
tau1 tau2 tau3, in the config's frame) as an equilibrium of `robot` (a dict with base, platform,
center_of_mass, load: lists of numbers as in a config; lengths: the cable lengths). It rebuilds
the platform's rotation from the three points and checks, in the input frame: the cable lengths,
the distances of the platform points, the tensions >= 0, and the balance of the cable forces
(tau_i / rho_i)(A_i - b_i) and the load at G, forces and moments about A1; every test relative
to the robot's own scale. With `slack` (0, 1, 2: a cable of a two-taut equilibrium,
search.slack_cables) that cable's tension must be 0 and its distance at most its length.
"""
import math


def sub(a, b): return [x - y for x, y in zip(a, b)]
def add(a, b): return [x + y for x, y in zip(a, b)]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def scale(s, a): return [s * x for x in a]
def norm(a): return math.sqrt(dot(a, a))


def frame(p):
    """An orthonormal frame (3 vectors) built from three points."""
    u = sub(p[1], p[0])
    e1 = scale(1 / norm(u), u)
    w = cross(u, sub(p[2], p[0]))
    e3 = scale(1 / norm(w), w)
    return [e1, cross(e3, e1), e3]


def center_of_mass(robot, b):
    """G for the platform points b: b1 + R (G' - B1'), R taking the platform's triad to b's."""
    bp = robot["platform"]
    fp, fb = frame(bp), frame(b)
    local = [dot(sub(robot["center_of_mass"], bp[0]), e) for e in fp]
    return add(b[0], add(add(scale(local[0], fb[0]), scale(local[1], fb[1])), scale(local[2], fb[2])))


def problems(robot, point, tolerance=1e-9, slack=None):
    a, bp, rho, load = robot["base"], robot["platform"], robot["lengths"], robot["load"]
    b = [list(point[3 * i:3 * i + 3]) for i in range(3)]
    tau = point[9:12]
    out = []
    for i in range(3):
        if i == slack:
            if tau[i] != 0:
                out.append(f"cable {i + 1} is slack but its tension is {tau[i]!r}")
            if norm(sub(b[i], a[i])) > rho[i] * (1 + tolerance):
                out.append(f"cable {i + 1} is slack but its distance {norm(sub(b[i], a[i]))!r} exceeds its length {rho[i]!r}")
        elif abs(norm(sub(b[i], a[i])) - rho[i]) > tolerance * rho[i]:
            out.append(f"cable {i + 1} has length {norm(sub(b[i], a[i]))!r}, not {rho[i]!r}")
        for j in range(i + 1, 3):
            want = norm(sub(bp[j], bp[i]))
            if abs(norm(sub(b[j], b[i])) - want) > tolerance * want:
                out.append(f"platform points {i + 1}, {j + 1} are {norm(sub(b[j], b[i]))!r} apart, not {want!r}")
        if tau[i] < -tolerance * norm(load):
            out.append(f"tau{i + 1} = {tau[i]!r} < 0")
    g = center_of_mass(robot, b)
    force, moment = list(load), cross(sub(g, a[0]), load)
    for i in range(3):
        f = scale(tau[i] / rho[i], sub(a[i], b[i]))
        force = add(force, f)
        moment = add(moment, cross(sub(b[i], a[0]), f))
    size = max([norm(sub(a[i], a[0])) for i in range(3)] + list(rho))
    if norm(force) > tolerance * norm(load) or norm(moment) > tolerance * norm(load) * size:
        out.append(f"not balanced: force {force}, moment {moment}")
    return out
