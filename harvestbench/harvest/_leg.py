"""One leg of a harvest cycle: a planned path made into a checked, executable trajectory."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._context import PlanningContext
from ..collision import CollisionChecker
from ..planners import PlanResult, make_planner
from ..trajectory import Trajectory, time_parametrize


@dataclass(frozen=True, eq=False)
class Leg:
    """A leg: its plan (None for a straight Cartesian move), its trajectory (None when unplanned) and
    the context it was planned and checked in (its scene, carried object and speed scale).

    planning_time_s : the planner's time; compute_time_s : smoothing + parametrisation + checks;
    duration_s : the trajectory's duration; time_s : all three in sequence (the robot waits for its
    plan), which is what the leg adds to the harvest cycle.
    """

    name: str
    plan: PlanResult | None
    trajectory: Trajectory | None
    message: str = ""
    context: PlanningContext | None = None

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


def plan_leg(name: str, context: PlanningContext, start: np.ndarray, goal: np.ndarray, planner: str, *,
             options: dict | None = None, time_limit_s: float = 10.0, seed: int = 0, smooth: bool = True) -> Leg:
    """Plan start -> goal in `context` with `planner`, then (if solved) smooth and time-parametrise the
    path at the context's `speed_scale` of the limits."""
    result = make_planner(planner, context, **(options or {})).plan(start, goal, time_limit_s=time_limit_s, seed=seed)
    if not result.success:
        return Leg(name, result, None, f"{name}: {result.status.value}: {result.message}", context)
    trajectory = time_parametrize(context, result.path, smooth=smooth, seed=seed)
    return Leg(name, result, trajectory, f"{name}: {trajectory.status.value}: {trajectory.message}", context)
