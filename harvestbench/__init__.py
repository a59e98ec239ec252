"""harvestbench: plan and compare collision-free motions of fruit-harvesting manipulators.

Pipeline: robot model -> scene -> collision checker -> planners -> trajectory -> pipeline (a plan and
the steps after it) -> harvest task -> benchmark -> report. The library never prints; it logs to
the 'harvestbench' logger.

The public API is what this module exports (`__all__`), plus the `harvestbench.harvest` (fruit
poses, IK, the pick cycle, greenhouse rows) and `harvestbench.benchmark` (specs, runs, reports)
subpackages.
"""

import logging
import time as _time
from pathlib import Path

#: when this package was first imported (`time.monotonic()`): the start of a `harvestbench` command
_IMPORTED_AT = _time.monotonic()

from ._numba_cache import ensure_numba_cache, guard_corrupt_caches

ensure_numba_cache(Path(__file__).parent)  # before any compiled kernel is defined
guard_corrupt_caches()

from .collision import CollisionChecker, Contact, MotionResolution  # noqa: E402
from ._context import ContextError, PathCheck, PlanningContext
from ._errors import HarvestBenchError, InputError, RobotModelError, ScenarioError
from ._geometry import Box, Capsule, Cylinder, Mesh, Sphere, pose
from .planners import (BasePlanner, Planner, PlannerOptionError, PlanResult, PlanStatus, SimplifiedPath,
                       SolveOutcome, available_planners, make_planner, register_planner, simplify_path,
                       unregister_planner)
from ._robot import LinkGeometry, Robot, load_robot
from ._scenario import Scenario, load_scenario
from ._scene import OBSTACLE_KINDS, AttachedObject, Obstacle, Scene
from .trajectory import Trajectory, TrajectoryError, TrajectoryStatus, time_parametrize
from .pipeline import Problem, Simplify, Smooth, Solution, Step, StepRecord, TimeParametrize, solve


def view(target, **kwargs):
    """Show a scenario, a benchmark trial or a harvest row in the browser (`harvestbench.viewer.view`:
    returns the running `Viewer`, or the file written with `export=` / `gif=`)."""
    from .viewer import view as _view

    return _view(target, **kwargs)


logging.getLogger(__name__).addHandler(logging.NullHandler())

__version__ = "0.1.0"

__all__ = [
    "AttachedObject", "available_planners", "BasePlanner", "Box", "Capsule", "CollisionChecker", "Contact",
    "ContextError", "Cylinder", "HarvestBenchError", "InputError", "LinkGeometry", "load_robot",
    "load_scenario", "make_planner", "Mesh", "MotionResolution", "Obstacle", "OBSTACLE_KINDS", "PathCheck",
    "Planner", "PlannerOptionError", "PlanningContext", "PlanResult", "PlanStatus", "pose", "Problem",
    "register_planner", "Robot", "RobotModelError", "Scenario", "ScenarioError", "Scene", "SimplifiedPath",
    "Simplify", "simplify_path", "Smooth", "Solution", "solve", "SolveOutcome", "Sphere", "Step",
    "StepRecord", "time_parametrize", "TimeParametrize", "Trajectory", "TrajectoryError",
    "TrajectoryStatus", "unregister_planner", "view", "__version__"
]
