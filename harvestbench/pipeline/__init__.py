"""The solve pipeline: a `Problem`, a planner, then an ordered list of steps -> a `Solution`.

`solve(problem, planner, steps)` plans and runs the steps (`Simplify`, `Smooth`, `TimeParametrize`,
or a user's own: any `Step`) in order; `Solution.record()` is the benchmark trial's row of it.
"""

from ._problem import Problem
from ._solution import SIMPLIFY, SMOOTH, TRAJECTORY, Solution, StepRecord
from ._steps import Simplify, Smooth, Step, TimeParametrize, post_planning_steps, solve

__all__ = ["Problem", "SIMPLIFY", "SMOOTH", "Simplify", "Smooth", "Solution", "Step", "StepRecord", "TRAJECTORY",
           "TimeParametrize", "post_planning_steps", "solve"]
