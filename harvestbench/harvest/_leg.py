"""One leg of a harvest cycle: a planned path made into a checked, executable trajectory."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .._context import PlanningContext
from ..collision import CollisionChecker
from ..planners import PlanResult
from ..pipeline import Problem, Solution, post_planning_steps, solve
from ..trajectory import Trajectory


@dataclass(frozen=True, eq=False)
class Leg:
    """A leg: its plan (None for a straight Cartesian move), its trajectory (None when unplanned) and
    the context it was planned and checked in (its scene, carried object and speed scale).

    planning_time_s : the planner's time; compute_time_s : the steps after planning (smoothing,
    parametrisation and their checks); duration_s : the trajectory's duration; time_s : all three in
    sequence (the robot waits for its plan), which is what the leg adds to the harvest cycle.
    solution : the planned leg's `Solution` (None for a straight move).
    """

    name: str
    plan: PlanResult | None
    trajectory: Trajectory | None
    message: str = ""
    context: PlanningContext | None = None
    solution: Solution | None = None

    @property
    def checker(self) -> CollisionChecker | None:
        """The planning checker of the leg's context."""
        return None if self.context is None else self.context.planning

    @property
    def success(self) -> bool:
        planned = self.plan is None or self.plan.success
        return planned and self.trajectory is not None and self.trajectory.success

    @property
    def planning_time_s(self) -> float:
        return self.plan.planning_time_s if self.plan is not None else 0.0

    @property
    def compute_time_s(self) -> float:
        if self.solution is not None:
            return self.solution.compute_time_s
        return self.trajectory.compute_time_s if self.trajectory is not None else 0.0

    @property
    def duration_s(self) -> float:
        return self.trajectory.duration if self.trajectory is not None else 0.0

    @property
    def time_s(self) -> float:
        return self.planning_time_s + self.compute_time_s + self.duration_s

    def summary(self) -> dict[str, Any]:
        """A flat record of the leg with unit-named fields."""
        return {
            "leg": self.name, "success": self.success,
            "status": (self.plan.status.value if self.plan is not None and not self.plan.success
                       else (self.trajectory.status.value if self.trajectory is not None else "not_run")),
            "planning_time_s": self.planning_time_s, "trajectory_compute_time_s": self.compute_time_s,
            "trajectory_duration_s": self.duration_s, "leg_time_s": self.time_s, "message": self.message,
        }


@dataclass(frozen=True)
class LegsCycle:
    """Legs moved one after the other as a harvest cycle [s]: their motion, the fixed task time (cut and
    release), their planning and the rest of their computation (the robot waits for both)."""

    motion_s: float
    fixed_s: float
    planning_s: float
    trajectory_compute_s: float

    @classmethod
    def of(cls, legs: list[Leg], fixed_time_s: float) -> LegsCycle:
        return cls(sum(leg.duration_s for leg in legs), fixed_time_s, sum(leg.planning_time_s for leg in legs),
                   sum(leg.compute_time_s for leg in legs))

    @property
    def compute_s(self) -> float:
        return self.planning_s + self.trajectory_compute_s

    @property
    def total_s(self) -> float:
        return self.motion_s + self.fixed_s + self.compute_s

    @property
    def compute_share(self) -> float:
        """Computation's fraction of the cycle (what a faster computer would shrink)."""
        return self.compute_s / self.total_s if self.total_s > 0 else 0.0


def plan_leg(name: str, problem: Problem, planner: str, *, options: dict | None = None, smooth: bool = True,
             smooth_method: str = "shortcut") -> Leg:
    """Solve `problem` with `planner` (`options`), then (if solved) smooth (`smooth`, with
    `simplify_path`'s `smooth_method`) and time-parametrise the path at the context's `speed_scale` of
    the limits."""
    solution = solve(problem, planner, post_planning_steps(smooth=smooth, smooth_method=smooth_method),
                     options=options)
    result, trajectory = solution.plan, solution.trajectory
    if not result.success:
        return Leg(name, result, None, f"{name}: {result.status.value}: {result.message}", problem.context, solution)
    return Leg(name, result, trajectory, f"{name}: {trajectory.status.value}: {trajectory.message}", problem.context,
               solution)
