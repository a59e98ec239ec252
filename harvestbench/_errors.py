"""Exception types: misuse and bad input raise these; planning outcomes never do."""

from __future__ import annotations


class HarvestBenchError(Exception):
    """Base class of every error harvestbench raises on purpose."""


class RobotModelError(HarvestBenchError):
    """A robot folder, URDF or `config.yaml` is missing, malformed or unsupported."""


class ScenarioError(HarvestBenchError):
    """A scenario file is malformed: the message names the file, the field and what was expected."""


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised in the main thread by the command line and handled as Ctrl-C is (running trials
    stopped, nothing left behind), but reported as a termination (exit 143)."""


class InputError(HarvestBenchError, ValueError):
    """A bad argument to the Python API (a wrong shape, NaN, a value outside its range): a `ValueError`
    that the command line reports as an error rather than a traceback."""
