"""A process's one-time costs, paid before any clock runs, and the notes that say so.

The first use of a stage in a process costs more than its later uses: importing toppra (and the
matplotlib it imports) takes 1-3 s, OMPL 30 ms, loading the fast backend's compiled kernels from
numba's disk cache about 0.3 s (compiling them, the first run after an install, minutes). `warm_up`
pays these once per process, so that the first timed planning, simplification, trajectory or IK
costs what the later ones cost; `solve`, `time_parametrize`, `simplify_path`, `prepare_pick` and the
benchmark's trial server call it before their clocks start.

`progress` is the logger of notes about long one-time work (a compile, a sphere fit of a new mesh);
the command line shows its INFO records at every verbosity.
"""

from __future__ import annotations

import logging
import threading
import time

log = logging.getLogger(__name__)
#: Notes on long one-time work, for people waiting on it (the CLI shows them).
progress = logging.getLogger("harvestbench.progress")

_warm = False
_lock = threading.Lock()  # (threads that solve at once warm up once)


def warm_up() -> float:
    """Import toppra and OMPL and load (or compile) the fast backend's collision kernels, once per
    process; the seconds it took (0 where the process was warm already). Touches no random source and
    not OMPL's output handler (the trial server runs it before it forks the trials)."""
    global _warm
    if _warm:
        return 0.0
    with _lock:
        if _warm:
            return 0.0
        return _warm_up()


def _warm_up() -> float:
    global _warm
    t0 = time.perf_counter()
    from ._numba_cache import has_cache
    from .collision import _kernels

    if not has_cache(_kernels.__file__):
        progress.info("compiling the collision kernels (the first run after an install: a few minutes on 2 cores; "
                      "cached on disk afterwards)")
    import toppra  # noqa: F401
    import toppra.algorithm  # noqa: F401
    import toppra.constraint  # noqa: F401

    try:
        import ompl.base  # noqa: F401
        import ompl.geometric  # noqa: F401
    except ImportError:  # OMPL's planners then say so when made
        pass

    from ._robot import load_robot
    from ._scene import Scene
    from .collision._fast import FastWorld

    # every kernel, compiled or loaded: the packed world's types are any robot's
    FastWorld(load_robot("planar_2r"), Scene(), None)
    _warm = True
    elapsed = time.perf_counter() - t0
    log.debug("process warmed up in %.2f s", elapsed)
    return elapsed
