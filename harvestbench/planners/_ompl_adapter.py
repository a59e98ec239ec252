"""The bridge to OMPL: a bounded real-vector space, and validity / motion checkers that only delegate.

OMPL's console output goes to a temporary file and is forwarded to the 'harvestbench.ompl' logger
after each call (OMPL's Python output handler cannot be subclassed). The file is unlinked as soon as
OMPL has opened it, so nothing is left behind however the process ends.

Seeding: OMPL has one global random source per process, and `ompl.util.RNG.setSeed` only takes
effect before the first OMPL random generator exists. harvestbench therefore seeds OMPL once, with
the seed of the first OMPL planning call in the process (or of an explicit `seed_process` call),
counts every later use of OMPL's random numbers, and records in each result whether its seed took
effect (`seed_took_effect`): only a process's first random use runs from its seed alone. The
benchmark runs every trial in a fresh interpreter, so there it always does.
"""

from __future__ import annotations

import atexit
import logging
import os
import tempfile
from functools import lru_cache
from typing import Any

import numpy as np

from .._context import check_seed
from ..collision import CollisionChecker

log = logging.getLogger("harvestbench.ompl")

#: reader: our handle on OMPL's (unlinked) log file; process_seed: harvestbench's seed of OMPL's
#: random source in this process; uses: OMPL calls that drew random numbers; foreign: OMPL's random
#: numbers were used before harvestbench could seed them (by code outside harvestbench).
_state: dict[str, Any] = {"reader": None, "handler": None, "process_seed": None, "uses": 0, "foreign": False}


@lru_cache(maxsize=1)
def ompl_modules() -> tuple[Any, Any, Any]:
    """(ompl.base, ompl.geometric, ompl.util), imported once, with OMPL's output routed to logging."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    fd, path = tempfile.mkstemp(prefix="harvestbench-ompl-", suffix=".log")
    try:
        _state["handler"] = ou.OutputHandlerFile(path)  # OMPL opens the file here; it holds a raw pointer
    finally:
        os.unlink(path)  # the open handles keep the file; its name is gone at once
    _state["reader"] = os.fdopen(fd, "r", errors="replace")
    ou.useOutputHandler(_state["handler"])
    ou.setLogLevel(ou.LOG_INFO)
    atexit.register(release_ompl_output)
    return ob, og, ou


def release_ompl_output() -> None:
    """Forward OMPL's last messages and give OMPL its own output handler back."""
    if _state.get("handler") is None:
        return
    from ompl import util as ou

    forward_ompl_log()
    ou.restorePreviousOutputHandler()
    _state["handler"] = None
    _state["reader"].close()
    _state["reader"] = None


def forward_ompl_log() -> str:
    """Send OMPL's messages written since the last call to the 'harvestbench.ompl' logger; returns them."""
    reader = _state["reader"]
    if reader is None:
        return ""
    text = reader.read()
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
    return text


def seed_process(seed: int) -> bool:
    """Seed OMPL's global random source with `seed` if it has not been seeded in this process yet.

    OMPL itself is given `seed + 1`, since it refuses 0 (seed 0 is a seed here, distinct from 1).

    Returns True when OMPL runs with `seed` (now or from an earlier call), False when the process
    was already seeded with another value or OMPL's random numbers were used before harvestbench
    could seed them (then the seed cannot take effect: use a fresh process).
    """
    seed = check_seed(seed)
    _, _, ou = ompl_modules()
    if _state["process_seed"] is None:
        ou.RNG.setSeed(seed + 1)  # OMPL refuses 0 (it would silently use 1): seed k -> OMPL k + 1
        _state["process_seed"] = seed
        _state["foreign"] = "already started" in forward_ompl_log()
    return _state["process_seed"] == seed and not _state["foreign"]


def note_random_use() -> None:
    """Count one OMPL call that draws from OMPL's random source (a planner solve, a simplification)."""
    _state["uses"] += 1


def random_source_state() -> tuple[int | None, int]:
    """(the process's OMPL seed or None, OMPL random uses so far): what `seed_took_effect` compares."""
    return _state["process_seed"], _state["uses"]


def seed_took_effect(before: tuple[int | None, int], seed: int) -> bool:
    """Whether a call that began at random-source state `before` ran from `seed` alone.

    True when the call drew nothing from OMPL's random source, or when its draws were the process's
    first and OMPL was seeded with `seed`; False when earlier OMPL use had already moved the source on.
    """
    process_seed, uses = _state["process_seed"], _state["uses"]
    if uses == before[1]:
        return True
    return before[1] == 0 and process_seed == seed and not _state["foreign"]


def process_seed_info() -> dict[str, Any]:
    """The process's OMPL seed and the number of OMPL random uses so far."""
    return {"ompl_process_seed": _state["process_seed"], "ompl_calls_before": _state["uses"]}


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

        def isValid(self, state) -> bool:  # OMPL's states are well formed: the unchecked, timed path
            return self._checker.is_valid_trusted(np.array([state[i] for i in range(self._dof)]))

    class DelegatingMotionValidator(ob.MotionValidator):
        """OMPL motion validity -> the shared checker's `is_motion_valid` (same resolution as A*)."""

        def __init__(self, si, checker: CollisionChecker):
            super().__init__(si)
            self._checker = checker
            self._dof = checker.robot.dof

        def checkMotion(self, s1, s2, *last_valid) -> bool:
            n = self._dof
            return self._checker.is_motion_valid_trusted(np.array([s1[i] for i in range(n)]),
                                               np.array([s2[i] for i in range(n)]))

    return DelegatingValidityChecker, DelegatingMotionValidator


class OmplProblem:
    """OMPL's view of one shared checker: state space bounded by the joint limits, and its validators.

    discrete_motions : leave motions to OMPL's own `DiscreteMotionValidator`, which checks the
        states of a motion one by one with the delegating validity checker and, unlike a validator
        written in Python, hands back the last valid state of a blocked motion (the ompl 2.0.1 wheel
        never calls a Python `checkMotion(s1, s2, lastValid)`). Its step is set so that no joint
        moves more than the checker's resolution between checked states (the Euclidean step is the
        smallest per-joint step), so it checks at least as finely as the checker's own motions.
    """

    def __init__(self, checker: CollisionChecker, discrete_motions: bool = False):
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
        self.si.setStateValidityChecker(self._validity)
        self.discrete_motions = discrete_motions
        self._motion = None
        if discrete_motions:
            step = float(np.min(checker.resolution.joint_steps(robot)))
            self.si.setStateValidityCheckingResolution(step / self.space.getMaximumExtent())
        else:
            self._motion = motion_cls(self.si, checker)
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
