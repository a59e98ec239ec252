"""One planning problem as one object: the context, start, goal, budget and seed of a plan."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._context import PlanningContext


@dataclass(frozen=True, eq=False)
class Problem:
    """What a plan is asked to solve.

    context : the robot, scene and checking policy (`PlanningContext`); start, goal : (dof,)
    configurations [rad, m]; time_limit_s : the planner's budget [s]; seed : the seed of the plan and
    of every seeded step after it (shortcutting). The planner checks start and goal itself (an
    invalid one is a status of the result, not an error here).
    """

    context: PlanningContext
    start: np.ndarray
    goal: np.ndarray
    time_limit_s: float = 10.0
    seed: int = 0

    @classmethod
    def of_scenario(cls, scenario, backend: str | None = None, time_limit_s: float = 10.0,
                    seed: int = 0) -> Problem:
        """The problem a `Scenario` states, its context built on `backend` (None: the default)."""
        context = scenario.context() if backend is None else scenario.context(backend=backend)
        return cls(context, scenario.start, scenario.goal, time_limit_s, seed)
