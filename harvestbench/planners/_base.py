"""The planner protocol and the shared `plan` wrapper every built-in planner uses.

A planner is built for one `PlanningContext`. `BasePlanner.plan` validates start and goal with the
context's planning checker, runs the planner's `_solve`, measures time and checker counters, records
whether the seed took effect, and re-validates any path with the context's validation checker, so
that every planner's numbers mean the same thing.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from ..collision import CollisionChecker
from .._context import ContextError, PathCheck, PlanningContext, check_seed
from .._fields import short
from .._limits import MAX_TIME_LIMIT_S, require
from .._robot import Robot
from ._result import PlanResult, PlanStatus

log = logging.getLogger(__name__)


def _own_check_s(outcome: Any) -> float:
    """The time [s] of the fine re-validation a planner ran itself on the path it returns, when that path
    passed it (it is the kept path's re-validation, reported apart from planning); else 0."""
    check = getattr(outcome, "check", None)
    ok = isinstance(outcome, SolveOutcome) and outcome.status is PlanStatus.SOLVED and check is not None and check.valid
    return float(check.time_s) if ok else 0.0


@runtime_checkable
class Planner(Protocol):
    """What every planner offers: `plan(start, goal, time_limit_s, seed) -> PlanResult`."""

    name: str
    context: PlanningContext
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
    #: the fine re-validation of `path` (`PlanningContext.validate_path` with the start and goal) where
    #: it was done already, by the planner or the retry loop; `plan` then does not repeat it
    check: PathCheck | None = None


class BasePlanner:
    """Shared machinery; subclasses set `name`, `Options` and implement `_solve`.

    Built as `Planner(context, options)` (or through `make_planner`). `self.context` is the problem,
    `self.robot` and `self.checker` (the context's planning checker) its parts. Set the class
    attribute `reproducible = False` if a planner's result depends on wall time (then the benchmark
    says so in its table).
    """

    name: ClassVar[str] = "base"
    Options: ClassVar[type] = type(None)
    #: True when the same context, start, goal, options and seed give the same path on any machine.
    reproducible: ClassVar[bool] = True
    #: True for a planner whose `_solve` can simply run again with another seed: a path that fails
    #: the fine re-validation is then discarded and the planner runs again (seed + 1000003 k for the
    #: k-th run) while its time lasts, instead of returning `invalid_path` (details['discarded_paths'])
    retries_invalid_paths: ClassVar[bool] = False
    #: True for a planner compiled with numba, whose kernels it loads when made (a first compile takes a
    #: minute or more): a benchmark makes it once in the caller before its trials (`_run.load_compiled_planners`)
    compiled: ClassVar[bool] = False

    def __init__(self, context: PlanningContext, options: Any = None):
        if not isinstance(context, PlanningContext):
            hint = (" (make it with make_planner(name, context); PlanningContext.from_checker(checker) is a checker's)"
                    if isinstance(context, (Robot, CollisionChecker)) else "")
            raise ContextError(f"planner '{self.name}': expected a PlanningContext, got "
                               f"{type(context).__name__}{hint}")
        self.context = context
        self.options = options if options is not None else self.Options()

    @property
    def robot(self) -> Robot:
        return self.context.robot

    @property
    def checker(self) -> CollisionChecker:
        """The planning checker of the context (padded obstacles, planning resolution)."""
        return self.context.planning

    @property
    def is_reproducible(self) -> bool:
        """Whether this planner, with its options, gives the same path from the same seed."""
        return bool(self.reproducible)

    # ----------------------------------------------------------------- the shared wrapper
    def plan(self, start: np.ndarray, goal: np.ndarray, time_limit_s: float = 10.0,
             seed: int = 0) -> PlanResult:
        """Plan a collision-free path from `start` to `goal` (each (dof,), rad / m).

        time_limit_s : wall-time budget in seconds. seed : the random seed, a non-negative integer
        (deterministic planners record it and ignore it). Planning outcomes are statuses in the
        result, never exceptions.
        """
        ctx = self.context
        start = ctx.configuration(start, f"planner '{self.name}': start")
        goal = ctx.configuration(goal, f"planner '{self.name}': goal")
        seed = check_seed(seed)
        require(f"planner '{self.name}': time_limit_s", time_limit_s, high=MAX_TIME_LIMIT_S, positive=True, unit="s")
        checker = self.checker
        ctx.validation  # the re-validation checker is built once per context, outside the timings
        states_before = checker.states_checked
        random_before = self._random_source_state()
        solved_at, kept_check_s = None, 0.0  # when the last path came back; its own re-validation there
        t0 = time.perf_counter()
        if not checker.is_valid_trusted(start):  # (start and goal checked as configurations above)
            outcome = SolveOutcome(PlanStatus.INVALID_START, message=f"start is invalid: {checker.explain_invalid(start)}")
        elif not checker.is_valid_trusted(goal):
            outcome = SolveOutcome(PlanStatus.INVALID_GOAL, message=f"goal is invalid: {checker.explain_invalid(goal)}")
        else:
            outcome = self._solve_checked(start, goal, t0 + time_limit_s, seed)
            solved_at = time.perf_counter()
            kept_check_s = _own_check_s(outcome)
            discarded, iterations = [], 0
            while self.retries_invalid_paths:
                outcome, path = self._checked_outcome(outcome)
                if outcome.status is not PlanStatus.SOLVED or not len(path):
                    break
                if outcome.check is None:
                    outcome.check = ctx.validate_path(path, start, goal)
                if outcome.check.valid:
                    break
                discarded.append(outcome.check.problem)
                if time.perf_counter() >= t0 + time_limit_s:
                    break  # no time for another run: the invalid path is the outcome
                log.debug("planner %s: a path failed the fine re-validation (%s); planning again", self.name,
                          outcome.check.problem)
                iterations += outcome.iterations
                outcome = self._solve_checked(start, goal, t0 + time_limit_s,
                                              (seed + 1000003 * len(discarded)) % 2**63)
                solved_at = time.perf_counter()
                kept_check_s = _own_check_s(outcome)
            if discarded and isinstance(outcome, SolveOutcome):
                outcome.iterations += iterations  # every run's, as states_checked counts every run's states
                outcome.details["discarded_paths"] = len(discarded)
                outcome.message += (f" (after {len(discarded)} path(s) that failed the fine re-validation, "
                                    f"discarded: {discarded[0]})")
        # the time to the last path: a discarded path's re-validation counts, the kept one's does not (it is
        # every planner's re-validation, reported apart), also where the planner ran it itself
        planning_time = (time.perf_counter() if solved_at is None else max(t0, solved_at - kept_check_s)) - t0
        states = checker.states_checked - states_before
        took_effect = self._seed_took_effect(random_before, seed)
        outcome, path = self._checked_outcome(outcome)
        status, message, revalidated = outcome.status, outcome.message, None
        details = dict(outcome.details)
        if len(path):
            check = outcome.check if outcome.check is not None else ctx.validate_path(path, start, goal)
            revalidated = check.valid
            details.update(revalidation_time_s=check.time_s, revalidation_states_checked=check.states_checked)
            if status is PlanStatus.SOLVED and not check.valid:
                status = PlanStatus.INVALID_PATH
                message = f"{message}; but the path failed the fine re-validation: {check.problem}"
                log.warning("planner %s returned a path that fails re-validation: %s", self.name, check.problem)
        result = PlanResult(status=status, path=path, planning_time_s=planning_time, states_checked=states,
                            iterations=outcome.iterations, message=message, planner=self.name, seed=seed,
                            revalidated=revalidated, details=details, seed_took_effect=took_effect,
                            reproducible=self.is_reproducible)
        log.debug("%s", result)
        return result

    def _random_source_state(self) -> Any:
        """The state of a process-wide random source the planner draws from, before a plan (None: it
        draws only from its seed); `_seed_took_effect` compares it after the plan."""
        return None

    def _seed_took_effect(self, before: Any, seed: int) -> bool:
        """Whether the plan that began at random-source state `before` ran from `seed` alone."""
        return True

    def _solve_checked(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        """`_solve`, its failures as outcomes (out of memory, an exception) rather than exceptions."""
        try:
            return self._solve(start, goal, deadline, seed)
        except MemoryError:
            return SolveOutcome(PlanStatus.MEMORY_LIMIT, message="the planner ran out of memory")
        except Exception as exc:  # a planner failure is an outcome, recorded with its reason
            log.exception("planner %s failed", self.name)
            return SolveOutcome(PlanStatus.ERROR, message=f"{type(exc).__name__}: {exc}")

    def _checked_outcome(self, outcome: Any) -> tuple[SolveOutcome, np.ndarray]:
        """The outcome and its path as an (N, dof) array; what a planner returned that is not one is an
        `error` (no outcome) or an `invalid_path` (a path of the wrong shape or with NaN), never a crash."""
        dof = self.robot.dof
        if not isinstance(outcome, SolveOutcome) or not isinstance(outcome.status, PlanStatus):
            return SolveOutcome(PlanStatus.ERROR, message=f"the planner returned {short(outcome)}, not a "
                                                           "SolveOutcome"), np.empty((0, dof))
        if outcome.path is None:
            return outcome, np.empty((0, dof))
        try:
            path = np.asarray(outcome.path, dtype=float)
        except (TypeError, ValueError, OverflowError):
            path = None
        if path is None or path.ndim != 2 or path.shape[1] != dof or not np.all(np.isfinite(path)):
            shape = "?" if path is None else path.shape
            return SolveOutcome(PlanStatus.INVALID_PATH, None, outcome.iterations,
                                f"the planner returned a path that is not a finite (N, {dof}) array (shape {shape})",
                                outcome.details), np.empty((0, dof))
        return outcome, path

    def _solve(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        """Plan between a valid start and goal before `deadline` (a `time.perf_counter()` value)."""
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.robot.name}, {self.options})"
