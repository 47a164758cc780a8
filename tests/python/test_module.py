"""The Python module cdpr_dgp: the same answers as the command line, batches, threads, bad input,
interruption. Run by tests/python/run_pytest.py (ctest "python: module"), which puts the
module built in build/python first on sys.path; CDPR_BINARY names the binary for the tests that
compare with it (skipped without it: the module needs no binary)."""
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # two_taut_multistart

import cdpr_dgp

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIGS = os.path.join(ROOT, "configs")
BINARY = os.environ.get("CDPR_BINARY")
needs_binary = pytest.mark.skipif(not BINARY or not os.path.exists(BINARY), reason="CDPR_BINARY not set")

EXAMPLE1 = cdpr_dgp.load_config(os.path.join(CONFIGS, "example1.yaml"))
ROBOT1 = EXAMPLE1.robot


def binary_files(config_path, *extra, status=0):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "run")
        r = subprocess.run([BINARY, "solve", config_path, "--out", out, "--quiet", *extra],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == status, r.stderr
        return {n: open(os.path.join(out, n), "rb").read() for n in os.listdir(out)}


def test_example1_and_example2_have_the_papers_equilibria():
    r1 = cdpr_dgp.solve(EXAMPLE1)
    assert r1.status == "complete" and r1.complete
    assert r1.counts["certified"] == 6 and r1.counts["uncertain"] == 0 and r1.counts["verified"] == 6
    assert len(r1.solutions) == 6 and set(r1.solutions["status"]) == {"certified"}
    assert (r1.solutions["tau1"] > 0).all() and (r1.solutions["tau3"] <= 2).all()
    r2 = cdpr_dgp.solve(cdpr_dgp.load_config(os.path.join(CONFIGS, "example2.yaml")))
    assert r2.counts["certified"] == 5 and len(r2.solutions) == 5
    assert r1.summary["formulation"]["used"] == "R1"


def test_a_robot_and_keyword_arguments_give_the_config_files_answer():
    from_config = cdpr_dgp.solve(EXAMPLE1)
    from_robot = cdpr_dgp.solve(cdpr_dgp.Robot(ROBOT1.base, ROBOT1.platform, ROBOT1.center_of_mass, ROBOT1.load),
                                np.array([7.5, 10.0, 9.5]), formulation="R1", epsilon=1e-3, tension_max=2.0,
                                options={"solver.shaving": False, "solver.bisector": "largest_first"})
    assert from_robot.files["solutions.csv"] == from_config.files["solutions.csv"]
    # The default (no cap): the same six, found with tensions in [0, inf).
    uncapped = cdpr_dgp.solve(ROBOT1, [7.5, 10.0, 9.5])
    assert np.array_equal(uncapped.solutions["status"], from_config.solutions["status"])
    assert np.allclose(uncapped.solutions["tau1"], from_config.solutions["tau1"], rtol=1e-9)


@needs_binary
@pytest.mark.parametrize("config", ["example1.yaml", "example2.yaml", "example1_batch.yaml"])
def test_the_files_equal_the_binarys_bit_for_bit(config):
    path = os.path.join(CONFIGS, config)
    mine = cdpr_dgp.solve(cdpr_dgp.load_config(path)).files
    theirs = binary_files(path)
    for name in ("solutions.csv", "instances.csv", "pending.csv"):
        assert mine.get(name) == theirs.get(name), name
    assert set(mine) == set(theirs)


@needs_binary
def test_a_stopped_run_equals_the_binarys_too():
    path = os.path.join(CONFIGS, "example1.yaml")
    mine = cdpr_dgp.solve(cdpr_dgp.load_config(path), options={"solver.max_boxes": 3000})
    theirs = binary_files(path, "--set", "solver.max_boxes=3000", status=3)  # 3: stopped by a limit
    assert mine.status == "incomplete" and len(mine.pending) > 0
    assert mine.files["pending.csv"] == theirs["pending.csv"]
    assert mine.files["solutions.csv"] == theirs["solutions.csv"]


LENGTHS = [[7.5, 10.0, 9.5], [7.3, 10.1, 9.4], [7.7, 9.9, 9.6], [7.5, 10.2, 9.3]]


def test_a_batch_gives_each_instance_its_solutions_alone():
    batch = cdpr_dgp.solve_batch(ROBOT1, LENGTHS, workers=np.int64(2), tension_max=2.0)
    assert batch.status == "complete" and len(batch.instances) == len(LENGTHS)
    assert list(batch.solutions.dtype.names[:5]) == ["instance", "rho1", "rho2", "rho3", "id"]
    for k, lengths in enumerate(LENGTHS):
        alone = cdpr_dgp.solve(ROBOT1, lengths, tension_max=2.0).solutions
        mine = batch.solutions[batch.solutions["instance"] == k]
        assert len(mine) == len(alone) == batch.instances[k]["solutions"]
        for name in alone.dtype.names:
            nan = alone.dtype[name].kind == "f"  # eig4 is nan with three taut cables
            assert np.array_equal(mine[name], alone[name], equal_nan=nan), (k, name)
        assert np.all(mine["rho1"] == lengths[0])


def test_max_boxes_counts_per_instance_on_several_threads():
    # A budget above every instance's own boxes: each search and its report complete.
    alone = [cdpr_dgp.solve(ROBOT1, l, tension_max=2.0) for l in LENGTHS]
    budget = max(r.stats["boxes"] for r in alone) + 10
    r = cdpr_dgp.solve_batch(ROBOT1, LENGTHS, workers=2, tension_max=2.0, options={"solver.max_boxes": budget})
    assert r.status == "complete", r.summary.get("pending")
    assert len(r.solutions) == sum(len(a.solutions) for a in alone)


@needs_binary
def test_slack_cables_as_the_binary():
    path = os.path.join(CONFIGS, "example2.yaml")
    mine = cdpr_dgp.solve(cdpr_dgp.load_config(path), slack_cables=True)
    theirs = binary_files(path, "--slack-cables")
    assert mine.files["solutions.csv"] == theirs["solutions.csv"]
    assert mine.files["families.csv"] == theirs["families.csv"]
    assert set(mine.solutions["taut"]) == {"123", "23", "13", "12"}
    assert list(mine.families["kind"]) == ["inverted"] * 3 and list(mine.families["cable"]) == [1, 2, 3]
    assert mine.counts["taut"]["123"] == 5


def test_two_taut_equilibria_include_those_of_a_multistart_newton():
    import two_taut_multistart
    config = cdpr_dgp.load_config(os.path.join(CONFIGS, "example2.yaml"))
    r = cdpr_dgp.solve(config, slack_cables=True)
    robot = dict(config.data["robot"], lengths=config.lengths)
    rng = np.random.default_rng(2)
    for slack, taut in enumerate(("23", "13", "12")):
        mine = r.solutions[r.solutions["taut"] == taut]
        assert len(mine) == r.counts["taut"][taut] and (mine["status"] == "certified").all()
        roots = two_taut_multistart.count(robot, slack, 600, rng)
        assert roots, f"the multistart found no equilibrium with cable {slack + 1} slack"
        for root in roots:
            d = np.abs(np.column_stack([mine[n] for n in ("x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3")]) - root[:9])
            assert (d.max(axis=1) < 1e-6).any(), (taut, root)


def lowest_potential_change(robot, b, taut, rng, directions=150, eps=1e-3):
    """min over small rigid motions that keep the taut cables' lengths of (U(x) - U(0)) / |x|^2,
    U = -load . G: negative when some motion lowers the load's potential (unstable), positive at a
    strict local minimum. Written apart from the solver (numpy; Newton projection onto the
    lengths)."""
    A, P, G = (np.array(robot[k], float) for k in ("base", "platform", "center_of_mass"))
    load, rho = np.array(robot["load"], float), np.array(robot["lengths"], float)
    cp, cb = P.mean(0), b.mean(0)
    u, _, vt = np.linalg.svd((P - cp).T @ (b - cb))
    R0 = vt.T @ np.diag([1, 1, np.sign(np.linalg.det(vt.T @ u.T))]) @ u.T

    def rotation(w):
        t = np.linalg.norm(w)
        if t == 0:
            return np.eye(3)
        k = w / t
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K

    def moved(x):
        R = rotation(x[3:]) @ R0
        return [b[0] + x[:3] + R @ (p - P[0]) for p in P], b[0] + x[:3] + R @ (G - P[0])

    def lengths(x):
        pts, _ = moved(x)
        return np.array([np.linalg.norm(pts[i] - A[i]) - rho[i] for i in taut])

    def potential(x):
        return -load @ moved(x)[1]

    worst = np.inf
    for _ in range(directions):
        d = rng.normal(size=6)
        x = eps * d / np.linalg.norm(d)
        for _ in range(20):
            c = lengths(x)
            J = np.array([(lengths(x + 1e-8 * e) - c) / 1e-8 for e in np.eye(6)]).T
            x = x - np.linalg.pinv(J) @ c
        worst = min(worst, (potential(x) - potential(np.zeros(6))) / (x @ x))
    return worst


def test_two_taut_stability_agrees_with_the_potential_energy():
    config = cdpr_dgp.load_config(os.path.join(CONFIGS, "example2.yaml"))
    r = cdpr_dgp.solve(config, slack_cables=True)
    robot = dict(config.data["robot"], lengths=config.lengths)
    rng = np.random.default_rng(3)
    checked = 0
    for s in r.solutions:
        if s["stability"] == "undecided":
            continue
        b = np.array([[s[f"{c}{i}"] for c in "xyz"] for i in (1, 2, 3)])
        taut = [int(c) - 1 for c in s["taut"]]
        change = lowest_potential_change(robot, b, taut, rng)
        assert (change > 0) == (s["stability"] == "stable"), (s["id"], s["taut"], s["stability"], change)
        checked += 1
    # The five taut ones and half or more of the twelve two-taut ones: a boundary solution
    # reported where a taut cable's tension is 0 is undecided, and which boundary points are
    # reported depends on the search's heuristics (of the 17 solutions, 11 checked with
    # hc4_ratio 0.3 and fixpoint_ratio 0.7, 15 with 0.1 and 0.5).
    assert checked >= 10


def test_threads_give_the_serial_answer():
    serial = cdpr_dgp.solve_batch(ROBOT1, LENGTHS, workers=1, tension_max=2.0)
    threaded = cdpr_dgp.solve_batch(ROBOT1, LENGTHS, workers=3, tension_max=2.0)
    assert serial.files["solutions.csv"] == threaded.files["solutions.csv"]
    assert serial.files["instances.csv"] == threaded.files["instances.csv"]


@pytest.mark.parametrize("call, message", [
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, 9.5], epsilon=-1), "epsilon: solver.epsilon: must be > 0"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, -9.5]), "lengths: cables.lengths[2]: must be > 0"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10]), "lengths: expected 3 cable lengths"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, 9.5], formulation="R4"), "formulation: solver.formulation: unknown formulation 'R4' (did you mean R1?)"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, 9.5], tension_max=float("inf")), "not finite"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, 9.5], domain={"x9": [0, 1]}), "domain: search.domain"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, 9.5], options={"solver.shavng": True}), "options['solver.shavng']: solver.shavng"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, 9.5], slack_cables="yes"), "slack_cables: search.slack_cables"),
    (lambda: cdpr_dgp.solve(ROBOT1), "lengths: the cable lengths are needed"),
    (lambda: cdpr_dgp.solve("robot.yaml", [1, 2, 3]), "robot: expected a cdpr_dgp.Robot"),
    (lambda: cdpr_dgp.solve_batch(ROBOT1, LENGTHS, workers=0), "workers: expected a whole number >= 1"),
    (lambda: cdpr_dgp.solve_batch(ROBOT1, []), "lengths: expected at least one triple"),
    (lambda: cdpr_dgp.solve_batch(EXAMPLE1), "solve_batch needs the lengths"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, True, 9.5]), "lengths: expected 3 numbers"),
    (lambda: cdpr_dgp.solve(ROBOT1, [7.5, 10, -3]), "cables.lengths[2]: must be > 0, got '-3'"),
    (lambda: cdpr_dgp.solve(cdpr_dgp.Robot([[0, 0, 0], [1, 0, 0], [2, 0, 0]], ROBOT1.platform,
                                           ROBOT1.center_of_mass, ROBOT1.load), [7.5, 10, 9.5]), "robot: robot.base"),
    (lambda: cdpr_dgp.Robot([[0, 0, 0], [1, 0, 0]], ROBOT1.platform, ROBOT1.center_of_mass, ROBOT1.load), "base: expected 3 points"),
    (lambda: cdpr_dgp.Robot(ROBOT1.base, ROBOT1.platform, [0, 0], ROBOT1.load), "center_of_mass: expected a point"),
    (lambda: cdpr_dgp.Robot(ROBOT1.base, ROBOT1.platform, ROBOT1.center_of_mass, [0, 0, float("nan")]), "load: expected finite"),
    (lambda: cdpr_dgp.load_config(os.path.join(CONFIGS, "missing.yaml")), "missing.yaml: cannot read the config file: no such file"),
])
def test_bad_input_raises_value_error_naming_the_argument(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert message in str(e.value)


def test_a_bad_config_file_is_named_with_its_line(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(open(os.path.join(CONFIGS, "example1.yaml")).read().replace("epsilon: 1.0e-3", "epsilon: -3"))
    with pytest.raises(ValueError, match=r"bad.yaml:\d+: solver.epsilon: must be > 0"):
        cdpr_dgp.load_config(p)


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.parametrize("workers", [1, 2])
def test_ctrl_c_stops_every_thread_and_raises_keyboard_interrupt(workers):
    many = [[7.5 + 0.01 * k, 10.0, 9.5] for k in range(200)]  # about 100 s of work
    start = time.monotonic()
    timer = interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        cdpr_dgp.solve_batch(ROBOT1, many, workers=workers, tension_max=2.0)
    timer.join()
    assert time.monotonic() - start < 10
    assert threading.active_count() == 1  # no thread left behind
    assert cdpr_dgp.solve(EXAMPLE1).counts["certified"] == 6  # and the module still works


def test_max_time_stops_with_status_incomplete():
    many = [[7.5 + 0.01 * k, 10.0, 9.5] for k in range(200)]
    r = cdpr_dgp.solve_batch(ROBOT1, many, workers=2, tension_max=2.0, max_time=0.5)
    assert r.status == "incomplete" and r.pending is not None and len(r.pending) > 0
    assert any(i["status"] == "incomplete" for i in r.instances)


def test_save_writes_the_output_folder(tmp_path):
    r = cdpr_dgp.solve(EXAMPLE1)
    out = r.save(tmp_path / "run")
    assert sorted(os.listdir(out)) == ["solutions.csv", "summary.json"]
    assert open(os.path.join(out, "solutions.csv"), "rb").read() == r.files["solutions.csv"]
    r.save(out)  # an earlier run's folder is replaced
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="not the output of a run"):
        r.save(tmp_path / "mine")


def test_the_callers_floating_point_state_neither_matters_nor_changes():
    # A host may leave the rounding mode upward (threads inherit it): the solve sets its own in
    # every thread and gives it back to the caller unchanged.
    import ctypes
    libm = ctypes.CDLL("libm.so.6")
    FE_UPWARD = 0x800  # x86-64
    plain = cdpr_dgp.solve_batch(ROBOT1, LENGTHS[:2], workers=2, tension_max=2.0)
    assert libm.fesetround(FE_UPWARD) == 0
    try:
        upward = cdpr_dgp.solve_batch(ROBOT1, LENGTHS[:2], workers=2, tension_max=2.0)
        assert libm.fegetround() == FE_UPWARD
    finally:
        libm.fesetround(0)
    assert upward.files["solutions.csv"] == plain.files["solutions.csv"]


def test_the_user_guides_python_example_runs(tmp_path, monkeypatch):
    import matplotlib
    matplotlib.use("Agg")
    text = open(os.path.join(ROOT, "docs", "user-guide.md"), encoding="utf-8").read()
    section = text[text.index("## From Python"):]
    blocks = section.split("```python\n")[1:]
    assert blocks, "no python block in the user guide's From Python section"
    os.symlink(CONFIGS, tmp_path / "configs")
    monkeypatch.chdir(tmp_path)
    for block in blocks:
        scope = {}
        exec(compile(block[:block.index("```")], "user-guide.md", "exec"), scope)
    assert scope["result"].counts["certified"] == 6
    assert (tmp_path / "results" / "mine" / "summary.json").exists()
    import matplotlib.pyplot as plt
    plt.close("all")


def test_the_module_links_no_mpi():
    core = cdpr_dgp._core.__file__
    libs = subprocess.run(["ldd", core], capture_output=True, text=True).stdout
    assert "libmpi" not in libs and "boost_mpi" not in libs, libs


def test_plot_poses_returns_one_figure_per_solution_and_an_overview():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    r = cdpr_dgp.solve(EXAMPLE1)
    figures = cdpr_dgp.plot_poses(r)
    assert len(figures) == 7 and all(isinstance(f, matplotlib.figure.Figure) for f in figures)
    for f in figures:
        plt.close(f)
    batch = cdpr_dgp.solve_batch(ROBOT1, LENGTHS[:2], tension_max=2.0)
    assert len(cdpr_dgp.plot_poses(batch, instance=1)) == batch.instances[1]["solutions"] + 1
    plt.close("all")
