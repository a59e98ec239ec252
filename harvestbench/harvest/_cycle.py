"""The pick cycle, leg by leg, and whole greenhouse rows.

home -> pre-grasp (planned) -> grasp (a straight line of the tool in Cartesian space, tracked by IK
and checked) -> cut (the gripper may touch the target now) -> the fruit attaches to the gripper ->
retreat to the crate (planned with the fruit checked against the scene and the arm, at
`carry_scale` of the limits) -> release -> home (planned). Every leg is a checked trajectory.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..collision import CollisionChecker, MotionResolution
from .._robot import Robot
from ..trajectory import time_parametrize
from ._fruit import Fruit, approach_direction
from ._ik import IKResult, solve_ik
from ._leg import FRUIT_CARRY_SCALE, Leg, plan_leg
from ._row import GreenhouseRow, RowFruit

log = logging.getLogger(__name__)

#: Paper's field result and requirement, for the comparison in summaries.
PAPER_FIELD_SUCCESS = 0.80
PAPER_FIELD_CYCLE_S = 45.0
REQUIRED_CYCLE_S = 10.0


@dataclass(frozen=True)
class CycleSettings:
    """How a pick cycle is planned and timed.

    planner, options, time_limit_s, seed : the planner of every planned leg and its budget per leg [s].
    smooth : shortcut planned paths before parametrisation. carry_scale : speed/acceleration scale with
    the fruit. cut_time_s, release_time_s : fixed task times [s] (assumptions: the paper gives none).
    approach_angles_deg : approach directions tried, turned about the vertical from +y (into the row).
    grasp_steps : IK-tracked points of the straight final approach. padding_m, resolution, backend :
    checker settings.
    """

    planner: str = "rrt_connect"
    options: dict[str, Any] = field(default_factory=dict)
    time_limit_s: float = 5.0
    seed: int = 0
    smooth: bool = False
    carry_scale: float = FRUIT_CARRY_SCALE
    cut_time_s: float = 1.0
    release_time_s: float = 0.5
    approach_angles_deg: tuple[float, ...] = (0.0, 30.0, -30.0)
    grasp_steps: int = 12
    padding_m: float = 0.005
    resolution: MotionResolution = field(default_factory=lambda: MotionResolution(0.01, 0.005))
    backend: str = "fcl"


@dataclass(frozen=True, eq=False)
class PickResult:
    """One fruit's pick cycle: outcome ('harvested' or why not), its legs and the totals."""

    fruit: str
    category: str
    outcome: str
    reason: str
    legs: list[Leg]
    ik_time_s: float
    fixed_time_s: float
    configurations: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def success(self) -> bool:
        return self.outcome == "harvested"

    @property
    def planning_time_s(self) -> float:
        return sum(leg.planning_time_s for leg in self.legs)

    @property
    def trajectory_duration_s(self) -> float:
        return sum(leg.duration_s for leg in self.legs)

    @property
    def cycle_time_s(self) -> float:
        """IK + every leg's planning, trajectory computation and motion + the fixed task times [s]."""
        return self.ik_time_s + sum(leg.time_s for leg in self.legs) + (self.fixed_time_s if self.success else 0.0)

    def record(self) -> dict[str, Any]:
        """One flat row with unit-named columns."""
        row = {"fruit": self.fruit, "category": self.category, "outcome": self.outcome, "reason": self.reason,
               "ik_time_s": self.ik_time_s, "planning_time_s": self.planning_time_s,
               "trajectory_duration_s": self.trajectory_duration_s, "cycle_time_s": self.cycle_time_s}
        for leg in self.legs:
            row[f"{leg.name}_time_s"] = leg.time_s
        return row


def holding_links(robot: Robot) -> tuple[str, ...]:
    """The gripper links that may touch a held fruit: those rigidly attached to the tool-centre point."""
    return robot.tool_links


def _cartesian_approach(robot: Robot, checker: CollisionChecker, q_start: np.ndarray, start: np.ndarray,
                        goal: np.ndarray, steps: int) -> np.ndarray | None:
    """Joint path (steps + 1, dof) that moves the tool in a straight line from `start` to `goal` poses
    (same orientation), tracked by IK from the previous point; None if tracking or checking fails."""
    path = [q_start]
    for k in range(1, steps + 1):
        target = goal.copy()
        target[:3, 3] = start[:3, 3] + (k / steps) * (goal[:3, 3] - start[:3, 3])
        result = solve_ik(robot, checker, target, path[-1], seeds=0)
        if not result.success or not checker.is_motion_valid(path[-1], result.q):
            return None
        path.append(result.q)
    return np.array(path)


def pick_fruit(robot: Robot, row: GreenhouseRow, item: RowFruit, settings: CycleSettings,
               home: np.ndarray | None = None) -> PickResult:
    """Run the pick cycle for one fruit of `row` from the vehicle stop that serves it.

    `robot` is placed at the stop (its URDF root on the vehicle); `home` defaults to its home posture.
    """
    fruit: Fruit = item.fruit
    robot = robot.with_base_pose(row.vehicle_pose(item.stop))
    home = robot.home if home is None else home
    s = settings

    def checker(scene, attached=None) -> CollisionChecker:
        return CollisionChecker(robot, scene, attached, resolution=s.resolution, padding_m=s.padding_m,
                                backend=s.backend)

    full = checker(row.scene_at(item.stop))                         # the target is an obstacle too
    touch = checker(row.scene_at(item.stop, without=(fruit.name,)))  # the gripper may touch the target
    held = fruit.held(holding_links(robot))
    carrying = checker(row.scene_at(item.stop, without=(fruit.name,)), held)
    rng = np.random.default_rng(s.seed)

    t0 = time.perf_counter()
    reasons, pre, grasp = [], None, None
    for angle in s.approach_angles_deg:
        approach = approach_direction(angle)
        pre = solve_ik(robot, full, fruit.pregrasp_pose(approach), home, rng=rng)
        if not pre.success:
            reasons.append(("pre-grasp", angle, pre))
            continue
        grasp = solve_ik(robot, carrying, fruit.grasp_pose(approach), pre.q, seeds=8, rng=rng)
        if grasp.success:
            break
        reasons.append(("grasp", angle, grasp))
    ik_time = time.perf_counter() - t0
    if pre is None or not pre.success or grasp is None or not grasp.success:
        return _ik_failure(fruit, item, reasons, ik_time)
    drop = solve_ik(robot, carrying, row.drop_pose(item.stop), grasp.q, rng=rng)
    ik_time = time.perf_counter() - t0
    if not drop.success:
        return PickResult(fruit.name, item.category, "no_drop_pose", f"crate: {drop.message}", [], ik_time, 0.0)

    configs = {"home": home, "pregrasp": pre.q, "grasp": grasp.q, "drop": drop.q}
    legs = []
    approach_leg = plan_leg("approach", robot, full, home, pre.q, s.planner, options=s.options,
                            time_limit_s=s.time_limit_s, seed=s.seed, smooth=s.smooth)
    legs.append(approach_leg)
    if not approach_leg.success:
        return _leg_failure(fruit, item, legs, ik_time, configs)
    line = _cartesian_approach(robot, touch, pre.q, fruit.pregrasp_pose(approach_direction(angle)),
                               fruit.grasp_pose(approach_direction(angle)), s.grasp_steps)
    if line is None:
        legs.append(Leg("grasp", None, None, "grasp: the straight final approach cannot be tracked collision-free",
                        touch))
        return _leg_failure(fruit, item, legs, ik_time, configs)
    legs.append(Leg("grasp", None, time_parametrize(robot, line, touch, velocity_scale=0.5, acceleration_scale=0.5),
                    "grasp: straight line of the tool", touch))
    line_end = line[-1]
    retreat_leg = plan_leg("retreat", robot, carrying, line_end, drop.q, s.planner, options=s.options,
                           time_limit_s=s.time_limit_s, seed=s.seed, smooth=s.smooth, speed_scale=s.carry_scale)
    legs.append(retreat_leg)
    if not legs[-2].success or not retreat_leg.success:
        return _leg_failure(fruit, item, legs, ik_time, configs)
    home_leg = plan_leg("home", robot, touch, drop.q, home, s.planner, options=s.options,
                        time_limit_s=s.time_limit_s, seed=s.seed, smooth=s.smooth)
    legs.append(home_leg)
    if not home_leg.success:
        return _leg_failure(fruit, item, legs, ik_time, configs)
    return PickResult(fruit.name, item.category, "harvested", "", legs, ik_time,
                      s.cut_time_s + s.release_time_s, configs)


def _ik_failure(fruit: Fruit, item: RowFruit, reasons: list[tuple[str, float, IKResult]], ik_time: float) -> PickResult:
    if all(r.status.value == "unreachable" for _, _, r in reasons):
        stage, angle, r = reasons[0]
        return PickResult(fruit.name, item.category, "unreachable", f"{stage}: {r.message}", [], ik_time, 0.0)
    stage, angle, r = next((x for x in reasons if x[2].status.value == "colliding"), reasons[0])
    return PickResult(fruit.name, item.category, "colliding",
                      f"{stage} (approach {angle:+.0f} deg): {r.message}", [], ik_time, 0.0)


def _leg_failure(fruit: Fruit, item: RowFruit, legs: list[Leg], ik_time: float, configs: dict) -> PickResult:
    failed = next(leg for leg in legs if not leg.success)
    planned = failed.plan is None or failed.plan.success
    outcome = "trajectory_failed" if planned and failed.trajectory is not None else "planning_failed"
    return PickResult(fruit.name, item.category, outcome, failed.message, legs, ik_time, 0.0, configs)


@dataclass(frozen=True, eq=False)
class RowResult:
    """Every fruit's pick result, in row order, and the summary against the paper."""

    row: GreenhouseRow
    settings: CycleSettings
    picks: list[PickResult]

    def table(self):
        """pandas DataFrame: one row per fruit."""
        import pandas as pd

        return pd.DataFrame([p.record() for p in self.picks])

    def summary(self) -> dict[str, float]:
        """Harvest success rate, mean / median cycle time of harvested fruits, fruits per hour."""
        harvested = [p for p in self.picks if p.success]
        total_time = sum(p.cycle_time_s for p in self.picks)
        cycle = np.array([p.cycle_time_s for p in harvested]) if harvested else np.array([np.nan])
        return {
            "fruits": len(self.picks), "harvested": len(harvested),
            "success_rate": len(harvested) / len(self.picks) if self.picks else float("nan"),
            "cycle_time_mean_s": float(np.mean(cycle)), "cycle_time_median_s": float(np.median(cycle)),
            "time_spent_s": total_time,
            "fruits_per_hour": 3600.0 * len(harvested) / total_time if total_time > 0 else 0.0,
            "paper_field_success_rate": PAPER_FIELD_SUCCESS, "paper_field_cycle_s": PAPER_FIELD_CYCLE_S,
            "required_cycle_s": REQUIRED_CYCLE_S,
        }


def simulate_row(robot: Robot, row: GreenhouseRow, settings: CycleSettings, progress=None) -> RowResult:
    """Harvest every fruit of `row` in order with `settings` (`progress(i, n, pick)` after each)."""
    picks = []
    for i, item in enumerate(row.fruits):
        pick = pick_fruit(robot, row, item, settings)
        log.info("fruit %s (%s): %s %s", item.fruit.name, item.category, pick.outcome, pick.reason)
        picks.append(pick)
        if progress is not None:
            progress(i + 1, len(row.fruits), pick)
    return RowResult(row, settings, picks)
