"""Time-optimal parametrisation of a checked path under joint velocity and acceleration limits.

The path is a polyline of waypoints that the shared checker validated segment by segment. The
trajectory must stay on it closely enough to stay collision-free, so:

1. the polyline is densified (a waypoint every `densify_step` of joint-space length) and a cubic
   spline through the dense points is parametrised with TOPPRA; dense knots keep the spline within
   a small fraction of the spacing of the polyline, corners included;
2. the result is re-checked: limits on a fine time grid, collisions of the sampled motion against
   the exact geometry at 4x the planning resolution (the context's validation checker). A spline
   that fails is retried with denser knots and a stricter limit margin, and as a last resort the
   polyline itself is followed exactly, stopping at every corner (time-optimal trapezoidal profiles
   per straight segment): the `ATTEMPTS`, in order;
3. whatever is returned says what it passed: a trajectory that collides or exceeds its limits is
   never a success.

Limits: TOPPRA enforces them at its grid points only, so it plans against `LIMIT_MARGIN` of each
limit and the check accepts up to `LIMIT_TOLERANCE` over the full limit between grid points.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import numpy as np

from ..collision import CollisionChecker
from .._context import PlanningContext, as_context
from .._errors import InputError
from .._fields import real_array
from .._limits import MAX_TIME_LIMIT_S, MIN_SPEED_SCALE, require
from .._warm import warm_up
from ..planners._result import distinct_waypoints, path_length
from .._robot import Robot
from ._trajectory import Trajectory, TrajectoryStatus

log = logging.getLogger(__name__)

#: TOPPRA plans against this fraction of each limit.
LIMIT_MARGIN = 0.95
#: A trajectory may exceed a limit by this fraction between TOPPRA's grid points.
LIMIT_TOLERANCE = 0.01
#: The most samples a trajectory holds (sample_dt is raised for a longer one by the caller).
MAX_SAMPLES = 2_000_000


class TrajectoryError(InputError):
    """A path that cannot be parametrised at all (wrong shape, not finite) or bad limit scales."""


def _clean_path(robot: Robot, path: np.ndarray) -> np.ndarray:
    path = real_array(path, "time_parametrize: path", TrajectoryError)
    if path.ndim != 2 or path.shape[1] != robot.dof or len(path) == 0:
        raise TrajectoryError(f"time_parametrize: expected a path of shape (N, {robot.dof}) with N >= 1, "
                              f"got {path.shape}")
    if not np.all(np.isfinite(path)):
        raise TrajectoryError("time_parametrize: the path contains NaN or infinite values")
    return distinct_waypoints(path)


def densify(path: np.ndarray, step: float) -> np.ndarray:
    """The polyline `path` (N, dof) with extra points so that no two are more than `step` apart."""
    out = [path[0]]
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        out.extend(a + (k / n) * (b - a) for k in range(1, n + 1))
    return np.array(out)


def _toppra_spline(path: np.ndarray, vmax: np.ndarray, amax: np.ndarray, per_interval: int = 4):
    import toppra as ta
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    s /= s[-1]
    geometric = ta.SplineInterpolator(s, path)
    constraints = [constraint.JointVelocityConstraint(np.stack([-vmax, vmax], axis=1)),
                   constraint.JointAccelerationConstraint(np.stack([-amax, amax], axis=1))]
    # grid points on every knot and `per_interval` between: the constraints hold where the spline's
    # curvature changes
    grid = np.unique(np.concatenate([np.linspace(a, b, per_interval + 1) for a, b in zip(s[:-1], s[1:])]))
    instance = algo.TOPPRA(constraints, geometric, gridpoints=grid, parametrizer="ParametrizeConstAccel")
    parametrized = instance.compute_trajectory(0.0, 0.0)
    if parametrized is None:
        return None, 0.0

    def evaluate(ts: np.ndarray):
        return parametrized(ts), parametrized(ts, 1), parametrized(ts, 2)

    return evaluate, float(parametrized.duration)


def _polyline(path: np.ndarray, vmax: np.ndarray, amax: np.ndarray):
    """Rest-to-rest time-optimal trapezoidal profile along each straight segment."""
    segments, starts, t = [], [], 0.0
    for a, b in zip(path[:-1], path[1:]):
        d = b - a
        moving = np.abs(d) > 0
        v = float(np.min(vmax[moving] / np.abs(d[moving])))  # path parameter per second
        acc = float(np.min(amax[moving] / np.abs(d[moving])))
        if v * v / acc >= 1.0:  # triangular: the top speed is never reached
            ta_ = np.sqrt(1.0 / acc)
            v, cruise = acc * ta_, 0.0
        else:
            ta_, cruise = v / acc, 1.0 / v - v / acc
        segments.append((a, d, v, acc, ta_, cruise))
        starts.append(t)
        t += 2 * ta_ + cruise
    starts.append(t)

    def evaluate(ts: np.ndarray):
        q = np.empty((len(ts), path.shape[1]))
        qd, qdd = np.empty_like(q), np.empty_like(q)
        for k, tk in enumerate(ts):
            i = min(np.searchsorted(starts, tk, side="right") - 1, len(segments) - 1)
            a, d, v, acc, ta_, cruise = segments[i]
            tau = tk - starts[i]
            if tau < ta_:
                s, sd, sdd = 0.5 * acc * tau ** 2, acc * tau, acc
            elif tau < ta_ + cruise:
                s, sd, sdd = 0.5 * acc * ta_ ** 2 + v * (tau - ta_), v, 0.0
            else:
                r = max(0.0, 2 * ta_ + cruise - tau)
                s, sd, sdd = 1.0 - 0.5 * acc * r ** 2, acc * r, -acc
            q[k], qd[k], qdd[k] = a + s * d, sd * d, sdd * d
        return q, qd, qdd

    return evaluate, t


@dataclass(frozen=True)
class Attempt:
    """One way to parametrise a path: TOPPRA on a spline with knots every `knot_step_factor` x the
    densify step against `limit_margin` of the limits, or (`knot_step_factor` None) the polyline."""

    name: str
    knot_step_factor: float | None
    limit_margin: float


#: What `method='auto'` tries, in order, until one passes the limit and collision checks.
ATTEMPTS = (
    Attempt("toppra_spline", 1.0, LIMIT_MARGIN),
    Attempt("toppra_spline", 0.5, 0.85),      # denser knots hug the polyline closer
    Attempt("toppra_spline", 0.25, 0.75),
    Attempt("polyline", None, 1.0),           # exact: rest-to-rest along every straight segment
)


def time_parametrize(context: PlanningContext | Robot, path: np.ndarray, checker: CollisionChecker | None = None, *,
                     velocity_scale: float | None = None, acceleration_scale: float | None = None,
                     sample_dt: float = 0.01, densify_step: float = 0.05, method: str = "auto") -> Trajectory:
    """Time-optimal trajectory along `path` (N, dof) under the robot's velocity and acceleration limits.

    Parameters
    ----------
    context : the problem's `PlanningContext`: limits come from its robot, the sampled motion is
        re-checked with `context.validation` (exact geometry, fine resolution). A bare `Robot` (with
        or without the `checker` built for it) also works; without a checker `collision_free` is None.
    path : waypoints (N, dof), rad / m; repeated waypoints are dropped; one distinct waypoint gives a
        zero-duration trajectory at rest.
    velocity_scale, acceleration_scale : fractions (0, 1] of the limits (default: the context's
        `speed_scale`, 1 for a bare robot), e.g. a slower retreat with fruit.
    sample_dt : spacing of the returned samples [s]. densify_step : knot spacing of the spline
        (joint-space length). method : 'auto' (the `ATTEMPTS` in order), 'spline' or 'polyline'.

    It only parametrises: to shortcut a path first, run `harvestbench.solve`'s `Smooth` step (or
    `simplify_path`) before it.
    """
    warm_up()  # importing toppra (1-3 s, once per process) is not this call's computation
    ctx = None if isinstance(context, Robot) and checker is None else as_context(context, checker, "time_parametrize")
    if ctx is not None:
        ctx.validation  # made (once per context) before the clock, as `solve` does
    t0 = time.perf_counter()
    robot = context if ctx is None else ctx.robot
    default_scale = 1.0 if ctx is None else ctx.speed_scale
    velocity_scale = default_scale if velocity_scale is None else velocity_scale
    acceleration_scale = default_scale if acceleration_scale is None else acceleration_scale
    for name, value in (("velocity_scale", velocity_scale), ("acceleration_scale", acceleration_scale)):
        require(f"time_parametrize: {name}", value, MIN_SPEED_SCALE, 1.0, error=TrajectoryError)
    if method not in ("auto", "spline", "polyline"):
        raise TrajectoryError(f"time_parametrize: method must be auto, spline or polyline, got {method!r}"[:120])
    for name, value, unit in (("sample_dt", sample_dt, "s"), ("densify_step", densify_step, "")):
        require(f"time_parametrize: {name}", value, 1e-4, 10.0, unit=unit, error=TrajectoryError)
    path = _clean_path(robot, path)
    vlim = robot.velocity * velocity_scale
    alim = robot.acceleration * acceleration_scale
    details: dict = {"path_length": path_length(path)}
    fine = None if ctx is None else ctx.validation

    if len(path) == 1:
        q = path[:1]
        free = None if fine is None else fine.is_valid(q[0])
        return _finish(q, vlim, alim, np.zeros(1), q, np.zeros_like(q), np.zeros_like(q), None, free, "rest",
                       "a single configuration: at rest, zero duration", t0, details)

    attempts = [a for a in ATTEMPTS if method == "auto" or (method == "spline") == (a.knot_step_factor is not None)]
    last = None
    for attempt in attempts:
        if attempt.knot_step_factor is not None:
            knot_step = densify_step * attempt.knot_step_factor
            evaluate, duration = _toppra_spline(densify(path, knot_step), vlim * attempt.limit_margin,
                                                alim * attempt.limit_margin)
            if evaluate is None:
                last = ("failed", attempt.name, "TOPPRA found no feasible parametrisation")
                continue
        else:
            knot_step = None
            evaluate, duration = _polyline(path, vlim, alim)
        times = _time_grid(duration, sample_dt)
        q, qd, qdd = evaluate(times)
        q[0], q[-1] = path[0], path[-1]
        check_t = _time_grid(duration, min(sample_dt, duration / 2000.0) if duration > 0 else sample_dt)
        _, cqd, cqdd = evaluate(check_t)
        v_frac = float(np.max(np.abs(cqd) / vlim))
        a_frac = float(np.max(np.abs(cqdd) / alim))
        free = None if fine is None else fine.is_path_valid(q)
        details.setdefault("attempts", []).append(
            {"method": attempt.name, "knot_step": knot_step, "limit_margin": attempt.limit_margin,
             "duration_s": duration, "velocity_fraction": v_frac, "acceleration_fraction": a_frac,
             "collision_free": free})
        within = v_frac <= 1.0 + LIMIT_TOLERANCE and a_frac <= 1.0 + LIMIT_TOLERANCE
        if within and free is not False:
            return _finish(path, vlim, alim, times, q, qd, qdd, evaluate, free, attempt.name,
                           f"{attempt.name}: {duration:.3f} s", t0, details, v_frac, a_frac)
        last = (attempt.name, times, q, qd, qdd, evaluate, free, v_frac, a_frac)
    if last is None or last[0] == "failed":
        message = last[2] if last else "no method was tried"
        q = path[:1]
        return _finish(path, vlim, alim, np.zeros(1), q, np.zeros_like(q), np.zeros_like(q), None, None,
                       "none", message, t0, details, status=TrajectoryStatus.FAILED)
    kind, times, q, qd, qdd, evaluate, free, v_frac, a_frac = last
    return _finish(path, vlim, alim, times, q, qd, qdd, evaluate, free, kind,
                   f"{kind}: every attempt failed its checks", t0, details, v_frac, a_frac)


def _time_grid(duration: float, dt: float) -> np.ndarray:
    if not np.isfinite(duration) or duration > MAX_TIME_LIMIT_S:
        raise TrajectoryError(f"time_parametrize: the trajectory would last {duration:g} s, more than "
                              f"{MAX_TIME_LIMIT_S:g} s")
    n = max(2, int(np.ceil(duration / dt)) + 1)
    if n > MAX_SAMPLES:
        raise TrajectoryError(f"time_parametrize: a {duration:.1f} s trajectory sampled every {dt:g} s would hold "
                              f"{n:,} samples, more than {MAX_SAMPLES:,}; raise sample_dt")
    return np.linspace(0.0, duration, n)


def _finish(path, vlim, alim, times, q, qd, qdd, evaluate, free, method, message, t0, details,
            v_frac: float = 0.0, a_frac: float = 0.0, status: TrajectoryStatus | None = None) -> Trajectory:
    if status is None:
        if free is False:
            status = TrajectoryStatus.COLLISION
        elif v_frac > 1.0 + LIMIT_TOLERANCE or a_frac > 1.0 + LIMIT_TOLERANCE:
            status = TrajectoryStatus.LIMITS_EXCEEDED
        else:
            status = TrajectoryStatus.OK
    trajectory = Trajectory(times=times, positions=q, velocities=qd, accelerations=qdd, path=path,
                            velocity_limit=vlim, acceleration_limit=alim, max_velocity_fraction=v_frac,
                            max_acceleration_fraction=a_frac, collision_free=free, status=status, method=method,
                            message=message, compute_time_s=time.perf_counter() - t0, details=details,
                            _evaluate=evaluate)
    log.debug("%s", trajectory)
    return trajectory
