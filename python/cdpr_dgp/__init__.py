"""cdpr_dgp: every equilibrium of an under-constrained 3-3 cable-driven parallel robot, from Python.

The same solver as the cdpr-dgp command line (its C++ core is compiled into this module; no MPI,
no binary), with the same defaults and the same answers::

    import cdpr_dgp
    robot = cdpr_dgp.Robot(base=[[0, 0, 0], [10, 0, 0], [0, 12, 0]],
                           platform=[[0, 0, 0], [1.4142135623730951, 0, 0], [0.7071067811865476, 0.7071067811865476, 1]],
                           center_of_mass=[0.7071067811865476, 0.7071067811865476, 0], load=[0, 0, 1])
    result = cdpr_dgp.solve(robot, [7.5, 10.0, 9.5])
    result.solutions["tau1"], result.status, result.counts

See the user guide (docs/user-guide.md, "From Python") for the whole interface.
"""
from .robot import Robot
from .config import Config, load_config
from .result import Result
from .solving import solve, solve_batch
from .plotting import plot_map, plot_path, plot_poses

__all__ = ["Robot", "Config", "load_config", "Result", "solve", "solve_batch", "plot_poses", "plot_map", "plot_path"]
