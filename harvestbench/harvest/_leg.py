"""One leg of a harvest cycle: a planned path made into a checked, executable trajectory."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..collision import CollisionChecker
from ..planners import PlanResult, make_planner
from .._robot import Robot
from ..trajectory import Trajectory, time_parametrize

#: Retreat with the fruit at this fraction of the velocity and acceleration limits (fruit quality;
#: an assumption, the paper gives no number).
FRUIT_CARRY_SCALE = 0.5


@dataclass(frozen=True, eq=False)
class Leg:
    """A leg: its plan (None for a straight Cartesian move), its trajectory (None when unplanned) and
    the checker it was planned and checked with (its scene and carried object).

    planning_time_s : the planner's time; compute_time_s : smoothing + parametrisation + checks;
    duration_s : the trajectory's duration; time_s : all three in sequence (the robot waits for its
    plan), which is what the leg adds to the harvest cycle.
    """

    name: str
    plan: PlanResult | None
    trajectory: Trajectory | None
    message: str = ""
    checker: CollisionChecker | None = None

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


def plan_leg(name: str, robot: Robot, checker: CollisionChecker, start: np.ndarray, goal: np.ndarray,
             planner: str, *, options: dict | None = None, time_limit_s: float = 10.0, seed: int = 0,
             smooth: bool = True, speed_scale: float = 1.0) -> Leg:
    """Plan start -> goal with `planner`, then (if solved) smooth and time-parametrise the path.

    speed_scale scales both the velocity and the acceleration limits (e.g. `FRUIT_CARRY_SCALE`).
    """
    result = make_planner(planner, robot, checker, **(options or {})).plan(start, goal, time_limit_s=time_limit_s,
                                                                            seed=seed)
    if not result.success:
        return Leg(name, result, None, f"{name}: {result.status.value}: {result.message}", checker)
    trajectory = time_parametrize(robot, result.path, checker, velocity_scale=speed_scale,
                                  acceleration_scale=speed_scale, smooth=smooth, seed=seed)
    return Leg(name, result, trajectory, f"{name}: {trajectory.status.value}: {trajectory.message}", checker)
