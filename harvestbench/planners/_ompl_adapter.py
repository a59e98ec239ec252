"""The bridge to OMPL: a bounded real-vector space, and validity / motion checkers that only delegate.

OMPL's console output goes to a temporary file and is forwarded to the 'harvestbench.ompl' logger
after each call (OMPL's Python output handler cannot be subclassed).

Seeding: OMPL has one global random source per process, and `ompl.util.RNG.setSeed` only takes
effect before the first OMPL random generator exists. harvestbench therefore seeds OMPL once, with
the seed of the first OMPL planning call in the process (or of an explicit `seed_process` call), and
records in every result the process seed and how many OMPL calls came before. The same seed in a
fresh process reproduces the same path; the benchmark runs every trial in a fresh worker process.
"""

from __future__ import annotations

import atexit
import logging
import os
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from ..collision import CollisionChecker

log = logging.getLogger("harvestbench.ompl")

_state: dict[str, Any] = {"log_file": None, "log_offset": 0, "process_seed": None, "solves": 0}


@lru_cache(maxsize=1)
def ompl_modules() -> tuple[Any, Any, Any]:
    """(ompl.base, ompl.geometric, ompl.util), imported once, with OMPL's output routed to logging."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    fd, path = tempfile.mkstemp(prefix="harvestbench-ompl-", suffix=".log")
    os.close(fd)
    _state["log_file"] = Path(path)
    _state["handler"] = ou.OutputHandlerFile(path)  # kept alive: OMPL holds only a raw pointer
    ou.useOutputHandler(_state["handler"])
    ou.setLogLevel(ou.LOG_INFO)
    atexit.register(release_ompl_output)
    return ob, og, ou


def release_ompl_output() -> None:
    """Forward OMPL's last messages, give OMPL its own output handler back and remove the log file."""
    if _state.get("handler") is None:
        return
    from ompl import util as ou

    forward_ompl_log()
    ou.restorePreviousOutputHandler()
    _state["handler"] = None
    path = _state["log_file"]
    if path is not None and path.exists():
        path.unlink()


def forward_ompl_log() -> None:
    """Send OMPL's messages written since the last call to the 'harvestbench.ompl' logger."""
    path = _state["log_file"]
    if path is None or not path.exists():
        return
    with open(path, "r", errors="replace") as fh:
        fh.seek(_state["log_offset"])
        text = fh.read()
        _state["log_offset"] = fh.tell()
    for line in text.splitlines():
        line = line.strip()
        if not line:
            continue
        if line.startswith("Error"):
            log.error("%s", line)
        elif line.startswith("Warning"):
            log.warning("%s", line)
        else:
            log.debug("%s", line)


def seed_process(seed: int) -> bool:
    """Seed OMPL's global random source with `seed` if it has not been seeded in this process yet.

    OMPL itself is given `seed + 1`, since it refuses 0 (seed 0 is a seed here, distinct from 1).

    Returns True when OMPL runs with `seed` (now or from an earlier call), False when the process
    was already seeded with another value (then the seed cannot take effect: use a fresh process).
    """
    _, _, ou = ompl_modules()
    if int(seed) < 0:
        raise ValueError(f"seeds are non-negative integers, got {seed}")
    if _state["process_seed"] is None:
        ou.RNG.setSeed(int(seed) + 1)  # OMPL refuses 0 (it would silently use 1): seed k -> OMPL k + 1
        _state["process_seed"] = int(seed)
        forward_ompl_log()
    return _state["process_seed"] == int(seed)


def process_seed_info() -> dict[str, Any]:
    """The process's OMPL seed and the number of OMPL calls made so far."""
    return {"ompl_process_seed": _state["process_seed"], "ompl_calls_before": _state["solves"]}


def count_call() -> None:
    _state["solves"] += 1


@lru_cache(maxsize=1)
def _adapter_classes() -> tuple[type, type]:
    ob, _, _ = ompl_modules()

    # The validators hold the checker only (not the SpaceInformation that holds them), so that no
    # reference cycle runs through C++ and everything is freed with the problem.
    class DelegatingValidityChecker(ob.StateValidityChecker):
        """OMPL state validity -> the shared checker's `is_valid`."""

        def __init__(self, si, checker: CollisionChecker):
            super().__init__(si)
            self._checker = checker
            self._dof = checker.robot.dof

        def isValid(self, state) -> bool:
            return self._checker.is_valid(np.array([state[i] for i in range(self._dof)]))

    class DelegatingMotionValidator(ob.MotionValidator):
        """OMPL motion validity -> the shared checker's `is_motion_valid` (same resolution as A*)."""

        def __init__(self, si, checker: CollisionChecker):
            super().__init__(si)
            self._checker = checker
            self._dof = checker.robot.dof

        def checkMotion(self, s1, s2, *last_valid) -> bool:
            n = self._dof
            return self._checker.is_motion_valid(np.array([s1[i] for i in range(n)]),
                                                 np.array([s2[i] for i in range(n)]))

    return DelegatingValidityChecker, DelegatingMotionValidator


class OmplProblem:
    """OMPL's view of one shared checker: state space bounded by the joint limits, and its validators."""

    def __init__(self, checker: CollisionChecker):
        ob, og, _ = ompl_modules()
        self.checker = checker
        robot = checker.robot
        self.dof = robot.dof
        self.space = ob.RealVectorStateSpace(self.dof)
        bounds = ob.RealVectorBounds(self.dof)
        for i in range(self.dof):
            bounds.setLow(i, float(robot.lower[i]))
            bounds.setHigh(i, float(robot.upper[i]))
        self.space.setBounds(bounds)
        self._bounds = bounds
        self.si = ob.SpaceInformation(self.space)
        validity_cls, motion_cls = _adapter_classes()
        self._validity = validity_cls(self.si, checker)
        self._motion = motion_cls(self.si, checker)
        self.si.setStateValidityChecker(self._validity)
        self.si.setMotionValidator(self._motion)
        self.si.setup()
        self._og = og

    def state(self, q: np.ndarray):
        """A new OMPL state holding `q` (dof,)."""
        s = self.space.allocState()
        s[0:self.dof] = [float(v) for v in q]
        return s

    def configuration(self, state) -> np.ndarray:
        """The joint values (dof,) of an OMPL state."""
        return np.array([state[i] for i in range(self.dof)])

    def to_array(self, path) -> np.ndarray:
        """An OMPL PathGeometric as an (N, dof) array."""
        return np.array([self.configuration(path.getState(i)) for i in range(path.getStateCount())])

    def to_ompl_path(self, path: np.ndarray):
        """An (N, dof) array as an OMPL PathGeometric of this space."""
        p = self._og.PathGeometric(self.si)
        for q in np.asarray(path, dtype=float):
            p.append(self.state(q))
        return p
