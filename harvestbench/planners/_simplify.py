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
from .._context import PlanningContext, as_context
from .._errors import InputError
from .._limits import MAX_TIME_LIMIT_S, require
from .._warm import warm_up
from ._ompl_adapter import OmplProblem, forward_ompl_log, note_random_use, ompl_modules, seed_process
from ._result import path_length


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


def simplify_path(context: PlanningContext | CollisionChecker, path: np.ndarray, time_limit_s: float = 1.0,
                  seed: int = 0, method: str = "shortcut") -> SimplifiedPath:
    """Shortcut and reduce `path` (N, dof) with OMPL's simplifier, keeping its start and goal.

    context : the problem's `PlanningContext` (or its planning checker): shortcuts are checked with
    `context.shortcut` (obstacles grown by a further `shortcut_clearance_m`, since shortcuts end up
    touching C-obstacle boundaries), and the result is re-validated with `context.validate_path`; a
    result that fails is discarded (the input path is returned with `revalidated=False`).
    method : 'shortcut' (OMPL's reduceVertices, ropeShortcutPath, reduceVertices: fast, and shorter
    paths than the full pipeline on the harvest scenes), 'full' (OMPL's `simplify` with its
    B-spline smoothing, bounded by `time_limit_s`) or 'native' (random vertex shortcuts in one
    compiled call on the fast backend, `NATIVE_SHORTCUT_ATTEMPTS` per waypoint, seeded by `seed`).
    """
    if method not in ("shortcut", "full", "native"):
        raise InputError(f"simplify_path: method must be 'shortcut', 'full' or 'native', got '{method}'")
    ctx = as_context(context, what="simplify_path")
    path = ctx.planning.configurations(path, "simplify_path: path")
    require("simplify_path: time_limit_s", time_limit_s, high=MAX_TIME_LIMIT_S, positive=True, unit="s")
    raw = path_length(path)
    warm_up()  # once per process; and the shortcut checker made once per context: neither is this call's time
    ctx.shortcut
    if method != "native":
        ompl_modules()
    t0 = time.perf_counter()
    if len(path) < 3:  # nothing to shortcut; still only a valid path is called re-validated
        return SimplifiedPath(path.copy(), raw, raw, time.perf_counter() - t0, 0, bool(len(path)) and
                              ctx.validate_path(path).valid)
    if method == "native":
        return _native_shortcuts(ctx, path, raw, seed, t0)
    shortcut = ctx.shortcut
    states_before = shortcut.states_checked
    _, og, _ = ompl_modules()
    seed_process(seed)
    note_random_use()
    problem = OmplProblem(shortcut)
    ompl_path = problem.to_ompl_path(path)
    simplifier = og.PathSimplifier(problem.si)
    if method == "full":
        simplifier.simplify(ompl_path, float(time_limit_s))
    else:
        simplifier.reduceVertices(ompl_path)
        simplifier.ropeShortcutPath(ompl_path)
        simplifier.reduceVertices(ompl_path)
    simplified = problem.to_array(ompl_path)
    forward_ompl_log()
    elapsed = time.perf_counter() - t0
    states = shortcut.states_checked - states_before
    simplified[0], simplified[-1] = path[0], path[-1]
    ok = ctx.validate_path(simplified).valid and path_length(simplified) <= raw + 1e-9
    if not ok:
        return SimplifiedPath(path.copy(), raw, raw, elapsed, states, False)
    return SimplifiedPath(simplified, raw, path_length(simplified), elapsed, states, True)


#: random shortcut attempts per waypoint of `simplify_path(method="native")`
NATIVE_SHORTCUT_ATTEMPTS = 20


def _native_shortcuts(ctx: PlanningContext, path: np.ndarray, raw: float, seed: int, t0: float) -> SimplifiedPath:
    """`simplify_path` with compiled random vertex shortcuts checked by `ctx.shortcut`."""
    from ._compiled import c_world
    from ._native_rrt import fresh_cache, shortcut_vertices

    shortcut = ctx.shortcut
    if shortcut.compiled_world is None:
        raise InputError("simplify_path: method 'native' runs on the fast backend's kernels; this context uses "
                         f"backend '{shortcut.backend}'")
    fresh_cache()
    counts = np.zeros(3, dtype=np.int64)
    rng = np.array([seed], dtype=np.uint64)
    t_kernel = time.perf_counter()
    simplified = shortcut_vertices(np.ascontiguousarray(path, dtype=float), np.ascontiguousarray(shortcut.joint_steps),
                                   NATIVE_SHORTCUT_ATTEMPTS * len(path), rng, counts, *shortcut.compiled_world,
                                   *c_world(shortcut))
    shortcut.count_checks(counts[0], counts[1], time.perf_counter() - t_kernel)
    elapsed = time.perf_counter() - t0
    ok = ctx.validate_path(simplified).valid and path_length(simplified) <= raw + 1e-9
    if not ok:
        return SimplifiedPath(path.copy(), raw, raw, elapsed, int(counts[0]), False)
    return SimplifiedPath(simplified, raw, path_length(simplified), elapsed, int(counts[0]), True)
