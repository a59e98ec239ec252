"""`PlanningContext`: one planning problem's robot, world, checking policy and seed contract, built once.

Every stage that checks motions receives the same immutable context, the counterpart of OMPL's
`SpaceInformation` or VAMP's (environment, settings, rng):

- planners plan against `context.planning`: obstacles grown by `padding_m`, motions checked at
  `resolution`;
- shortcuts (simplification, trajectory smoothing) are checked against `context.shortcut`: obstacles
  grown by a further `shortcut_clearance_m`, since shortcuts end up touching C-obstacle boundaries;
- every returned path and trajectory is re-validated against `context.validation`: the exact geometry
  (no padding) at `revalidation_factor` x the planning resolution.

The three checkers are built on first use and then shared. Seed contract: a planner's randomness
comes only from the `seed` given to `plan` (Python code draws from `context.rng(seed)`). OMPL's
random source is one per process and takes a seed only before its first use, so a result records
`seed_took_effect`; the benchmark runs every trial in a fresh interpreter, where it always holds.
"""

from __future__ import annotations

import dataclasses
import time
import warnings
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from ._errors import InputError
from ._fields import real_array
from ._limits import MAX_PADDING_M, MAX_REFINEMENT, MAX_SEED, MIN_SPEED_SCALE
from ._robot import Robot
from ._scene import AttachedObject, Scene
from .collision import BACKENDS, DEFAULT_BACKEND, CollisionChecker, MotionResolution

#: Shortcuts are checked against obstacles grown by this margin [m] beyond the planning padding: a
#: shortcut that touches a grown obstacle keeps this clearance from the planning obstacles, and the
#: exact re-validation at 4x the resolution accepts it (measured: every simplified path of 15 seeds
#: on paper_2dof and harvest_approach; without the margin about half failed).
SHORTCUT_CLEARANCE_M = 0.005
#: Re-validation divides the planning resolution by this factor.
REVALIDATION_FACTOR = 4.0


class ContextError(InputError):
    """A context built from parts that do not fit (another robot, bad settings)."""


@dataclass(frozen=True)
class PathCheck:
    """The outcome of `PlanningContext.validate_path`.

    valid : every check passed; problem : what failed, for people ('' when valid);
    time_s : wall time of the check; states_checked : configurations it evaluated.
    """

    valid: bool
    problem: str
    time_s: float
    states_checked: int


def same_robot(a: Robot, b: Robot) -> bool:
    """True when `a` and `b` are the same model placed at the same base pose."""
    return a is b or (a.source == b.source and a.dof == b.dof and np.array_equal(a.base_pose, b.base_pose))


@dataclass(frozen=True, eq=False)
class PlanningContext:
    """Robot, scene, carried object and checking policy of one planning problem (immutable).

    Parameters
    ----------
    robot, scene : the robot model (placed by its `base_pose`) and its static world.
    attached : the object the tool carries (checked against the world and the arm), or None.
    resolution : largest joint step between checked states of a motion (`MotionResolution`).
    padding_m : obstacles grow by this margin [m] for planning (0: exact geometry).
    backend : checker backend, 'fcl' (python-fcl, the reference) or 'fast' (compiled kernels).
    speed_scale : fraction (0, 1] of the velocity and acceleration limits for trajectories of this
        problem (a retreat carrying fruit moves slower).
    shortcut_clearance_m : extra growth [m] of the obstacles for shortcut checks.
    revalidation_factor : re-validation runs at the planning resolution divided by this (>= 1).
    """

    robot: Robot
    scene: Scene
    attached: AttachedObject | None = None
    resolution: MotionResolution = field(default_factory=MotionResolution)
    padding_m: float = 0.0
    backend: str = DEFAULT_BACKEND
    speed_scale: float = 1.0
    shortcut_clearance_m: float = SHORTCUT_CLEARANCE_M
    revalidation_factor: float = REVALIDATION_FACTOR

    def __post_init__(self) -> None:
        if not isinstance(self.robot, Robot):
            raise ContextError(f"PlanningContext: robot must be a Robot, got {type(self.robot).__name__}")
        if not isinstance(self.scene, Scene):
            raise ContextError(f"PlanningContext: scene must be a Scene, got {type(self.scene).__name__}")
        if not isinstance(self.resolution, MotionResolution):
            raise ContextError(f"PlanningContext: resolution must be a MotionResolution, got "
                               f"{type(self.resolution).__name__}")
        if self.attached is not None and not isinstance(self.attached, AttachedObject):
            raise ContextError(f"PlanningContext: attached must be an AttachedObject, got {type(self.attached).__name__}")
        if self.backend not in BACKENDS:
            raise ContextError(f"PlanningContext: backend '{self.backend}' is not one of {', '.join(BACKENDS)}")
        for name in ("padding_m", "shortcut_clearance_m"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and np.isfinite(value) and 0.0 <= value <= MAX_PADDING_M):
                raise ContextError(f"PlanningContext: {name} must be a finite number of metres in [0, "
                                   f"{MAX_PADDING_M:g}], got {value!r}")
        if not (isinstance(self.speed_scale, (int, float)) and MIN_SPEED_SCALE <= self.speed_scale <= 1.0):
            raise ContextError(f"PlanningContext: speed_scale must be in [{MIN_SPEED_SCALE:g}, 1], got "
                               f"{self.speed_scale!r}")
        if not (isinstance(self.revalidation_factor, (int, float)) and 1.0 <= self.revalidation_factor <= MAX_REFINEMENT):
            raise ContextError(f"PlanningContext: revalidation_factor must be in [1, {MAX_REFINEMENT:g}], got "
                               f"{self.revalidation_factor!r}")

    # ----------------------------------------------------------------- construction
    @classmethod
    def from_checker(cls, checker: CollisionChecker, **settings: Any) -> "PlanningContext":
        """The context whose planning checker is `checker` itself (its counters are the planner's).

        settings : other fields (`speed_scale`, `shortcut_clearance_m`, `revalidation_factor`).
        """
        if not isinstance(checker, CollisionChecker):
            raise ContextError(f"expected a CollisionChecker, got {type(checker).__name__}")
        context = cls(checker.robot, checker.scene, checker.attached, checker.resolution, checker.padding_m,
                      checker.backend, **settings)
        context.__dict__["planning"] = checker  # the cached property, filled with the given checker
        return context

    def replace(self, **changes: Any) -> "PlanningContext":
        """A new context with `changes` applied; its checkers are built anew when first used."""
        return dataclasses.replace(self, **changes)

    # ----------------------------------------------------------------- the three checkers
    @cached_property
    def planning(self) -> CollisionChecker:
        """The checker planners use: obstacles grown by `padding_m`, motions at `resolution`."""
        return CollisionChecker(self.robot, self.scene, self.attached, self.resolution, self.backend, self.padding_m)

    @cached_property
    def shortcut(self) -> CollisionChecker:
        """The checker of shortcuts: obstacles grown by `padding_m + shortcut_clearance_m`."""
        return self.planning.variant(padding_m=self.padding_m + self.shortcut_clearance_m)

    @cached_property
    def validation(self) -> CollisionChecker:
        """The checker of re-validation: exact geometry at `resolution / revalidation_factor`."""
        return self.planning.variant(resolution=self.resolution.finer(self.revalidation_factor), padding_m=0.0)

    # ----------------------------------------------------------------- the seed contract
    @staticmethod
    def rng(seed: int) -> np.random.Generator:
        """The random generator of a planning call with `seed` (a non-negative integer; 0 is a seed)."""
        return np.random.default_rng(check_seed(seed))

    # ----------------------------------------------------------------- helpers every stage uses
    @property
    def dof(self) -> int:
        return self.robot.dof

    def configuration(self, q: Any, what: str = "configuration") -> np.ndarray:
        """`q` as a (dof,) float array of finite values, or an `InputError` that names `what`."""
        return self.planning.configuration(q, what)

    def validate_path(self, path: np.ndarray, start: np.ndarray | None = None,
                      goal: np.ndarray | None = None) -> PathCheck:
        """Re-validate `path` (N, dof): its ends at `start` / `goal` (when given), its first state and
        every segment against the exact geometry at the fine resolution (`validation`)."""
        t0 = time.perf_counter()
        fine = self.validation
        before = fine.states_checked
        try:
            path = real_array(path, "the path", InputError)
        except InputError as exc:  # not an array of numbers: nothing to check
            return PathCheck(False, str(exc), time.perf_counter() - t0, 0)
        problem = ""
        if path.ndim != 2 or path.shape[1] != self.dof or len(path) == 0:
            problem = f"expected a path of shape (N, {self.dof}), got {path.shape}"
        elif not np.all(np.isfinite(path)):
            problem = "the path holds NaN or infinite values"
        elif start is not None and not _same_configuration(path[0], start):
            problem = "the path does not begin at the start"
        elif goal is not None and not _same_configuration(path[-1], goal):
            problem = "the path does not end at the goal"
        else:
            bad = fine.first_invalid_segment(path)  # one compiled call on the fast backend
            if bad == -2:
                problem = f"its first state is invalid ({fine.explain_invalid(path[0])})"
            elif bad >= 0:
                a, b = path[bad], path[bad + 1]
                _, t = fine.last_valid_on_motion(a, b)
                q = a + min(1.0, t + 1.0 / fine.motion_steps(a, b)) * (b - a)
                problem = f"segment {bad} collides ({fine.explain_invalid(q)})"
        return PathCheck(not problem, problem, time.perf_counter() - t0, fine.states_checked - before)

    def __repr__(self) -> str:
        padding = f", padding {self.padding_m:g} m" if self.padding_m else ""
        carried = f", carrying {self.attached.name}" if self.attached else ""
        return (f"PlanningContext({self.robot.name}, {len(self.scene)} obstacles{carried}, backend={self.backend}"
                f"{padding})")


def _same_configuration(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two (dof,) configurations agree on every joint as `np.allclose(a, b, atol=1e-9)` has it
    (without its overhead, which on the fast backend is a tenth of a re-validation)."""
    b = np.asarray(b, dtype=float)
    return bool(np.all(np.abs(a - b) <= 1e-9 + 1e-5 * np.abs(b)))


def check_seed(seed: Any) -> int:
    """`seed` as an int, or an `InputError`: seeds are integers in [0, MAX_SEED] (0 is a seed)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= MAX_SEED:
        raise InputError(f"seeds are non-negative integers of at most {MAX_SEED}, got {seed!r}"[:160])
    return int(seed)


def as_context(target: "PlanningContext | Robot | CollisionChecker", checker: CollisionChecker | None = None,
               what: str = "") -> PlanningContext:
    """The planning context of `target`. The one argument shape of the entry points (`make_planner`,
    `simplify_path`, `time_parametrize`) is a `PlanningContext`; a checker (its context) or a robot and
    its checker still work for now, with a `DeprecationWarning` (`PlanningContext.from_checker(checker)`
    is the context they stand for).

    A robot and a checker must belong together (same model, same base pose); otherwise a
    `ContextError` says which robot the checker was built for.
    """
    prefix = f"{what}: " if what else ""
    if isinstance(target, PlanningContext):
        if checker is not None and checker is not target.planning:
            raise ContextError(f"{prefix}give a PlanningContext or a robot and its checker, not both")
        return target
    if isinstance(target, CollisionChecker):
        _deprecated_shape(prefix, "a CollisionChecker")
        return PlanningContext.from_checker(target)
    if isinstance(target, Robot):
        if checker is None:
            raise ContextError(f"{prefix}a robot needs its collision checker (or pass a PlanningContext)")
        if not same_robot(target, checker.robot):
            raise ContextError(f"{prefix}the checker was built for robot '{checker.robot.name}' "
                               f"({checker.robot.source}), not for robot '{target.name}' ({target.source})"
                               + (" at another base pose" if target.source == checker.robot.source else ""))
        _deprecated_shape(prefix, "a robot and its checker")
        return PlanningContext.from_checker(checker)
    raise ContextError(f"{prefix}expected a PlanningContext, a CollisionChecker or a Robot, got {type(target).__name__}")


def _deprecated_shape(prefix: str, given: str) -> None:
    warnings.warn(f"{prefix}{given} in place of a PlanningContext is deprecated: pass "
                  "PlanningContext.from_checker(checker) (or scenario.context())", DeprecationWarning, stacklevel=4)