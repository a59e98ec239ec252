"""Collision-free inverse kinematics for a (redundant) chain: damped least squares from several seeds.

Each seed (the current configuration first, then seeded random ones) is driven by damped
least-squares steps on the tool's pose error, clamped to the joint limits. Converged solutions are
sorted by a documented criterion: collision-free first; then the largest joint-limit margin (room
for fine motion, as the paper asks) traded against the distance from the current configuration:

    score = min_j margin_j - CLOSENESS_WEIGHT * |q - q_current| / |upper - lower|

where margin_j is the distance of joint j to its nearer limit as a fraction of its range.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from .._context import same_robot
from ..collision import CollisionChecker, Contact
from .._errors import InputError
from .._fields import real_array
from .._limits import require
from .._robot import Robot

#: Position tolerance of a solution [m] and orientation tolerance [rad].
POSITION_TOLERANCE_M = 1e-3
ORIENTATION_TOLERANCE_RAD = 1e-2
#: Weight of closeness to the current configuration against joint-limit margin in the score.
CLOSENESS_WEIGHT = 0.5


class IKStatus(str, enum.Enum):
    """solved; unreachable (no seed reached the pose); colliding (every solution collides)."""

    SOLVED = "solved"
    UNREACHABLE = "unreachable"
    COLLIDING = "colliding"


@dataclass(frozen=True, eq=False)
class IKResult:
    """The chosen solution `q` (None unless solved), its pose errors, and why not when it failed.

    position_error_m / orientation_error_rad : of the chosen (or best) configuration.
    solutions : converged, collision-free configurations found, best first.
    contacts : for `colliding`, what the best colliding solution touches.
    """

    status: IKStatus
    q: np.ndarray | None
    position_error_m: float
    orientation_error_rad: float
    message: str
    solutions: list[np.ndarray] = field(default_factory=list)
    contacts: list[Contact] = field(default_factory=list)

    @property
    def success(self) -> bool:
        return self.status is IKStatus.SOLVED


def _score(robot: Robot, q: np.ndarray, q_current: np.ndarray) -> float:
    span = robot.upper - robot.lower
    margin = float(np.min(np.minimum(q - robot.lower, robot.upper - q) / span))
    return margin - CLOSENESS_WEIGHT * float(np.linalg.norm((q - q_current) / span)) / np.sqrt(robot.dof)


def _pose_error(robot: Robot, q: np.ndarray, target: "pin.SE3") -> np.ndarray:
    """Twist (6,) from the tool pose at `q` to `target`, in the tool frame (linear, angular)."""
    return pin.log6(pin.SE3(robot.tcp_pose(q)).actInv(target)).vector


def _errors(robot: Robot, q: np.ndarray, target: "pin.SE3") -> tuple[float, float]:
    """(position error m, orientation error rad) of the tool at `q` against `target`."""
    M = robot.tcp_pose(q)
    return (float(np.linalg.norm(M[:3, 3] - target.translation)),
            float(np.linalg.norm(pin.log3(M[:3, :3].T @ target.rotation))))


def _descend(robot: Robot, target: "pin.SE3", q: np.ndarray, iterations: int) -> tuple[np.ndarray, float, float]:
    for _ in range(iterations):
        err = _pose_error(robot, q, target)
        if np.linalg.norm(err[:3]) < POSITION_TOLERANCE_M / 4 and np.linalg.norm(err[3:]) < ORIENTATION_TOLERANCE_RAD / 4:
            break
        J = robot.tcp_jacobian(q)
        dq = J.T @ np.linalg.solve(J @ J.T + 1e-4 * np.eye(6), err)
        q = np.clip(q + 0.7 * dq, robot.lower, robot.upper)
    return (q, *_errors(robot, q, target))


def solve_ik(robot: Robot, checker: CollisionChecker, target: np.ndarray, q_current: np.ndarray | None = None,
             seeds: int = 24, rng: np.random.Generator | None = None, iterations: int = 150) -> IKResult:
    """A collision-free configuration that puts the tool-centre point at `target` (4, 4 world pose).

    q_current : the configuration to stay close to (and the first seed); default the robot's home.
    seeds : random seeds tried after it, drawn from `rng` (default: `numpy.random.default_rng(0)`).
    """
    require("solve_ik: seeds", seeds, 0, 10_000, integer=True)
    require("solve_ik: iterations", iterations, 1, 100_000, integer=True)
    if not same_robot(robot, checker.robot):
        raise InputError(f"solve_ik: the checker was built for robot '{checker.robot.name}', not for '{robot.name}'"
                         + (" at another base pose" if robot.source == checker.robot.source else ""))
    if rng is not None and not isinstance(rng, np.random.Generator):
        raise InputError(f"solve_ik: rng must be a numpy.random.Generator, got {type(rng).__name__}")
    rng = rng if rng is not None else np.random.default_rng(0)
    q_current = robot.home if q_current is None else checker.configuration(q_current, "solve_ik: q_current")
    target = real_array(target, "solve_ik: target", InputError)
    if target.shape != (4, 4) or not np.all(np.isfinite(target)):
        raise InputError(f"solve_ik: target must be a finite (4, 4) pose, got shape {target.shape}")
    target_se3 = pin.SE3(target)
    starts = [q_current] + list(robot.random_configurations(seeds, rng))
    valid, colliding = [], []
    best = (np.inf, np.inf, None)
    for q0 in starts:
        q, pos_err, rot_err = _descend(robot, target_se3, np.clip(q0, robot.lower, robot.upper), iterations)
        if pos_err + rot_err < best[0] + best[1]:
            best = (pos_err, rot_err, q)
        if pos_err > POSITION_TOLERANCE_M or rot_err > ORIENTATION_TOLERANCE_RAD:
            continue
        (valid if checker.is_valid(q) else colliding).append(q)
    if valid:
        valid.sort(key=lambda q: -_score(robot, q, q_current))
        q = valid[0]
        pos_err, rot_err = _errors(robot, q, target_se3)
        return IKResult(IKStatus.SOLVED, q, pos_err, rot_err,
                        f"{len(valid)} collision-free solutions of {len(starts)} seeds", valid)
    if colliding:
        colliding.sort(key=lambda q: -_score(robot, q, q_current))
        contacts = checker.contacts(colliding[0])
        touched = ", ".join(sorted({str(c) for c in contacts})) or checker.explain(colliding[0])
        return IKResult(IKStatus.COLLIDING, None, best[0], best[1],
                        f"the pose is reachable but all {len(colliding)} solutions collide ({touched})",
                        contacts=contacts)
    return IKResult(IKStatus.UNREACHABLE, None, best[0], best[1],
                    f"out of reach: the best of {len(starts)} seeds stays {1000 * best[0]:.0f} mm and "
                    f"{np.degrees(best[1]):.1f} deg from the pose")
