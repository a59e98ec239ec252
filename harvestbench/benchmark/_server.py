"""Imported once by the trial forkserver (see `_runner`), before it forks any trial process.

It imports what every trial needs (harvestbench, OMPL, pinocchio, toppra) and loads the compiled
collision kernels, so that a trial process starts warm. It must not touch OMPL's random source or
its output handler: every trial process seeds OMPL and opens its own log itself.
"""

import logging

import ompl.base  # noqa: F401  (imported, never used here: no OMPL random numbers are drawn)
import ompl.geometric  # noqa: F401
import toppra  # noqa: F401

from harvestbench.benchmark import _trial  # noqa: F401  (robot, scenario, planners, trajectory)

log = logging.getLogger(__name__)


def _load_kernels() -> None:
    """Compile or load the fast backend's kernels (numba caches them on disk) on a tiny problem. The
    compiled planners' kernels are the caller's to compile first, for the planners a run uses
    (`_run.load_compiled_planners`)."""
    from harvestbench._robot import load_robot
    from harvestbench._scene import Scene
    from harvestbench.collision._fast import FastWorld

    FastWorld(load_robot("planar_2r"), Scene(), None)


try:
    _load_kernels()
except Exception as exc:  # a trial process then loads them itself
    log.debug("trial server: kernels not preloaded (%s)", exc)
