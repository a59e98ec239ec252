"""`CollisionChecker`: validity of configurations and motions for one robot in one scene.

Every planner in harvestbench calls this one checker, so every planner is checked alike and the
counters (`states_checked`, `check_time_s`) mean the same for all of them.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from .._errors import InputError
from .._fields import real_array
from .._limits import (MAX_ANGLE_STEP_RAD, MAX_DISTANCE_STEP_M, MAX_MOTION_STEPS, MAX_PADDING_M, MAX_REFINEMENT,
                       MIN_ANGLE_STEP_RAD, MIN_DISTANCE_STEP_M, require)
from .._robot import JOINT_LIMIT_TOLERANCE, Robot
from .._scene import AttachedObject, Scene
from ._contact import Contact
from ._fcl import FclWorld

BACKENDS = ("fcl", "fast")
#: The backend a checker, context or benchmark uses unless told otherwise.
DEFAULT_BACKEND = "fast"


@dataclass(frozen=True)
class MotionResolution:
    """Largest joint step between two checked states of a motion.

    angle_rad : for revolute joints, in radians.
    distance_m : for prismatic joints (the slide), in metres.
    A straight joint-space segment is split into the fewest equal steps for which no joint moves
    more than its step; with the defaults (0.02 rad, 0.01 m) a point 0.7 m from a revolute axis
    moves at most 14 mm between checks.
    """

    angle_rad: float = 0.02
    distance_m: float = 0.01

    def __post_init__(self) -> None:
        for name, value, low, high, unit in (
                ("angle_rad", self.angle_rad, MIN_ANGLE_STEP_RAD / MAX_REFINEMENT, MAX_ANGLE_STEP_RAD, "rad"),
                ("distance_m", self.distance_m, MIN_DISTANCE_STEP_M / MAX_REFINEMENT, MAX_DISTANCE_STEP_M, "m")):
            require(f"MotionResolution: {name}", value, low, high, unit=unit)

    def joint_steps(self, robot: Robot) -> np.ndarray:
        """Per-joint step (dof,) in the joints' own units."""
        return np.array([self.distance_m if t == "prismatic" else self.angle_rad for t in robot.joint_types])

    def finer(self, factor: float) -> "MotionResolution":
        """This resolution divided by `factor` (for re-validation)."""
        return MotionResolution(self.angle_rad / factor, self.distance_m / factor)


@lru_cache(maxsize=512)
def _bisection_order(n: int) -> tuple[int, ...]:
    """Indices 1..n in the order end, middle, quarters, ...: collisions inside a segment show early."""
    order, seen = [n], {n, 0}
    queue = [(0, n)]
    while queue:
        nxt = []
        for lo, hi in queue:
            if hi - lo < 2:
                continue
            mid = (lo + hi) // 2
            if mid not in seen:
                seen.add(mid)
                order.append(mid)
            nxt += [(lo, mid), (mid, hi)]
        queue = nxt
    return tuple(order)


class CollisionChecker:
    """Collision checking for `robot` in `scene`, optionally carrying `attached`.

    A configuration is valid when it is inside the joint limits, no link or attached object touches
    an obstacle and no non-adjacent pair of links (or the attached object and a link it may not
    touch) intersect.

    Parameters
    ----------
    robot, scene : the robot model and its static world.
    attached : an object held by the tool (checked against obstacles and links), or None.
    resolution : step between checked states of a motion (`MotionResolution`).
    backend : 'fcl' (python-fcl, the reference) or 'fast' (compiled kernels that evaluate many
        configurations per call; see `harvestbench.collision._fast`). Diagnostics (`contacts`, `clearance`,
        `explain`) always come from python-fcl.
    padding_m : grow every obstacle by this margin in metres (0: exact geometry). A padded checker
        keeps paths that far from obstacles (self-collision is not padded).
    """

    def __init__(self, robot: Robot, scene: Scene, attached: AttachedObject | None = None,
                 resolution: MotionResolution | None = None, backend: str = DEFAULT_BACKEND, padding_m: float = 0.0):
        if backend not in BACKENDS:
            raise InputError(f"CollisionChecker: backend {backend!r} is not one of {', '.join(BACKENDS)}"[:200])
        if not isinstance(robot, Robot) or not isinstance(scene, Scene):
            raise InputError(f"CollisionChecker: expected a Robot and a Scene, got {type(robot).__name__} and "
                             f"{type(scene).__name__}")
        if attached is not None and not isinstance(attached, AttachedObject):
            raise InputError(f"CollisionChecker: attached must be an AttachedObject, got {type(attached).__name__}")
        if resolution is not None and not isinstance(resolution, MotionResolution):
            raise InputError(f"CollisionChecker: resolution must be a MotionResolution, got {type(resolution).__name__}")
        self.robot = robot
        self.scene = scene
        self.attached = attached
        self.backend = backend
        self.resolution = resolution or MotionResolution()
        if not (isinstance(padding_m, (int, float)) and 0 <= padding_m <= MAX_PADDING_M):
            raise InputError(f"CollisionChecker: padding_m must be at least 0 and at most {MAX_PADDING_M:g} m, "
                             f"got {padding_m!r}")
        self.padding_m = float(padding_m)
        self._steps = self.resolution.joint_steps(robot)
        self._fcl: FclWorld | None = None
        self._fast = None
        if backend == "fast":
            from ._fast import FastWorld

            self._fast = FastWorld(robot, scene, attached, self.padding_m)
        else:
            self._fcl = FclWorld(robot, scene, attached, self.padding_m)
        self.states_checked = 0
        self.motions_checked = 0
        self.check_time_s = 0.0

    # ----------------------------------------------------------------- for compiled planners
    @property
    def compiled_world(self) -> tuple[np.ndarray, np.ndarray] | None:
        """The fast backend's packed world (F, I) that compiled code passes to the kernels
        (`collision._kernels`), or None on the python-fcl backend."""
        return None if self._fast is None else self._fast.world

    @property
    def compiled_sphere_world(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """(F, I, work) of the C block kernel (`collision._rake`) where the fast backend's world is a
        sphere model's (`_block.sphere_world`), else None; work is a template: each call or thread
        takes its own copy (`np.empty_like(work)`)."""
        if self._fast is None or self._fast.rake is None:
            return None
        rake = self._fast.rake
        return rake.F, rake.I, rake.work

    @property
    def joint_steps(self) -> np.ndarray:
        """The largest step (dof,) of each joint between checked states of a motion (rad / m)."""
        return self._steps.copy()

    def count_checks(self, states: int, motions: int, seconds: float) -> None:
        """Add the work that compiled code did with this checker's world to its counters."""
        self.states_checked += int(states)
        self.motions_checked += int(motions)
        self.check_time_s += float(seconds)

    # ----------------------------------------------------------------- counters
    def reset_counters(self) -> None:
        """Zero `states_checked`, `motions_checked` and `check_time_s`."""
        self.states_checked = 0
        self.motions_checked = 0
        self.check_time_s = 0.0

    def counters(self) -> dict[str, float]:
        """The counters as a dict: states_checked, motions_checked, check_time_s."""
        return {"states_checked": self.states_checked, "motions_checked": self.motions_checked,
                "check_time_s": self.check_time_s}

    # ----------------------------------------------------------------- states
    @property
    def batched(self) -> bool:
        """True when one call over many configurations is much cheaper than many calls (fast backend)."""
        return self._fast is not None

    @property
    def _world(self) -> FclWorld:
        if self._fcl is None:  # the fast backend asks python-fcl for diagnostics only
            self._fcl = FclWorld(self.robot, self.scene, self.attached, self.padding_m)
        return self._fcl

    def _pose(self, q: np.ndarray) -> None:
        poses, tcp = self.robot.collision_poses(q)
        if self.attached is not None:
            poses = np.concatenate([poses, (tcp @ self.attached.pose)[None]])
        self._world.set_poses(poses)

    def _valid(self, q: np.ndarray) -> bool:
        self.states_checked += 1
        if self._fast is not None:
            return self._fast.state(q)
        if not self.robot.within_limits(q):
            return False
        self._pose(q)
        return not self._world.in_collision()

    def _check(self, Q: np.ndarray, stop_at_first: bool) -> tuple[np.ndarray, int]:
        """Fast backend: validity of the rows of Q and how many were evaluated (counted as checked)."""
        valid, evaluated = self._fast.check(Q, stop_at_first)
        self.states_checked += evaluated
        return valid, evaluated

    # ----------------------------------------------------------------- checked arguments
    def configuration(self, q: np.ndarray, what: str = "configuration") -> np.ndarray:
        """`q` as a (dof,) float array of finite values, or an `InputError` that says what is wrong (numbers
        only: strings, booleans and complex values are refused, not converted)."""
        arr = real_array(q, what, InputError)
        if arr.shape != (self.robot.dof,) or not np.all(np.isfinite(arr)):
            raise InputError(f"{what} must be {self.robot.dof} finite joint values for robot '{self.robot.name}', "
                             f"got shape {arr.shape}{'' if np.all(np.isfinite(arr)) else ' with NaN or inf'}")
        return arr

    def configurations(self, Q: np.ndarray, what: str = "configurations") -> np.ndarray:
        """`Q` as an (N, dof) float array of finite values, or an `InputError` (numbers only)."""
        arr = real_array(Q, what, InputError)
        if arr.ndim != 2 or arr.shape[1] != self.robot.dof:
            raise InputError(f"{what}: expected configurations of shape (N, {self.robot.dof}) for robot "
                             f"'{self.robot.name}', got {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise InputError(f"{what}: every joint value must be finite (NaN or inf found)")
        return arr

    # ----------------------------------------------------------------- states
    def is_valid(self, q: np.ndarray) -> bool:
        """True when configuration `q` (dof,) is within limits and collision-free."""
        return self.is_valid_trusted(self.configuration(q))

    def is_valid_trusted(self, q: np.ndarray) -> bool:
        """`is_valid` for a caller that guarantees a finite (dof,) float array (the OMPL adapters): no
        argument checks on this hot path."""
        t0 = time.perf_counter()
        try:
            return self._valid(q)
        finally:
            self.check_time_s += time.perf_counter() - t0

    def is_valid_batch(self, Q: np.ndarray) -> np.ndarray:
        """Validity (N,) bool of every row of `Q` (N, dof)."""
        Q = self.configurations(Q)
        t0 = time.perf_counter()
        try:
            if self._fast is not None:
                return self._check(Q, stop_at_first=False)[0]
            return np.array([self._valid(q) for q in Q], dtype=bool)
        finally:
            self.check_time_s += time.perf_counter() - t0

    # ----------------------------------------------------------------- motions
    def motion_steps(self, q1: np.ndarray, q2: np.ndarray) -> int:
        """Number of equal steps the segment q1 -> q2 is split into at this checker's resolution
        (at most `MAX_MOTION_STEPS`: a longer motion is an `InputError`)."""
        return self._steps_of(self.configuration(q1, "q1"), self.configuration(q2, "q2"))

    def _steps_of(self, q1: np.ndarray, q2: np.ndarray) -> int:
        n = max(1, int(math.ceil(float(np.max(np.abs(q2 - q1) / self._steps)) - 1e-9)))
        if n > MAX_MOTION_STEPS:
            raise InputError(f"a motion of {n:,} steps at resolution ({self.resolution.angle_rad:g} rad, "
                             f"{self.resolution.distance_m:g} m): at most {MAX_MOTION_STEPS:,} are checked; "
                             "coarsen the resolution or split the motion")
        return n

    def _outside_limits(self, q1: np.ndarray, q2: np.ndarray) -> bool:
        """True (and one state counted) when an end of the motion is outside the joint limits: then the
        motion is invalid, and no step is taken."""
        if self.robot.within_limits(q1) and self.robot.within_limits(q2):
            return False
        self.states_checked += 1
        self.motions_checked += 1
        return True

    def is_motion_valid(self, q1: np.ndarray, q2: np.ndarray, check_end: bool = True) -> bool:
        """True when every state of the straight joint-space segment q1 -> q2 is valid.

        States are checked at `motion_steps` equal steps (q1 assumed already checked; q2 too when
        `check_end` is False), end first and then by bisection, so a collision shows after few checks.
        A motion with an end outside the joint limits is invalid at once.
        """
        return self.is_motion_valid_trusted(self.configuration(q1, "q1"), self.configuration(q2, "q2"), check_end)

    def is_motion_valid_trusted(self, q1: np.ndarray, q2: np.ndarray, check_end: bool = True) -> bool:
        """`is_motion_valid` for a caller that guarantees finite (dof,) float arrays (the OMPL adapters)."""
        if self._fast is not None:  # limits, steps and the whole motion in one compiled call
            t0 = time.perf_counter()
            valid, evaluated, n = self._fast.motion_at(q1, q2, self._steps, MAX_MOTION_STEPS, not check_end)
            self.check_time_s += time.perf_counter() - t0
            if n > MAX_MOTION_STEPS:
                self._steps_of(q1, q2)  # the error that names the motion's steps
            self.states_checked += evaluated
            self.motions_checked += 1
            return valid
        if self._outside_limits(q1, q2):
            return False
        n = self._steps_of(q1, q2)
        t0 = time.perf_counter()
        self.motions_checked += 1
        try:
            order = _bisection_order(n) if check_end else _bisection_order(n)[1:]
            return all(self._valid(q1 + (k / n) * (q2 - q1)) for k in order)
        finally:
            self.check_time_s += time.perf_counter() - t0

    def are_motions_valid(self, q1: np.ndarray, targets: np.ndarray, check_end: bool = True) -> np.ndarray:
        """Validity (M,) of the motions q1 -> targets[i] (M, dof), each checked as `is_motion_valid` does.

        The fast backend checks them all in one compiled call, each stopping at its first invalid
        state as one-by-one checks would, so that `states_checked` means the same on both backends.
        """
        q1 = self.configuration(q1, "q1")
        targets = self.configurations(targets, "targets")
        if self._fast is None:
            return np.array([self.is_motion_valid_trusted(q1, q2, check_end) for q2 in targets], dtype=bool)
        t0 = time.perf_counter()
        try:
            out = np.zeros(len(targets), dtype=bool)
            inside = [i for i, q2 in enumerate(targets) if not self._outside_limits(q1, q2)]
            if inside:
                steps = np.array([self._steps_of(q1, targets[i]) for i in inside], dtype=np.int64)
                valid, evaluated = self._fast.motions_from(q1, targets[inside], steps, not check_end)
                out[inside] = valid
                self.states_checked += int(evaluated.sum())
                self.motions_checked += len(inside)
            return out
        finally:
            self.check_time_s += time.perf_counter() - t0

    def last_valid_on_motion(self, q1: np.ndarray, q2: np.ndarray) -> tuple[bool, float]:
        """(valid, t): walk q1 -> q2 in order; t in [0, 1] is the fraction reached by the last valid state."""
        q1, q2 = self.configuration(q1, "q1"), self.configuration(q2, "q2")
        if not self.robot.within_limits(q1):
            self.states_checked += 1
            return False, 0.0
        n = self._steps_of(q1, q2)
        t0 = time.perf_counter()
        self.motions_checked += 1
        try:
            if self._fast is not None:
                ts = np.arange(1, n + 1, dtype=float)[:, None] / n
                valid, evaluated = self._check(q1 + ts * (q2 - q1), stop_at_first=True)
                return (True, 1.0) if valid[evaluated - 1] else (False, (evaluated - 1) / n)
            for k in range(1, n + 1):
                if not self._valid(q1 + (k / n) * (q2 - q1)):
                    return False, (k - 1) / n
            return True, 1.0
        finally:
            self.check_time_s += time.perf_counter() - t0

    def motion_states(self, q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
        """The states strictly between q1 and q2 that `is_motion_valid` checks, (n - 1, dof)."""
        q1, q2 = self.configuration(q1, "q1"), self.configuration(q2, "q2")
        n = self._steps_of(q1, q2)
        return q1 + (np.arange(1, n, dtype=float)[:, None] / n) * (q2 - q1)

    def variant(self, *, resolution: MotionResolution | None = None, padding_m: float | None = None,
                backend: str | None = None) -> "CollisionChecker":
        """A new checker for the same robot, scene and attached object, changing only what is given
        (the one way to derive a checker: another resolution, padding or backend)."""
        return CollisionChecker(self.robot, self.scene, self.attached,
                                self.resolution if resolution is None else resolution,
                                self.backend if backend is None else backend,
                                self.padding_m if padding_m is None else padding_m)

    def is_path_valid(self, path: np.ndarray, resolution: MotionResolution | None = None) -> bool:
        """True when the first waypoint and every segment of `path` (N, dof) are valid.

        `resolution` overrides this checker's (e.g. a finer one to re-validate a planner's path).
        """
        if resolution is not None and not isinstance(resolution, MotionResolution):
            raise InputError(f"is_path_valid: resolution must be a MotionResolution, got {type(resolution).__name__}")
        path = self.configurations(path, "path")
        if not len(path):
            raise InputError("path: expected at least one waypoint")
        if resolution is not None:
            return self.variant(resolution=resolution).is_path_valid(path)
        return self.first_invalid_segment(path) == -1

    def first_invalid_segment(self, path: np.ndarray) -> int:
        """-1 when `path` (N, dof) is valid, -2 when its first waypoint is not, else the index of its
        first invalid segment. The fast backend checks the whole path in one compiled call; both
        backends count the states that checking waypoint 0 and then each segment in turn evaluates."""
        path = self.configurations(path, "path")
        if self._fast is None or not all(self.robot.within_limits(q) for q in path):
            if not self.is_valid_trusted(path[0]):
                return -2
            return next((k for k, (a, b) in enumerate(zip(path[:-1], path[1:]))
                         if not self.is_motion_valid_trusted(a, b)), -1)
        t0 = time.perf_counter()
        try:
            steps = np.array([self._steps_of(a, b) for a, b in zip(path[:-1], path[1:])], dtype=np.int64)
            result, evaluated = self._fast.path(path, steps)
            self.states_checked += evaluated
            self.motions_checked += len(steps) if result == -1 else max(0, result + 1)
            return result
        finally:
            self.check_time_s += time.perf_counter() - t0

    # ----------------------------------------------------------------- diagnostics
    def limit_violations(self, q: np.ndarray) -> list[str]:
        """A sentence for every joint of `q` outside its limits."""
        q = self.configuration(q)
        out = []
        r = self.robot
        for i, name in enumerate(r.joint_names):
            unit = "m" if r.joint_types[i] == "prismatic" else "rad"
            if q[i] < r.lower[i] - JOINT_LIMIT_TOLERANCE:
                out.append(f"joint {name} = {q[i]:.4f} {unit} is below its lower limit {r.lower[i]:.4f} {unit}")
            elif q[i] > r.upper[i] + JOINT_LIMIT_TOLERANCE:
                out.append(f"joint {name} = {q[i]:.4f} {unit} is above its upper limit {r.upper[i]:.4f} {unit}")
        return out

    def contacts(self, q: np.ndarray) -> list[Contact]:
        """Every contact at `q`: which link (or the attached object) touches which obstacle or link."""
        self._pose(self.configuration(q))
        return self._world.contacts()

    def explain(self, q: np.ndarray) -> str:
        """Why `q` is invalid (limits, then contacts), or 'valid'."""
        q = self.configuration(q)
        problems = self.limit_violations(q) + [str(c) for c in self.contacts(q)]
        return "; ".join(problems) if problems else "valid"

    def _sphere_contact(self, q: np.ndarray) -> str:
        """Which obstacle a sphere of the sphere model touches at q (the first found), in words."""
        from ._block import sphere_touches

        arrays = self._fast.arrays
        statics = [(o.name, int(kind), tuple(float(v) for v in P.ravel()), tuple(float(v) for v in D))
                   for o, kind, P, D in zip(self.scene, arrays["s_kind"], arrays["s_pose"], arrays["s_dims"])]
        poses = self.robot.link_poses(q)
        for link, (centres, radii) in self.robot.sphere_model.links.items():
            for c, r in zip((poses[link][:3, :3] @ centres.T + poses[link][:3, 3:4]).T, radii):
                for name, kind, P, D in statics:
                    if sphere_touches(float(c[0]), float(c[1]), float(c[2]), float(r), kind, P, D):
                        return f"obstacle '{name}' with a sphere of {link} (radius {1000 * r:.0f} mm)"
        return "itself (two links' spheres touch)"

    def explain_invalid(self, q: np.ndarray) -> str:
        """Why this checker finds `q` invalid, from python-fcl: its limits and contacts; when the fast
        backend calls `q` invalid and python-fcl finds nothing, both verdicts are said."""
        q = self.configuration(q)
        why = self.explain(q)
        if why != "valid":
            return why
        if self._fast is not None and not self._fast.check(q[None])[0][0]:
            if self.robot.sphere_model is not None:
                return (f"the robot's sphere model ({Path(self.robot.sphere_model.source).name}, the fast backend's "
                        f"geometry) touches {self._sphere_contact(q)}; its meshes (python-fcl) touch nothing")
            return ("the fast backend finds a contact that python-fcl does not (a pair within floating-point "
                    "rounding of touching, counted as a contact: the fast backend never misses one)")
        return "valid for this checker too (nothing to explain)"

    def clearance(self, q: np.ndarray) -> float:
        """Smallest distance in metres from any link (or the attached object) to any obstacle; 0 in contact."""
        self._pose(self.configuration(q))
        return self._world.clearance()[0]

    def closest_obstacle(self, q: np.ndarray) -> tuple[float, str, str]:
        """(distance m, link or object name, obstacle name) of the closest pair at `q`."""
        self._pose(self.configuration(q))
        return self._world.clearance()

    def __repr__(self) -> str:
        padding = f", padding {self.padding_m:g} m" if self.padding_m else ""
        return (f"CollisionChecker({self.robot.name}, {len(self.scene)} obstacles, "
                f"attached={self.attached.name if self.attached else None}, backend={self.backend}{padding})")
