"""The result every planner returns: a status, a path and counters with units in their names."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

import numpy as np


class PlanStatus(str, enum.Enum):
    """How a planning call ended. Only `SOLVED` is a success.

    - solved: a path from start to goal that passed the fine re-validation
    - timeout: the time or iteration limit was reached first
    - no_solution: the search space was exhausted; no path exists at this planner's resolution
    - approximate: the planner stopped near but not at the goal (never a success)
    - invalid_start / invalid_goal: the start / goal is outside the limits or in collision
    - invalid_path: the planner returned a path that failed the fine re-validation
    - error: the planner failed (the message says how)
    - memory_limit: the planner ran out of memory (in the benchmark: its trial's memory limit)
    - crash: the process running the planner died (recorded by the benchmark's watchdog)
    """

    SOLVED = "solved"
    TIMEOUT = "timeout"
    NO_SOLUTION = "no_solution"
    APPROXIMATE = "approximate"
    INVALID_START = "invalid_start"
    INVALID_GOAL = "invalid_goal"
    INVALID_PATH = "invalid_path"
    ERROR = "error"
    MEMORY_LIMIT = "memory_limit"
    CRASH = "crash"


def path_length(path: np.ndarray) -> float:
    """Joint-space length of a path (N, dof): the sum of Euclidean segment lengths (rad and m as they are)."""
    path = np.asarray(path, dtype=float)
    if len(path) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def distinct_waypoints(path: np.ndarray) -> np.ndarray:
    """`path` (N, dof) without waypoints repeating the one before them (within 1e-9)."""
    keep = [0] + [i for i in range(1, len(path)) if np.linalg.norm(path[i] - path[i - 1]) > 1e-9]
    return path[keep]


@dataclass(frozen=True, eq=False)
class PlanResult:
    """The outcome of one `plan` call.

    Attributes
    ----------
    status : how it ended (`PlanStatus`).
    path : (N, dof) waypoints from start to goal, radians / metres; (0, dof) when there is none.
    planning_time_s : wall time of the call, validation of start and goal included.
    states_checked : configurations the shared checker evaluated during the call.
    iterations : planner iterations (A*: nodes moved to CLOSED; sampling planners: their own count).
    path_length : joint-space length of `path` (see `path_length`).
    message : a sentence for people.
    planner : the registry name; seed : the seed used.
    revalidated : whether the path passed the re-check at a finer resolution (None: no path).
    details : planner-specific extras (A*: expanded nodes, grid size, cost; the re-validation's
        `revalidation_time_s`).
    seed_took_effect : False when the call drew random numbers from a source that earlier calls in
        the process had already used (OMPL's), so that the result is not reproducible from `seed`.
    reproducible : whether the planner, with its options, gives this result again from the same
        seed (False for planners whose result depends on wall time, e.g. PRM).
    """

    status: PlanStatus
    path: np.ndarray
    planning_time_s: float
    states_checked: int
    iterations: int
    message: str
    planner: str = ""
    seed: int | None = None
    revalidated: bool | None = None
    details: dict[str, Any] = field(default_factory=dict)
    seed_took_effect: bool = True
    reproducible: bool = True

    @property
    def success(self) -> bool:
        """True only for `PlanStatus.SOLVED`."""
        return self.status is PlanStatus.SOLVED

    @property
    def path_length(self) -> float:
        return path_length(self.path)

    def __repr__(self) -> str:
        return (f"PlanResult({self.planner}: {self.status.value}, {len(self.path)} waypoints, "
                f"{self.planning_time_s:.3f} s, {self.states_checked} states, {self.iterations} iterations)")
