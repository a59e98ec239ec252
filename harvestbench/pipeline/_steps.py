"""The solve pipeline: plan, then an ordered list of steps, each `Solution -> Solution`.

As MoveIt's planning response adapters and OMPL's separate PathSimplifier: planning is one call, and
what is done to its path afterwards is a list the caller composes. A step is any callable with a
`name` that takes a `Solution` and returns it with one `StepRecord` more (`Solution.then`): its time
counts into the solution's computation, and a step that hands on a path changes what the steps after
it (and the motion) follow. A user's smoother is one more step; nothing else changes.

    solution = solve(Problem(context, start, goal, time_limit_s=5.0, seed=1), "rrt_connect",
                     [Simplify(0.5), TimeParametrize()])
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar, Protocol, runtime_checkable

import numpy as np

from .._errors import InputError
from .._limits import MAX_TIME_LIMIT_S, require
from .._warm import warm_up
from ..planners import Planner, make_planner, simplify_path
from ..planners._result import distinct_waypoints
from ..trajectory import time_parametrize
from ._problem import Problem
from ._solution import SIMPLIFY, SMOOTH, TRAJECTORY, Solution, StepRecord


@runtime_checkable
class Step(Protocol):
    """One step after planning: `name`, and a call `Solution -> Solution` (adding its `StepRecord`)."""

    name: str

    def __call__(self, solution: Solution) -> Solution: ...


@dataclass(frozen=True)
class Simplify:
    """Shortcut the path with `simplify_path` (time_limit_s: its budget [s]; method: 'shortcut', 'full'
    or 'native'), seeded by the problem's seed; the result is re-validated (a path that fails it is
    not taken). Recorded as simplification (the rows' `simplify_*` columns)."""

    time_limit_s: float = 1.0
    method: str = "shortcut"
    name: ClassVar[str] = SIMPLIFY

    def __post_init__(self) -> None:
        require(f"{type(self).__name__}: time_limit_s", self.time_limit_s, high=MAX_TIME_LIMIT_S, positive=True,
                unit="s")

    def __call__(self, solution: Solution) -> Solution:
        return self._shortcut(solution, solution.path)

    def _shortcut(self, solution: Solution, path: np.ndarray) -> Solution:
        p = solution.problem
        result = simplify_path(p.context, path, time_limit_s=self.time_limit_s, seed=p.seed, method=self.method)
        return solution.then(StepRecord(self.name, result.time_s, result.path, result))


@dataclass(frozen=True)
class Smooth(Simplify):
    """The same shortcutter as `Simplify`, as the trajectory stage's smoothing: recorded as part of the
    trajectory's computation (the rows' `trajectory_compute_time_s`, `trajectory_path`), not as
    simplification. Both in one list shortcut the path twice, as asked. Repeated waypoints are dropped
    first; a path of fewer than 3 waypoints has nothing to shortcut and is handed on as it is."""

    name: ClassVar[str] = SMOOTH

    def __call__(self, solution: Solution) -> Solution:
        path = distinct_waypoints(np.asarray(solution.path, dtype=float))
        if len(path) < 3:
            return solution.then(StepRecord(self.name, 0.0, path, None))
        return self._shortcut(solution, path)


@dataclass(frozen=True)
class TimeParametrize:
    """Make the path an executable trajectory (`time_parametrize`, its arguments here; None: the
    context's `speed_scale`): checked for limits and collisions, the path itself unchanged."""

    velocity_scale: float | None = None
    acceleration_scale: float | None = None
    sample_dt: float = 0.01
    densify_step: float = 0.05
    method: str = "auto"
    name: ClassVar[str] = TRAJECTORY

    def __call__(self, solution: Solution) -> Solution:
        trajectory = time_parametrize(solution.problem.context, solution.path, velocity_scale=self.velocity_scale,
                                      acceleration_scale=self.acceleration_scale, sample_dt=self.sample_dt,
                                      densify_step=self.densify_step, method=self.method)
        return solution.then(StepRecord(self.name, trajectory.compute_time_s, None, trajectory))


def post_planning_steps(simplify_s: float = 0.0, smooth: bool = False, trajectory: bool = True,
                        smooth_method: str = "shortcut") -> list[Step]:
    """The steps a benchmark trial or a harvest leg runs: simplification (`simplify_s` > 0: its budget
    [s]), smoothing (1 s budget, `smooth_method`: `simplify_path`'s method), then the trajectory; in
    this order."""
    steps: list[Step] = []
    if simplify_s > 0:
        steps.append(Simplify(simplify_s))
    if smooth and trajectory:
        steps.append(Smooth(method=smooth_method))
    if trajectory:
        steps.append(TimeParametrize())
    return steps


def solve(problem: Problem, planner: str | Planner, steps: Sequence[Step] = (), *,
          options: dict | None = None) -> Solution:
    """Plan `problem` with `planner` (a registry name, made with `options`, or a planner made for the
    problem's context), then run `steps` in order on a solved plan. Planning outcomes (timeout, an
    invalid start, ...) are statuses of `solution.plan`; the steps then do not run."""
    if isinstance(planner, str):
        planner = make_planner(planner, problem.context, **(options or {}))
    elif options:
        raise InputError("solve: options go with a planner name; a planner object has its own")
    elif getattr(planner, "context", problem.context) is not problem.context:
        raise InputError("solve: the planner was made for another context than the problem's; make it with "
                         "make_planner(name, problem.context) or pass its name")
    warm_up()  # the process's one-time costs (imports, compiled kernels): before any clock, once
    context = problem.context
    context.validation  # built before the clocks, as `plan` itself does
    checks0 = context.planning.check_time_s  # a reused context has counted earlier checks
    cpu0 = time.process_time()  # every thread of this process: a portfolio's threads count
    result = planner.plan(problem.start, problem.goal, time_limit_s=problem.time_limit_s, seed=problem.seed)
    solution = Solution(problem, result, time.process_time() - cpu0, context.planning.check_time_s - checks0)
    if result.success:
        for step in steps:
            solution = step(solution)
    return solution
