"""The planning problems of one fruit's pick cycle, built in one place for the cycle and the benchmark.

`prepare_pick` places the robot at the fruit's vehicle stop, builds the planning contexts of the
cycle (the target fruit an obstacle; the gripper allowed to touch it; the fruit carried; the way
home), solves the IK of the pre-grasp, grasp and crate poses over the approach directions, and tracks
the straight final approach. `PickProblem.leg(name)` then gives each leg's context, start and goal: the pick
cycle plans exactly these, and the benchmark's `greenhouse_row` family benchmarks exactly these.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

import numpy as np

from .._context import PlanningContext
from .._errors import InputError
from .._limits import MAX_PADDING_M, MAX_SEED, MAX_TIME_LIMIT_S, MIN_SPEED_SCALE, require
from ..collision import BACKENDS, DEFAULT_BACKEND, MotionResolution
from ..planners import planner_entry
from .._robot import Robot
from .._warm import warm_up
from ._fruit import Fruit, approach_direction
from ._ik import IKResult, solve_ik
from ._row import GreenhouseRow, RowFruit

#: The robot of the greenhouse rows: the paper's 6-DOF arm on its linear slide.
ROW_ROBOT = "rv_e2_slide"
#: Retreat with the fruit at this fraction of the velocity and acceleration limits (fruit quality;
#: an assumption, the paper gives no number).
FRUIT_CARRY_SCALE = 0.5
#: The straight final approach runs at this fraction of the limits (a careful, tracked move; assumption).
GRASP_SPEED_SCALE = 0.5
#: The legs of a pick cycle, in order: planned (approach, retreat, home) or a straight tool line (grasp).
LEGS = ("approach", "grasp", "retreat", "home")
PLANNED_LEGS = ("approach", "retreat", "home")
#: how `prepare_pick` chooses among IK solutions (see `CycleSettings.ik_choice`)
IK_CHOICES = ("margin", "time")
#: pre-grasp solutions per approach direction that the time-aware choice follows through
TIME_CHOICE_CANDIDATES = 3


def straight_motion_time(robot: Robot, a: np.ndarray, b: np.ndarray, scale: float = 1.0) -> float:
    """Duration [s] of the straight joint motion a -> b (dof,) at `scale` of the velocity and
    acceleration limits, rest to rest, the joints synchronised to the slowest: per joint a trapezoid
    (or triangle) profile, t = d / v + v / a, or 2 sqrt(d / a) where the top speed is not reached. The
    time-optimal duration of a leg whose path is that straight line: an estimate for choosing IK."""
    d = np.abs(np.asarray(b, dtype=float) - np.asarray(a, dtype=float))
    v, acc = robot.velocity * scale, robot.acceleration * scale
    t = np.where(d < v * v / acc, 2.0 * np.sqrt(d / acc), d / v + v / acc)
    return float(np.max(t)) if len(t) else 0.0


@dataclass(frozen=True)
class CycleSettings:
    """How a pick cycle is planned and timed.

    planner, options, time_limit_s, seed : the planner of every planned leg and its budget per leg [s];
    `seed` also seeds the IK's random starts. The default, the compiled RRT-Connect on the fast
    backend, plans each leg from the seed alone, so a row gives the same legs in any process (OMPL's
    planners share one random stream per process: a row's later legs would depend on its earlier ones).
    smooth_method : how (`simplify_path`'s method): 'native' (seeded compiled shortcuts on the fast
    backend, the default: a leg's smoothing depends on the seed alone) or 'shortcut' (OMPL's
    simplifier, which draws from OMPL's one random stream per process).
    smooth : shortcut planned paths before parametrisation (on by default: it shortens the row's median
    cycle from 13.5 to 8.2 s, README). carry_scale : speed/acceleration scale with
    the fruit. cut_time_s, release_time_s : fixed task times [s] (assumptions: the paper gives none).
    approach_angles_deg : approach directions tried, turned about the vertical from +y (into the row).
    grasp_steps : IK-tracked points of the straight final approach. padding_m, resolution, backend :
    checker settings.
    ik_choice : 'margin' (the first approach direction that works, the IK solution with the most
    joint-limit margin) or 'time' (that choice and, per direction, up to `TIME_CHOICE_CANDIDATES`
    pre-grasp solutions with every crate solution: the quickest approach + retreat by
    `straight_motion_time` wins; ties go to the earlier candidate, the margin choice first).
    chain_fruits : from the crate straight to the next fruit's pre-grasp at the same vehicle stop (home
    only before the vehicle moves, after the last fruit, or where the chain cannot start).
    pipeline : plan and parametrise each leg while the one before it moves (computation counts only
    where it outlasts that motion; the motions are the same).
    """

    planner: str = "rrt_connect_native"
    options: dict[str, Any] = field(default_factory=dict)
    time_limit_s: float = 5.0
    seed: int = 0
    smooth: bool = True
    smooth_method: str = "native"
    carry_scale: float = FRUIT_CARRY_SCALE
    cut_time_s: float = 1.0
    release_time_s: float = 0.5
    approach_angles_deg: tuple[float, ...] = (0.0, 30.0, -30.0)
    grasp_steps: int = 12
    padding_m: float = 0.005
    resolution: MotionResolution = field(default_factory=lambda: MotionResolution(0.01, 0.005))
    backend: str = DEFAULT_BACKEND
    ik_choice: str = "margin"
    chain_fruits: bool = False
    pipeline: bool = False

    @property
    def fixed_time_s(self) -> float:
        """Cut and release, the task times that no planning or motion changes [s]."""
        return self.cut_time_s + self.release_time_s

    def __post_init__(self) -> None:
        require("CycleSettings.time_limit_s", self.time_limit_s, high=MAX_TIME_LIMIT_S, positive=True, unit="s")
        require("CycleSettings.seed", self.seed, 0, MAX_SEED, integer=True)
        require("CycleSettings.carry_scale", self.carry_scale, MIN_SPEED_SCALE, 1.0)
        for name in ("smooth", "chain_fruits", "pipeline"):
            if not isinstance(getattr(self, name), bool):
                raise InputError(f"CycleSettings.{name}: expected true or false, got {getattr(self, name)!r}"[:160])
        if self.ik_choice not in IK_CHOICES:
            raise InputError(f"CycleSettings.ik_choice: expected one of {', '.join(IK_CHOICES)}, got "
                             f"{self.ik_choice!r}"[:160])
        if self.backend not in BACKENDS:
            raise InputError(f"CycleSettings.backend: expected one of {', '.join(BACKENDS)}, got {self.backend!r}"[:160])
        if self.smooth_method not in ("native", "shortcut", "full"):
            raise InputError(f"CycleSettings.smooth_method: expected native, shortcut or full, got "
                             f"{self.smooth_method!r}"[:160])
        if self.smooth and self.smooth_method == "native" and self.backend != "fast":
            raise InputError("CycleSettings.smooth_method: 'native' shortcuts run on the fast backend; with backend "
                             f"'{self.backend}' use 'shortcut'")
        if not isinstance(self.resolution, MotionResolution):
            raise InputError(f"CycleSettings.resolution: expected a MotionResolution, got {type(self.resolution).__name__}")
        planner_entry(self.planner)  # an unknown planner is an error that lists the known ones
        for name in ("cut_time_s", "release_time_s"):
            require(f"CycleSettings.{name}", getattr(self, name), 0.0, 3600.0, unit="s")
        require("CycleSettings.grasp_steps", self.grasp_steps, 1, 1000, integer=True)
        require("CycleSettings.padding_m", self.padding_m, 0.0, MAX_PADDING_M, unit="m")
        if not self.approach_angles_deg or len(self.approach_angles_deg) > 36:
            raise InputError("CycleSettings.approach_angles_deg: expected 1 to 36 angles in degrees")
        for angle in self.approach_angles_deg:
            require("CycleSettings.approach_angles_deg", angle, -180.0, 180.0, unit="deg")
        if not isinstance(self.options, dict):
            raise InputError(f"CycleSettings.options: expected a mapping of option: value, got {self.options!r}"[:200])


@dataclass(frozen=True, eq=False)
class LegProblem:
    """One leg to move: its context (scene, carried object, speed scale), start and goal (dof,)."""

    name: str
    context: PlanningContext
    start: np.ndarray
    goal: np.ndarray


@dataclass(frozen=True, eq=False)
class PickProblem:
    """Everything one fruit's pick cycle moves through, or why it cannot be picked.

    robot : placed at the fruit's vehicle stop. contexts : 'full' (the target fruit is an obstacle),
    'touch' (the gripper may touch the target), 'carrying' (the fruit held by the gripper, at the
    carry speed scale), 'released' (the way home; the scene after the cut where the row has one of
    its own, `GreenhouseRow.scene_after_cut`, else 'touch' itself). configurations : home, pregrasp,
    grasp (the end of the tracked line), drop.
    grasp_line : (K, dof) the IK-tracked straight final approach. outcome / reason : `HarvestOutcome.READY`,
    or why not (UNREACHABLE, COLLIDING, NO_DROP_POSE, PLANNING_FAILED) with a sentence.
    ik_time_s : time spent on IK and line tracking.
    """

    fruit: Fruit
    item: RowFruit
    robot: Robot
    settings: CycleSettings
    contexts: dict[str, PlanningContext]
    outcome: HarvestOutcome
    reason: str
    ik_time_s: float
    configurations: dict[str, np.ndarray] = field(default_factory=dict)
    grasp_line: np.ndarray | None = None
    approach_angle_deg: float | None = None

    @property
    def ready(self) -> bool:
        return self.outcome == HarvestOutcome.READY

    def leg(self, name: str) -> LegProblem:
        """The leg `name` (one of `LEGS`) of a ready problem."""
        if not self.ready:
            raise InputError(f"fruit {self.fruit.name} has no legs: {self.outcome} ({self.reason})")
        c = self.configurations
        legs = {
            "approach": ("full", c["start"], c["pregrasp"]),
            "grasp": ("touch", c["pregrasp"], c["grasp"]),
            "retreat": ("carrying", c["grasp"], c["drop"]),
            "home": ("released", c["drop"], c["home"]),
        }
        if name not in legs:
            raise InputError(f"unknown leg '{name}'; the legs are {', '.join(LEGS)}")
        context, start, goal = legs[name]
        return LegProblem(name, self.contexts[context], start, goal)


def cartesian_line(context: PlanningContext, q_start: np.ndarray, start: np.ndarray, goal: np.ndarray,
                   steps: int) -> np.ndarray | None:
    """Joint path (steps + 1, dof) that moves the tool of the context's robot in a straight line from
    `start` to `goal` poses (same orientation), tracked by IK from the previous point; None if
    tracking or checking fails."""
    robot, checker = context.robot, context.planning
    path = [q_start]
    for k in range(1, steps + 1):
        target = goal.copy()
        target[:3, 3] = start[:3, 3] + (k / steps) * (goal[:3, 3] - start[:3, 3])
        result = solve_ik(robot, checker, target, path[-1], seeds=0)
        if not result.success or not checker.is_motion_valid(path[-1], result.q):
            return None
        path.append(result.q)
    return np.array(path)


def prepare_pick(robot: Robot, row: GreenhouseRow, item: RowFruit, settings: CycleSettings,
                 home: np.ndarray | None = None, start: np.ndarray | None = None) -> PickProblem:
    """The pick problem of one fruit of `row`, from the vehicle stop that serves it.

    `robot` is placed at the stop (its URDF root on the vehicle); `home` defaults to its home posture,
    `start` (where the approach begins: the previous fruit's crate posture when chaining) to `home`.
    With `ik_choice='margin'` the approach directions are tried in order and the first whose
    pre-grasp, grasp and straight line are collision-free is taken; with 'time' every direction's
    candidates are followed through and the quickest approach + retreat (`straight_motion_time`) wins.
    """
    fruit = item.fruit
    s = settings
    robot = robot.with_base_pose(row.vehicle_pose(item.stop))
    home = robot.home if home is None else np.asarray(home, dtype=float)
    start = home if start is None else np.asarray(start, dtype=float)
    touch_scene = row.scene_at(item.stop, without=(fruit.name,))
    after_cut = row.scene_after_cut(item.stop, fruit.name)  # (None: the touch scene without the fruit)
    base = PlanningContext(robot, row.scene_at(item.stop), resolution=s.resolution, padding_m=s.padding_m,
                           backend=s.backend)
    touch = base.replace(scene=touch_scene)
    contexts = {
        "full": base,                                          # the target is an obstacle too
        "touch": touch,                                        # the gripper may touch the target
        "carrying": base.replace(scene=touch_scene if after_cut is None else after_cut,
                                 attached=fruit.held(robot.tool_links), speed_scale=s.carry_scale),
        "released": touch if after_cut is None else base.replace(scene=after_cut),
    }
    rng = np.random.default_rng(s.seed)
    warm_up()  # the process's one-time costs are not the first fruit's IK
    t0 = time.perf_counter()

    def problem(outcome: HarvestOutcome, reason: str, **found: Any) -> PickProblem:
        return PickProblem(fruit, item, robot, s, contexts, outcome, reason, time.perf_counter() - t0, **found)

    failures: list[tuple[str, float, IKResult | None]] = []
    candidates = []  # (estimated approach + retreat [s], configurations, line, angle), in the order found

    def follow(angle: float, q_pre: np.ndarray, random: np.random.Generator, all_drops: bool):
        """Grasp, straight line and crate posture after the pre-grasp `q_pre`: the candidates it gives
        (added to `candidates`), or the crate's failed IKResult, or None where the grasp fails."""
        approach = approach_direction(angle)
        grasp = solve_ik(robot, contexts["carrying"].planning, fruit.grasp_pose(approach), q_pre, seeds=8, rng=random)
        if not grasp.success:
            failures.append(("grasp", angle, grasp))
            return None
        line = cartesian_line(contexts["touch"], q_pre, fruit.pregrasp_pose(approach), fruit.grasp_pose(approach),
                              s.grasp_steps)
        if line is None or not contexts["carrying"].planning.is_valid(line[-1]):
            failures.append(("grasp line", angle, None))
            return None
        drop = solve_ik(robot, contexts["carrying"].planning, row.drop_pose(item.stop), line[-1], rng=random)
        if not drop.success:
            return drop
        for q_drop in (drop.solutions if all_drops else [drop.q]):
            estimate = (straight_motion_time(robot, start, q_pre)
                        + straight_motion_time(robot, line[-1], q_drop, s.carry_scale))
            configurations = {"home": home, "start": start, "pregrasp": q_pre, "grasp": line[-1], "drop": q_drop}
            candidates.append((estimate, configurations, line, angle))
        return drop

    # the margin choice: the first direction that works, its best-margin solutions
    pre_solutions = {}  # per direction whose pre-grasp was solved: its solutions, best margin first
    for angle in s.approach_angles_deg:
        pre = solve_ik(robot, contexts["full"].planning, fruit.pregrasp_pose(approach_direction(angle)), start, rng=rng)
        if not pre.success:
            failures.append(("pre-grasp", angle, pre))
            continue
        pre_solutions[angle] = pre.solutions
        drop = follow(angle, pre.q, rng, all_drops=s.ik_choice == "time")
        if drop is not None and not drop.success:
            return problem(HarvestOutcome.NO_DROP_POSE, f"crate: {drop.message}")
        if candidates:
            break
    if s.ik_choice == "time" and candidates:
        # then every direction's other solutions (their own random starts, so the margin choice above is
        # one of the candidates whatever they find): the quickest approach + retreat wins
        extra = np.random.default_rng([s.seed, 1])
        for angle in s.approach_angles_deg:
            first = 1 if angle in pre_solutions else 0  # its best-margin solution was followed above
            if angle not in pre_solutions:
                pre = solve_ik(robot, contexts["full"].planning, fruit.pregrasp_pose(approach_direction(angle)), start,
                               rng=extra)
                pre_solutions[angle] = pre.solutions if pre.success else []
            for q_pre in pre_solutions[angle][first:TIME_CHOICE_CANDIDATES]:
                follow(angle, q_pre, extra, all_drops=True)
    if candidates:
        _, configurations, line, angle = min(candidates, key=lambda c: c[0])  # the first of equals
        return problem(HarvestOutcome.READY, "", configurations=configurations, grasp_line=line,
                       approach_angle_deg=angle)
    return problem(*_why(failures))


class HarvestOutcome(StrEnum):
    """What became of one fruit: `READY` (a pick problem with every configuration found) and then
    `HARVESTED`, or why not. The values are the rows' and figures' words."""
    READY = "ready"
    HARVESTED = "harvested"
    UNREACHABLE = "unreachable"
    COLLIDING = "colliding"
    NO_DROP_POSE = "no_drop_pose"
    PLANNING_FAILED = "planning_failed"
    TRAJECTORY_FAILED = "trajectory_failed"


def _why(failures: list[tuple[str, float, IKResult | None]]) -> tuple[HarvestOutcome, str]:
    """(outcome, reason) of a fruit for which no approach direction worked."""
    if not failures:
        return HarvestOutcome.UNREACHABLE, "no approach direction to try (approach_angles_deg is empty)"
    ik = [(stage, angle, r) for stage, angle, r in failures if r is not None]
    if ik and len(ik) == len(failures) and all(r.status.value == "unreachable" for _, _, r in ik):
        stage, _, r = ik[0]
        return HarvestOutcome.UNREACHABLE, f"{stage}: {r.message}"
    colliding = next(((st, a, r) for st, a, r in ik if r.status.value == "colliding"), None)
    if colliding is not None:
        stage, angle, r = colliding
        return HarvestOutcome.COLLIDING, f"{stage} (approach {angle:+.0f} deg): {r.message}"
    stage, angle, _ = next(f for f in failures if f[2] is None)
    return HarvestOutcome.PLANNING_FAILED, (f"grasp (approach {angle:+.0f} deg): the straight final approach "
                                            "cannot be tracked collision-free")
