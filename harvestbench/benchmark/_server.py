"""Imported once by the trial forkserver (see `_runner`), before it forks any trial process.

It imports what every trial needs (harvestbench, OMPL, pinocchio) and warms the process up (toppra,
the compiled collision kernels: `harvestbench._warm.warm_up`), so that a trial process starts warm. It
must not touch OMPL's random source or its output handler: every trial process seeds OMPL and opens
its own log itself.
"""

import logging

import ompl.base  # noqa: F401  (imported, never used here: no OMPL random numbers are drawn)
import ompl.geometric  # noqa: F401

from harvestbench._warm import warm_up
from harvestbench.benchmark import _trial  # noqa: F401  (robot, scenario, planners, trajectory)

log = logging.getLogger(__name__)

try:  # (the compiled planners' kernels are the caller's to compile first: `_run.load_compiled_planners`)
    warm_up()
except Exception as exc:  # a trial process then warms up itself (in `solve`)
    log.debug("trial server: not warmed up (%s)", exc)
