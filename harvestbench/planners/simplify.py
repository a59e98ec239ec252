"""Path simplification with OMPL's PathSimplifier on the shared checker: a separate, timed step.

Planning time never includes it; its own time, checker work and effect (raw and simplified
length) are reported, and the simplified path is re-validated at a finer resolution like any
planner's path.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..collision import CollisionChecker
from .base import REVALIDATION_FACTOR, revalidation_checker
from .ompl_adapter import OmplProblem, forward_ompl_log, ompl_modules, seed_process
from .result import path_length

#: The simplifier checks shortcuts at the planning resolution divided by this factor: at the
#: re-validation resolution itself, because shortcuts end up touching C-obstacle boundaries and
#: graze them between checked states at any coarser step.
SHORTCUT_FACTOR = REVALIDATION_FACTOR
#: ... and against obstacles grown by this margin [m] beyond the checker's own padding, so that a
#: shortcut which touches a grown obstacle keeps this clearance from the checker's obstacles, whatever
#: resolution re-checks it later.
SHORTCUT_CLEARANCE_M = 0.005


@dataclass(frozen=True, eq=False)
class SimplifiedPath:
    """The result of `simplify_path`.

    path : (M, dof) simplified waypoints; raw_length / length : joint-space lengths before and after;
    time_s : wall time of the step; states_checked : checker work it did;
    revalidated : whether the simplified path passed the finer re-check (if not, `path` is the input).
    """

    path: np.ndarray
    raw_length: float
    length: float
    time_s: float
    states_checked: int
    revalidated: bool


def simplify_path(checker: CollisionChecker, path: np.ndarray, time_limit_s: float = 1.0,
                  seed: int = 0) -> SimplifiedPath:
    """Shortcut and reduce `path` (N, dof) with OMPL's simplifier, keeping its start and goal.

    Every shortcut it tries is checked with `checker`'s robot and scene at the re-validation
    resolution (`SHORTCUT_FACTOR`), with obstacles grown by a further `SHORTCUT_CLEARANCE_M`;
    `time_limit_s` bounds the simplifier itself. A result that fails the finer
    re-validation is discarded (the input path is returned with `revalidated=False`).
    """
    path = np.asarray(path, dtype=float)
    raw = path_length(path)
    t0 = time.perf_counter()
    if len(path) < 3:
        return SimplifiedPath(path.copy(), raw, raw, time.perf_counter() - t0, 0, True)
    _, og, _ = ompl_modules()
    seed_process(seed)
    shortcut_checker = checker.with_resolution(checker.resolution.finer(SHORTCUT_FACTOR)).with_padding(
        checker.padding_m + SHORTCUT_CLEARANCE_M)
    problem = OmplProblem(shortcut_checker)
    ompl_path = problem.to_ompl_path(path)
    og.PathSimplifier(problem.si).simplify(ompl_path, float(time_limit_s))
    simplified = problem.to_array(ompl_path)
    forward_ompl_log()
    elapsed = time.perf_counter() - t0
    states = shortcut_checker.states_checked
    simplified[0], simplified[-1] = path[0], path[-1]
    ok = revalidation_checker(checker).is_path_valid(simplified) and path_length(simplified) <= raw + 1e-9
    if not ok:
        return SimplifiedPath(path.copy(), raw, raw, elapsed, states, False)
    return SimplifiedPath(simplified, raw, path_length(simplified), elapsed, states, True)
