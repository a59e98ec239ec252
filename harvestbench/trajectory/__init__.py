"""From a checked path to an executable trajectory (TOPPRA under velocity and acceleration limits)."""

from ._timing import LIMIT_MARGIN, LIMIT_TOLERANCE, TrajectoryError, densify, time_parametrize
from ._trajectory import Trajectory, TrajectoryStatus

__all__ = ["LIMIT_MARGIN", "LIMIT_TOLERANCE", "Trajectory", "TrajectoryError", "TrajectoryStatus", "densify", "plot_trajectory",
           "time_parametrize"]


def plot_trajectory(*args, **kwargs):
    """See `harvestbench.trajectory._plot.plot_trajectory` (matplotlib is imported on use)."""
    from ._plot import plot_trajectory as _plot

    return _plot(*args, **kwargs)
