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
    """Compile or load the fast backend's kernels and the compiled planners' (numba caches them on
    disk) on a tiny problem: once here, rather than in every trial process (where a first compile,
    tens of seconds, would run into the trial's watchdog)."""
    from harvestbench._context import PlanningContext
    from harvestbench._robot import load_robot
    from harvestbench._scene import Scene
    from harvestbench.planners import make_planner

    context = PlanningContext(load_robot("planar_2r"), Scene(), backend="fast")
    for name in ("rrt_connect_native", "astar_native"):  # their constructors load their kernels
        make_planner(name, context)


try:
    _load_kernels()
except Exception as exc:  # a trial process then loads them itself
    log.debug("trial server: kernels not preloaded (%s)", exc)
