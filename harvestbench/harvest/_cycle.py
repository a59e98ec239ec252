"""The pick cycle, leg by leg, and whole greenhouse rows.

home -> pre-grasp (planned) -> grasp (a straight line of the tool in Cartesian space, tracked by IK
and checked) -> cut (the gripper may touch the target now) -> the fruit attaches to the gripper ->
retreat to the crate (planned with the fruit checked against the scene and the arm, at
`carry_scale` of the limits) -> release -> home (planned). Every leg is a checked trajectory; the
problems themselves come from `prepare_pick`.
"""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._robot import Robot
from ..trajectory import time_parametrize
from ..pipeline import Problem
from ._leg import Leg, plan_leg
from ._problem import GRASP_SPEED_SCALE, CycleSettings, HarvestOutcome, PickProblem, prepare_pick
from ._row import GreenhouseRow, RowFruit

log = logging.getLogger(__name__)

#: Paper's field result (IMAG, 2001), for the comparison in summaries.
PAPER_FIELD_SUCCESS = 0.80
PAPER_FIELD_CYCLE_S = 45.0
#: The paper's requirement for one whole harvest (detect, approach, grip, cut, store, home) [s].
CYCLE_BUDGET_S = 10.0


@dataclass(frozen=True, eq=False)
class PickResult:
    """One fruit's pick cycle: outcome (`HarvestOutcome.HARVESTED` or why not), its legs and the totals."""

    fruit: str
    category: str
    outcome: HarvestOutcome
    reason: str
    legs: list[Leg]
    ik_time_s: float
    fixed_time_s: float
    configurations: dict[str, np.ndarray] = field(default_factory=dict)
    #: each leg planned while the one before it moves (`CycleSettings.pipeline`)
    pipelined: bool = False
    #: the motion of the previous fruit's last leg, which this fruit's IK ran beside (pipelined) [s]
    ik_overlap_s: float = 0.0
    #: IK and planning of an approach from the crate that was given up (then started from home) [s]
    given_up_s: float = 0.0

    @property
    def success(self) -> bool:
        return self.outcome == HarvestOutcome.HARVESTED

    @property
    def planning_time_s(self) -> float:
        return sum(leg.planning_time_s for leg in self.legs)

    @property
    def trajectory_duration_s(self) -> float:
        return sum(leg.duration_s for leg in self.legs)

    def ik_hidden_at(self, speed: float = 1.0) -> float:
        """Of `ik_time_s`, what ran while the previous fruit's last leg moved [s] (pipelined only), were
        the arm `speed` times as fast."""
        return min(self.ik_time_s, self.ik_overlap_s / speed) if self.pipelined else 0.0

    @property
    def ik_hidden_s(self) -> float:
        """Of `ik_time_s`, what ran while the previous fruit's last leg moved [s]."""
        return self.ik_hidden_at(1.0)

    @property
    def exposed_ik_s(self) -> float:
        """The IK the robot waits for [s], a given-up approach from the crate included."""
        return self.ik_time_s - self.ik_hidden_s + self.given_up_s

    @property
    def compute_time_s(self) -> float:
        """Planning and trajectory computation of every leg [s] (IK not included)."""
        return sum(leg.planning_time_s + leg.compute_time_s for leg in self.legs)

    def exposed_compute_at(self, speed: float = 1.0) -> float:
        """The computation the robot waits for [s] with every motion `speed` times as fast: all of it in
        sequence; pipelined, the first leg's and, of each later leg's, what outlasts the motion of the
        leg before it."""
        if not self.pipelined:
            return self.compute_time_s
        exposed, motion_before = 0.0, None
        for leg in self.legs:
            compute = leg.planning_time_s + leg.compute_time_s
            exposed += compute if motion_before is None else max(0.0, compute - motion_before)
            motion_before = leg.duration_s / speed
        return exposed

    @property
    def exposed_compute_time_s(self) -> float:
        """The computation the robot waits for [s] (`exposed_compute_at` the arm's speeds)."""
        return self.exposed_compute_at(1.0)

    @property
    def hidden_compute_time_s(self) -> float:
        """The computation done while the robot moved [s]."""
        return self.compute_time_s - self.exposed_compute_time_s

    def cycle_time_at(self, speed: float = 1.0) -> float:
        """The cycle time [s] were the arm `speed` times as fast (velocity limits x speed, acceleration
        limits x speed^2: every time-optimal trajectory then takes 1 / speed of its time, along the same
        checked path), with the same computation, IK and fixed task times."""
        return (self.ik_time_s - self.ik_hidden_at(speed) + self.given_up_s + self.trajectory_duration_s / speed
                + self.exposed_compute_at(speed)
                + (self.fixed_time_s if self.success else 0.0))

    @property
    def cycle_time_s(self) -> float:
        """IK (less what the previous fruit's motion hid) + the motions + the computation the robot waits
        for + the fixed task times [s]."""
        return self.cycle_time_at(1.0)

    def record(self) -> dict[str, Any]:
        """One flat row with unit-named columns."""
        row = {"fruit": self.fruit, "category": self.category, "outcome": self.outcome, "reason": self.reason,
               "ik_time_s": self.ik_time_s, "planning_time_s": self.planning_time_s,
               "trajectory_duration_s": self.trajectory_duration_s, "compute_time_s": self.compute_time_s,
               "exposed_compute_time_s": self.exposed_compute_time_s, "hidden_compute_time_s": self.hidden_compute_time_s,
               "ik_hidden_s": self.ik_hidden_s, "given_up_s": self.given_up_s, "fixed_time_s": self.fixed_time_s,
               "cycle_time_s": self.cycle_time_s}
        for leg in self.legs:
            row[f"{leg.name}_time_s"] = leg.time_s
        return row


def holding_links(robot: Robot) -> tuple[str, ...]:
    """The gripper links that may touch a held fruit: those rigidly attached to the tool-centre point."""
    return robot.tool_links


def pick_fruit(robot: Robot, row: GreenhouseRow, item: RowFruit, settings: CycleSettings,
               home: np.ndarray | None = None) -> PickResult:
    """Run the pick cycle for one fruit of `row` from the vehicle stop that serves it.

    The legs are those of `prepare_pick` (the same problems the benchmark's row families hold);
    `robot` is placed at the stop; `home` defaults to its home posture.
    """
    problem = prepare_pick(robot, row, item, settings, home)
    return run_pick(problem)


def run_pick(problem: PickProblem, go_home: bool = True) -> PickResult:
    """Move through the legs of a prepared pick problem: plan, parametrise and check each in turn
    (without the home leg when `go_home` is False: the arm stays over the crate for the next fruit)."""
    s, fruit, item = problem.settings, problem.fruit, problem.item
    if not problem.ready:
        return PickResult(fruit.name, item.category, problem.outcome, problem.reason, [], problem.ik_time_s, 0.0,
                          pipelined=s.pipeline)
    legs: list[Leg] = []

    def planned(name: str) -> Leg:
        legs.append(_plan(problem, name))
        return legs[-1]

    if planned("approach").success:
        grasp = problem.leg("grasp")
        trajectory = time_parametrize(grasp.context, problem.grasp_line, velocity_scale=GRASP_SPEED_SCALE,
                                      acceleration_scale=GRASP_SPEED_SCALE)
        legs.append(Leg("grasp", None, trajectory, "grasp: straight line of the tool", grasp.context))
        if legs[-1].success and planned("retreat").success and (not go_home or planned("home").success):
            return PickResult(fruit.name, item.category, HarvestOutcome.HARVESTED, "", legs, problem.ik_time_s,
                              s.fixed_time_s, problem.configurations, s.pipeline)
    failed = next(leg for leg in legs if not leg.success)
    return PickResult(fruit.name, item.category, _failure(failed), failed.message, legs, problem.ik_time_s, 0.0,
                      problem.configurations, s.pipeline)


def _plan(problem: PickProblem, name: str) -> Leg:
    """Plan, parametrise and check the leg `name` of `problem` with its settings."""
    s, leg = problem.settings, problem.leg(name)
    return plan_leg(name, Problem(leg.context, leg.start, leg.goal, s.time_limit_s, s.seed), s.planner,
                    options=s.options, smooth=s.smooth, smooth_method=s.smooth_method)


def _failure(leg: Leg) -> HarvestOutcome:
    """The outcome of a pick that `leg` failed: its trajectory (after planning) or its planning."""
    planned = leg.plan is None or leg.plan.success
    return (HarvestOutcome.TRAJECTORY_FAILED if planned and leg.trajectory is not None
            else HarvestOutcome.PLANNING_FAILED)


def go_home(pick: PickResult, problem: PickProblem) -> PickResult:
    """`pick` (harvested without its home leg) with the home leg planned and moved after all; a home
    leg that fails makes the pick a failure with its reason."""
    home = _plan(problem, "home")
    legs = pick.legs + [home]
    if home.success:
        return dataclasses.replace(pick, legs=legs)
    return dataclasses.replace(pick, legs=legs, outcome=_failure(home), reason=home.message, fixed_time_s=0.0)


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
            "required_cycle_s": CYCLE_BUDGET_S,
        }

    def harvested_medians(self) -> dict[str, float] | None:
        """Medians over the harvested fruits of each part of their cycle [s]: `motion_s` (every leg's
        trajectory), `fixed_s` (cut and release), `ik_s` and `compute_s` (planning and trajectory
        computation) as far as the robot waits for them; None where no fruit was harvested."""
        harvested = [p for p in self.picks if p.success]
        if not harvested:
            return None
        return {name: float(np.median([getattr(p, attribute) for p in harvested]))
                for name, attribute in (("motion_s", "trajectory_duration_s"), ("fixed_s", "fixed_time_s"),
                                        ("ik_s", "exposed_ik_s"), ("compute_s", "exposed_compute_time_s"))}


def simulate_row(robot: Robot, row: GreenhouseRow, settings: CycleSettings, progress=None) -> RowResult:
    """Harvest every fruit of `row` in order with `settings` (`progress(i, n, pick)` after each).

    With `settings.chain_fruits` a harvested fruit leaves the arm over the crate when the next fruit
    is at the same vehicle stop: that fruit's approach starts there. Where that fruit cannot be
    prepared from the crate posture, the posture collides in its scene, or its approach from there
    fails before moving, the previous fruit's home leg is moved after all and the fruit starts from
    home, charged with the time given up (`given_up_s`). A pick that fails after moving leaves the arm
    at home for the next fruit, as without chaining.
    """
    picks: list[PickResult] = []
    waiting = None  # (index in picks, problem): a harvested fruit over the crate, its home leg not planned
    fruits = row.fruits
    for i, item in enumerate(fruits):
        chain = settings.chain_fruits and i + 1 < len(fruits) and fruits[i + 1].stop == item.stop
        pick, given_up = None, 0.0
        if waiting is not None:  # the previous fruit, at this stop, left the arm over the crate
            start = picks[waiting[0]].configurations["drop"]
            problem = prepare_pick(robot, row, item, settings, start=start)
            if problem.ready and problem.contexts["full"].planning.is_valid(start):
                pick = run_pick(problem, go_home=not chain)
                if not pick.success and not (pick.legs and pick.legs[0].success):
                    # the approach from the crate failed before moving: give it up, go home, start there
                    given_up, pick = problem.ik_time_s + pick.compute_time_s, None
            else:
                given_up = problem.ik_time_s
            if pick is None:
                picks[waiting[0]] = go_home(picks[waiting[0]], waiting[1])
        if pick is None:
            problem = prepare_pick(robot, row, item, settings)
            pick = run_pick(problem, go_home=not chain)
        waiting = (len(picks), problem) if chain and pick.success else None
        if given_up:
            pick = dataclasses.replace(pick, given_up_s=given_up)
        if settings.pipeline and picks and picks[-1].success and picks[-1].legs:
            # this fruit's IK ran while the previous fruit's last leg moved
            pick = dataclasses.replace(pick, ik_overlap_s=picks[-1].legs[-1].duration_s)
        log.info("fruit %s (%s): %s %s", item.fruit.name, item.category, pick.outcome, pick.reason)
        picks.append(pick)
        if progress is not None:
            progress(i + 1, len(fruits), pick)
    return RowResult(row, settings, picks)
