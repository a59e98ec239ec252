"""What the compiled planners (`astar_native`, `rrt_connect_native`, `rrt_connect_portfolio`) share: the
check that a context is on the fast backend, the C block kernel's world of a checker, and the batch
driver's sizing rule (a compiled call runs a batch of iterations; Python checks the time limit between
batches)."""

from __future__ import annotations

import numpy as np

from .._errors import InputError

#: the share of the remaining time a batch may take
BATCH_SHARE = 0.5
#: the longest a batch may take [s]: the most a compiled planner overruns its time limit
MAX_BATCH_S = 0.05

_NO_C_WORLD = (np.zeros(0), np.zeros(0, dtype=np.int64), np.zeros(1))


def require_compiled_world(planner) -> None:
    """An `InputError` unless the planner's checker is on the fast backend (compiled planners call
    its kernels directly)."""
    if planner.checker.compiled_world is None:
        raise InputError(f"planner '{planner.name}' runs on the fast backend's kernels; this context uses "
                         f"backend '{planner.checker.backend}' (use backend='fast')")


def c_world(checker) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(RF, RI, work) of the checker's C block kernel (`collision._rake`), or empty arrays where it has
    none (compiled code then checks with the numba block kernel)."""
    found = checker.compiled_sphere_world
    return _NO_C_WORLD if found is None else found


def next_batch(seconds_per_iteration: float, now: float, deadline: float, most: int) -> int:
    """Iterations of the next batch: as many as fit in `MAX_BATCH_S` or `BATCH_SHARE` of the time left
    before `deadline` (whichever is less) at the measured rate, at least 16 and at most `most`."""
    seconds = min(MAX_BATCH_S, BATCH_SHARE * (deadline - now))
    return int(min(most, max(16, seconds / max(seconds_per_iteration, 1e-9))))
