"""The planner protocol and the shared `plan` wrapper every built-in planner uses.

`BasePlanner.plan` validates start and goal with the shared checker, runs the planner's `_solve`,
measures time and checker counters, and re-validates any path at a finer resolution, so that every
planner's numbers mean the same thing.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from ..collision import CollisionChecker
from .._robot import Robot
from ._result import PlanResult, PlanStatus

log = logging.getLogger(__name__)

#: Re-validation divides the checker's motion resolution by this factor.
REVALIDATION_FACTOR = 4.0


def revalidation_checker(checker: CollisionChecker) -> CollisionChecker:
    """The checker that re-validates paths: exact geometry (no padding) at `REVALIDATION_FACTOR` x
    the planning resolution."""
    return checker.variant(resolution=checker.resolution.finer(REVALIDATION_FACTOR), padding_m=0.0)


@runtime_checkable
class Planner(Protocol):
    """What every planner offers: `plan(start, goal, time_limit_s, seed) -> PlanResult`."""

    name: str
    robot: Robot
    checker: CollisionChecker
    options: Any

    def plan(self, start: np.ndarray, goal: np.ndarray, time_limit_s: float = 10.0,
             seed: int = 0) -> PlanResult: ...


@dataclass
class SolveOutcome:
    """What a planner's `_solve` hands back to `BasePlanner.plan`."""

    status: PlanStatus
    path: np.ndarray | None = None
    iterations: int = 0
    message: str = ""
    details: dict[str, Any] = field(default_factory=dict)


class BasePlanner:
    """Shared machinery; subclasses set `name`, `Options` and implement `_solve`."""

    name: ClassVar[str] = "base"
    Options: ClassVar[type] = type(None)

    def __init__(self, robot: Robot, checker: CollisionChecker, options: Any = None):
        if checker.robot is not robot and checker.robot.source != robot.source:
            raise ValueError(f"planner '{self.name}': the checker was built for robot '{checker.robot.name}', "
                             f"not '{robot.name}'")
        self.robot = robot
        self.checker = checker
        self.options = options if options is not None else self.Options()
        self._fine_checker: CollisionChecker | None = None

    # ----------------------------------------------------------------- the shared wrapper
    def _as_configuration(self, q: np.ndarray, what: str) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.robot.dof,) or not np.all(np.isfinite(q)):
            raise ValueError(f"planner '{self.name}': {what} must be {self.robot.dof} finite joint values, "
                             f"got shape {q.shape}")
        return q

    def plan(self, start: np.ndarray, goal: np.ndarray, time_limit_s: float = 10.0,
             seed: int = 0) -> PlanResult:
        """Plan a collision-free path from `start` to `goal` (each (dof,), rad / m).

        time_limit_s : wall-time budget in seconds. seed : the random seed (deterministic planners
        record it and ignore it). Planning outcomes are statuses in the result, never exceptions.
        """
        start, goal = self._as_configuration(start, "start"), self._as_configuration(goal, "goal")
        if not time_limit_s > 0:
            raise ValueError(f"planner '{self.name}': time_limit_s must be positive, got {time_limit_s}")
        checker = self.checker
        states_before = checker.states_checked
        t0 = time.perf_counter()
        if not checker.is_valid(start):
            outcome = SolveOutcome(PlanStatus.INVALID_START, message=f"start is invalid: {checker.explain(start)}")
        elif not checker.is_valid(goal):
            outcome = SolveOutcome(PlanStatus.INVALID_GOAL, message=f"goal is invalid: {checker.explain(goal)}")
        else:
            try:
                outcome = self._solve(start, goal, t0 + time_limit_s, seed)
            except Exception as exc:  # a planner failure is an outcome, recorded with its reason
                log.exception("planner %s failed", self.name)
                outcome = SolveOutcome(PlanStatus.ERROR, message=f"{type(exc).__name__}: {exc}")
        planning_time = time.perf_counter() - t0
        states = checker.states_checked - states_before
        path = np.empty((0, self.robot.dof)) if outcome.path is None else np.asarray(outcome.path, dtype=float)
        status, message, revalidated = outcome.status, outcome.message, None
        details = dict(outcome.details)
        if len(path):
            revalidated, problem, details["revalidation_time_s"] = self._revalidate(path, start, goal)
            if status is PlanStatus.SOLVED and not revalidated:
                status = PlanStatus.INVALID_PATH
                message = f"{message}; but the path failed the fine re-validation: {problem}"
                log.warning("planner %s returned a path that fails re-validation: %s", self.name, problem)
        result = PlanResult(status=status, path=path, planning_time_s=planning_time, states_checked=states,
                            iterations=outcome.iterations, message=message, planner=self.name, seed=seed,
                            revalidated=revalidated, details=details)
        log.debug("%s", result)
        return result

    def _revalidate(self, path: np.ndarray, start: np.ndarray, goal: np.ndarray) -> tuple[bool, str, float]:
        """(passed, problem, seconds): ends at start and goal, every segment valid at a finer resolution."""
        t0 = time.perf_counter()
        if self._fine_checker is None:
            self._fine_checker = revalidation_checker(self.checker)
        problem = ""
        if not np.allclose(path[0], start, atol=1e-9):
            problem = "the path does not begin at the start"
        elif not np.allclose(path[-1], goal, atol=1e-9):
            problem = "the path does not end at the goal"
        else:
            fine = self._fine_checker
            for k, (a, b) in enumerate(zip(path[:-1], path[1:])):
                if not fine.is_motion_valid(a, b):
                    ok, t = fine.last_valid_on_motion(a, b)
                    q = a + min(1.0, t + 1.0 / fine.motion_steps(a, b)) * (b - a)
                    problem = f"segment {k} collides ({fine.explain(q)})"
                    break
        return not problem, problem, time.perf_counter() - t0

    def _solve(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        """Plan between a valid start and goal before `deadline` (a `time.perf_counter()` value)."""
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.robot.name}, {self.options})"
