"""A solved (or failed) problem with everything done to its path after planning, each with its time."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..planners import PlanResult, SimplifiedPath
from ..trajectory import Trajectory
from ._problem import Problem

#: The names under which the built-in steps record their results (`Solution.step`).
SIMPLIFY, SMOOTH, TRAJECTORY = "simplify", "smooth", "trajectory"


@dataclass(frozen=True, eq=False)
class StepRecord:
    """What one step after planning did.

    name : the step's name; time_s : its wall time [s] (the robot waits for it); path : the path
    (M, dof) it hands on, None where it leaves the path as it was (a trajectory); result : the step's
    own result (a `SimplifiedPath`, a `Trajectory`, or whatever a user's step keeps).
    """

    name: str
    time_s: float
    path: np.ndarray | None = None
    result: Any = None


@dataclass(frozen=True, eq=False)
class Solution:
    """A problem, its plan and the steps after it (`solve` builds it; steps return a new one).

    plan : the planner's `PlanResult`; plan_cpu_time_s : CPU time of the plan call, every thread of
    the process [s]; check_time_s : the planning checker's time during the plan [s]; steps : what
    each step after planning did, in order.
    """

    problem: Problem
    plan: PlanResult
    plan_cpu_time_s: float | None = None
    check_time_s: float | None = None
    steps: tuple[StepRecord, ...] = ()

    def then(self, record: StepRecord) -> Solution:
        """This solution with one more step done."""
        return dataclasses.replace(self, steps=self.steps + (record,))

    def step(self, name: str) -> Any:
        """The result of the last step called `name` (None: no such step ran)."""
        return next((s.result for s in reversed(self.steps) if s.name == name), None)

    @property
    def path(self) -> np.ndarray:
        """The path the motion follows: the last step's that handed one on, else the plan's (N, dof)."""
        return next((s.path for s in reversed(self.steps) if s.path is not None), self.plan.path)

    @property
    def simplification(self) -> SimplifiedPath | None:
        return self.step(SIMPLIFY)

    @property
    def smoothing(self) -> SimplifiedPath | None:
        return self.step(SMOOTH)

    @property
    def trajectory(self) -> Trajectory | None:
        return self.step(TRAJECTORY)

    @property
    def success(self) -> bool:
        """Solved, and its trajectory (where one was asked for) passed its checks."""
        return self.plan.success and (self.trajectory is None or self.trajectory.success)

    @property
    def simplify_time_s(self) -> float:
        return sum(s.time_s for s in self.steps if s.name == SIMPLIFY)

    @property
    def trajectory_compute_time_s(self) -> float:
        """The time of every step but simplification (smoothing, a user's steps, parametrisation) [s]."""
        return sum(s.time_s for s in self.steps if s.name != SIMPLIFY)

    @property
    def compute_time_s(self) -> float:
        """The time of every step after planning [s]."""
        return sum(s.time_s for s in self.steps)

    @property
    def total_time_s(self) -> float | None:
        """Planning, the steps after it and the motion [s]: the time from asking for a motion to the end
        of it (the robot waits for its plan); None without a successful trajectory."""
        t = self.trajectory
        if t is None or not t.success:
            return None
        return self.plan.planning_time_s + self.compute_time_s + t.duration

    def record(self) -> dict[str, Any]:
        """The solution's columns of a benchmark trial row (units in the names; JSON-able values)."""
        r, context = self.plan, self.problem.context
        row: dict[str, Any] = {
            "plan_cpu_time_s": self.plan_cpu_time_s, "winner_seed": r.details.get("winner_seed"),
            "status": r.status.value, "success": r.success, "planning_time_s": r.planning_time_s,
            "states_checked": r.states_checked, "iterations": r.iterations, "check_time_s": self.check_time_s,
            "revalidation_time_s": r.details.get("revalidation_time_s"),
            "solve_time_s": r.planning_time_s + r.details.get("revalidation_time_s", 0.0),
            "seed_took_effect": r.seed_took_effect, "reproducible": r.reproducible,
            "path_waypoints": len(r.path), "revalidated": r.revalidated, "backend": context.backend,
            "message": r.message, "path": r.path.tolist() if len(r.path) else None,
            "path_length_raw": r.path_length if len(r.path) else None,
            "best_cost_progress": r.details.get("cost_progress"),  # [[s, path length], ...] of an anytime run
        }
        simplified = self.simplification
        if simplified is not None:
            row.update(path_length_simplified=simplified.length, simplify_time_s=self.simplify_time_s,
                       simplify_states_checked=simplified.states_checked,
                       simplified_revalidated=simplified.revalidated, path=simplified.path.tolist())
        t = self.trajectory
        if t is not None:
            row.update(trajectory_status=t.status.value, trajectory_method=t.method, trajectory_duration_s=t.duration,
                       trajectory_compute_time_s=self.trajectory_compute_time_s,
                       max_velocity_fraction=t.max_velocity_fraction,
                       max_acceleration_fraction=t.max_acceleration_fraction,
                       trajectory_collision_free=t.collision_free,
                       # the path the trajectory follows where a step after simplification changed it
                       trajectory_path=t.path.tolist() if self._changed_after_simplification else None,
                       cycle_time_s=self.total_time_s)
        return row

    @property
    def _changed_after_simplification(self) -> bool:
        return any(s.path is not None and s.name != SIMPLIFY for s in self.steps)

