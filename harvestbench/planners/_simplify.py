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
from ._base import revalidation_checker
from ._ompl_adapter import OmplProblem, forward_ompl_log, ompl_modules, seed_process
from ._result import path_length

#: Shortcuts end up touching C-obstacle boundaries and would graze them between checked states, so
#: the simplifier checks them against obstacles grown by this margin [m] beyond the checker's own
#: padding: a shortcut that touches a grown obstacle keeps this clearance from the checker's
#: obstacles, and the exact re-validation at 4x the resolution accepts it (measured: every simplified
#: path of 15 seeds on paper_2dof and harvest_approach; without the margin about half failed).
SHORTCUT_CLEARANCE_M = 0.005
#: Shortcuts are checked at the planning resolution divided by this factor.
SHORTCUT_FACTOR = 1.0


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
                  seed: int = 0, method: str = "shortcut") -> SimplifiedPath:
    """Shortcut and reduce `path` (N, dof) with OMPL's simplifier, keeping its start and goal.

    method : 'shortcut' (OMPL's reduceVertices, ropeShortcutPath, reduceVertices: fast, and shorter
    paths than the full pipeline on the harvest scenes) or 'full' (OMPL's `simplify` with its
    B-spline smoothing, bounded by `time_limit_s`).

    Every shortcut it tries is checked with `checker`'s robot and scene, obstacles grown by a further
    `SHORTCUT_CLEARANCE_M`. A result that fails the finer
    re-validation is discarded (the input path is returned with `revalidated=False`).
    """
    path = np.asarray(path, dtype=float)
    raw = path_length(path)
    t0 = time.perf_counter()
    if len(path) < 3:
        return SimplifiedPath(path.copy(), raw, raw, time.perf_counter() - t0, 0, True)
    _, og, _ = ompl_modules()
    seed_process(seed)
    shortcut_checker = checker.variant(resolution=checker.resolution.finer(SHORTCUT_FACTOR),
                                       padding_m=checker.padding_m + SHORTCUT_CLEARANCE_M)
    problem = OmplProblem(shortcut_checker)
    ompl_path = problem.to_ompl_path(path)
    simplifier = og.PathSimplifier(problem.si)
    if method == "full":
        simplifier.simplify(ompl_path, float(time_limit_s))
    elif method == "shortcut":
        simplifier.reduceVertices(ompl_path)
        simplifier.ropeShortcutPath(ompl_path)
        simplifier.reduceVertices(ompl_path)
    else:
        raise ValueError(f"simplify_path: method must be 'shortcut' or 'full', got '{method}'")
    simplified = problem.to_array(ompl_path)
    forward_ompl_log()
    elapsed = time.perf_counter() - t0
    states = shortcut_checker.states_checked
    simplified[0], simplified[-1] = path[0], path[-1]
    ok = revalidation_checker(checker).is_path_valid(simplified) and path_length(simplified) <= raw + 1e-9
    if not ok:
        return SimplifiedPath(path.copy(), raw, raw, elapsed, states, False)
    return SimplifiedPath(simplified, raw, path_length(simplified), elapsed, states, True)
