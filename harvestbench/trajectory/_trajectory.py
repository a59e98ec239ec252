"""`Trajectory`: a time-parametrised joint motion, with the checks it passed or failed."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Callable

import numpy as np


class TrajectoryStatus(str, enum.Enum):
    """How time parametrisation ended. Only `OK` is a success.

    - ok: within the limits (up to the documented tolerance) and collision-free on a fine grid
    - collision: the sampled motion touches an obstacle or itself
    - limits_exceeded: a velocity or acceleration exceeds its limit by more than the tolerance
    - failed: no parametrisation could be computed (the message says why)
    """

    OK = "ok"
    COLLISION = "collision"
    LIMITS_EXCEEDED = "limits_exceeded"
    FAILED = "failed"


#: Evaluates (positions, velocities, accelerations), each (T, dof), at times (T,) in seconds.
Evaluator = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A joint trajectory, sampled and continuous.

    Attributes
    ----------
    times : (T,) seconds from 0 to `duration`, the sampling grid.
    positions, velocities, accelerations : (T, dof) in rad, rad/s, rad/s^2 (m, m/s, m/s^2 for
        prismatic joints) at `times`.
    path : (N, dof) the geometric path that was parametrised (repeated waypoints dropped).
    velocity_limit, acceleration_limit : (dof,) the limits it was parametrised against (scaled).
    max_velocity_fraction, max_acceleration_fraction : the largest |velocity| / limit and
        |acceleration| / limit over all joints on a fine check grid.
    collision_free : result of the fine collision re-check of the sampled motion (None: no checker).
    status : `TrajectoryStatus`; method : 'toppra_spline', 'polyline' or 'rest'; message : for people.
    compute_time_s : time spent parametrising and checking (smoothing is a step of its own before it,
        `harvestbench.pipeline.Smooth`).
    """

    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    path: np.ndarray
    velocity_limit: np.ndarray
    acceleration_limit: np.ndarray
    max_velocity_fraction: float
    max_acceleration_fraction: float
    collision_free: bool | None
    status: TrajectoryStatus
    method: str
    message: str = ""
    compute_time_s: float = 0.0
    details: dict = field(default_factory=dict)
    _evaluate: Evaluator | None = field(default=None, repr=False)

    @property
    def duration(self) -> float:
        """Duration in seconds."""
        return float(self.times[-1]) if len(self.times) else 0.0

    @property
    def success(self) -> bool:
        return self.status is TrajectoryStatus.OK

    def sample(self, t: float | np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(positions, velocities, accelerations) at time(s) `t` (clipped to [0, duration]).

        A scalar `t` gives (dof,) arrays; an array of T times gives (T, dof) arrays.
        """
        scalar = np.ndim(t) == 0
        ts = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        if self._evaluate is None or self.duration == 0.0:
            q = np.repeat(self.positions[:1], len(ts), axis=0)
            q, qd, qdd = q, np.zeros_like(q), np.zeros_like(q)
        else:
            q, qd, qdd = self._evaluate(ts)
        return (q[0], qd[0], qdd[0]) if scalar else (q, qd, qdd)

    def __repr__(self) -> str:
        return (f"Trajectory({self.status.value}, {self.method}, {self.duration:.3f} s, "
                f"v {self.max_velocity_fraction:.2f}, a {self.max_acceleration_fraction:.2f} of limits, "
                f"collision_free={self.collision_free})")
