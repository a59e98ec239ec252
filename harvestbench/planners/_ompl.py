"""OMPL's geometric planners behind harvestbench's planner interface.

Every planner here plans on the same `OmplProblem`: the joint-limit box, and a validity checker and
motion validator that delegate to the context's planning checker (motions at the checker's
resolution, the one A* uses). The KPIECE planners need the last valid state of a blocked motion,
which a motion validator written in Python cannot hand back in the ompl 2.0.1 wheel, so they check
motions with OMPL's own discrete validator (state by state through the same checker, at least as
finely). Options left at None keep OMPL's defaults; the values in effect are recorded in
`result.details['ompl_settings']`.

Reproducibility: PRM and PRM* grow their roadmap while a second thread looks for a solution, so
where they stop depends on wall time, and an optimising planner that uses its whole budget
(`stop_at_first_solution=False`) returns whatever it has when the time is up: those are marked
`reproducible = False`. Every other planner gives the same path from the same seed in a fresh process.

Distances (`range`) are in joint-space units: the Euclidean norm over radians and metres.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from .._context import PlanningContext
from ._base import BasePlanner, SolveOutcome
from ._options import Options, option
from ._ompl_adapter import (OmplProblem, forward_ompl_log, note_random_use, ompl_modules, process_seed_info,
                            random_source_state, seed_process, seed_took_effect)
from ._result import PlanStatus


#: The largest value each numeric option takes (OMPL stores counts as 32-bit integers; beyond these a
#: planner would not end within any sensible time limit), declared on the options below.
OPTION_MAXIMA = {"range": 1e3, "rewire_factor": 100.0, "radius_multiplier": 100.0, "max_nearest_neighbors": 10_000,
                 "samples_per_batch": 1_000_000, "num_samples": 1_000_000}


def _positive(name: str, kind: str = "float") -> Any:
    """An optional positive option (None: OMPL's default) up to its `OPTION_MAXIMA`."""
    return option(None, kind, low=0.0, high=OPTION_MAXIMA[name], low_open=True)


def _fraction() -> Any:
    """An optional option in [0, 1] (None: OMPL's default)."""
    return option(None, "float", low=0.0, high=1.0)


def _flag(default: bool | None = None) -> Any:
    return option(default, "bool")


@dataclass(frozen=True)
class RRTConnectOptions(Options):
    """RRT-Connect. range : longest motion added to a tree, joint-space units (None: OMPL's 20 % of the space's extent)."""

    range: float | None = _positive("range")


@dataclass(frozen=True)
class RRTOptions(Options):
    """RRT. range : longest tree motion (joint-space units); goal_bias : probability of sampling the goal."""

    range: float | None = _positive("range")
    goal_bias: float | None = _fraction()


@dataclass(frozen=True)
class RRTStarOptions(Options):
    """RRT* family. range, goal_bias as RRT; rewire_factor : scales the rewiring radius;
    stop_at_first_solution : stop at the first solution (True) or keep improving until the time limit."""

    range: float | None = _positive("range")
    goal_bias: float | None = _fraction()
    rewire_factor: float | None = _positive("rewire_factor")
    stop_at_first_solution: bool = _flag(True)


@dataclass(frozen=True)
class PRMOptions(Options):
    """PRM. max_nearest_neighbors : roadmap connections tried per new milestone (OMPL default 10)."""

    max_nearest_neighbors: int | None = _positive("max_nearest_neighbors", "int")


@dataclass(frozen=True)
class PRMStarOptions(Options):
    """PRM*. stop_at_first_solution : stop at the first solution or keep improving until the time limit."""

    stop_at_first_solution: bool = _flag(True)


@dataclass(frozen=True)
class BITStarOptions(Options):
    """BIT*. samples_per_batch (OMPL 100); rewire_factor (1.1); use_k_nearest (True);
    stop_at_first_solution : stop at the first solution or keep improving until the time limit."""

    samples_per_batch: int | None = _positive("samples_per_batch", "int")
    rewire_factor: float | None = _positive("rewire_factor")
    use_k_nearest: bool | None = _flag()
    stop_at_first_solution: bool = _flag(True)


@dataclass(frozen=True)
class AORRTCOptions(Options):
    """AORRTC (asymptotically optimal RRT-Connect). range as RRT-Connect; stop_at_first_solution as BIT*."""

    range: float | None = _positive("range")
    stop_at_first_solution: bool = _flag(True)


@dataclass(frozen=True)
class KPIECEOptions(Options):
    """KPIECE1. range (joint-space units), goal_bias, border_fraction : share of expansions from border cells."""

    range: float | None = _positive("range")
    goal_bias: float | None = _fraction()
    border_fraction: float | None = _fraction()


@dataclass(frozen=True)
class BKPIECEOptions(Options):
    """Bi-directional KPIECE variants. range (joint-space units), border_fraction."""

    range: float | None = _positive("range")
    border_fraction: float | None = _fraction()


@dataclass(frozen=True)
class FMTOptions(Options):
    """FMT* / BFMT*. num_samples (OMPL 1000); nearest_k : k-nearest instead of radius (True);
    radius_multiplier (1.1)."""

    num_samples: int | None = _positive("num_samples", "int")
    nearest_k: bool | None = _flag()
    radius_multiplier: float | None = _positive("radius_multiplier")


#: calls an anytime run (an optimising planner with its whole budget) is split into, for its cost over time
ANYTIME_SLICES = 20

#: option field -> OMPL setter
_SETTERS = {
    "range": "setRange", "goal_bias": "setGoalBias", "rewire_factor": "setRewireFactor",
    "max_nearest_neighbors": "setMaxNearestNeighbors", "samples_per_batch": "setSamplesPerBatch",
    "use_k_nearest": "setUseKNearest", "border_fraction": "setBorderFraction", "num_samples": "setNumSamples",
    "nearest_k": "setNearestK", "radius_multiplier": "setRadiusMultiplier",
}


@dataclass(frozen=True)
class OmplPlannerSpec:
    """A registered OMPL planner: harvestbench name, OMPL class, options, whether it optimises, whether
    its result depends on wall time, and whether it needs the last valid state of blocked motions."""

    name: str
    ompl_class: str
    options: type
    optimizing: bool
    description: str
    time_dependent: bool = False
    needs_last_valid: bool = False


OMPL_PLANNERS = (
    OmplPlannerSpec("rrt_connect", "RRTConnect", RRTConnectOptions, False, "RRT-Connect (bidirectional RRT)"),
    OmplPlannerSpec("rrt", "RRT", RRTOptions, False, "RRT"),
    OmplPlannerSpec("rrt_star", "RRTstar", RRTStarOptions, True, "RRT* (asymptotically optimal)"),
    OmplPlannerSpec("informed_rrt_star", "InformedRRTstar", RRTStarOptions, True, "Informed RRT*"),
    OmplPlannerSpec("sorrt_star", "SORRTstar", RRTStarOptions, True, "Sorted Informed RRT* (SORRT*)"),
    OmplPlannerSpec("prm", "PRM", PRMOptions, False, "Probabilistic roadmap", time_dependent=True),
    OmplPlannerSpec("prm_star", "PRMstar", PRMStarOptions, True, "PRM* (asymptotically optimal)",
                    time_dependent=True),
    OmplPlannerSpec("bit_star", "BITstar", BITStarOptions, True, "Batch Informed Trees (BIT*)"),
    OmplPlannerSpec("aorrtc", "AORRTC", AORRTCOptions, True, "Asymptotically optimal RRT-Connect"),
    OmplPlannerSpec("kpiece", "KPIECE1", KPIECEOptions, False, "KPIECE1 (projection-based exploration)",
                    needs_last_valid=True),
    OmplPlannerSpec("bkpiece", "BKPIECE1", BKPIECEOptions, False, "Bi-directional KPIECE1", needs_last_valid=True),
    OmplPlannerSpec("lbkpiece", "LBKPIECE1", BKPIECEOptions, False, "Lazy bi-directional KPIECE1",
                    needs_last_valid=True),
    OmplPlannerSpec("fmt", "FMT", FMTOptions, False, "Fast Marching Tree (FMT*)"),
    OmplPlannerSpec("bfmt", "BFMT", FMTOptions, False, "Bi-directional FMT*"),
)


class SeedWarning(UserWarning):
    """An OMPL plan whose seed could not take effect (its process had used OMPL's random source before)."""


class OmplPlanner(BasePlanner):
    """One OMPL geometric planner on the shared checker (see `OMPL_PLANNERS`)."""

    def __init__(self, spec: OmplPlannerSpec, context: PlanningContext, options=None):
        self.spec = spec
        self.name = spec.name  # type: ignore[misc]
        self.Options = spec.options  # type: ignore[misc]
        super().__init__(context, options)
        ompl_modules()  # import OMPL (about 20 ms) when the planner is made, not inside its first plan

    def _random_source_state(self) -> tuple[int | None, int]:
        return random_source_state()

    def _seed_took_effect(self, before: tuple[int | None, int], seed: int) -> bool:
        """OMPL has one random source per process, seeded once: a plan after other OMPL use continues
        its stream (`SeedWarning`, which Python's default filter shows once per planner and call site;
        the seed is in the result, not in the text, so that the filter can tell repeats)."""
        took_effect = seed_took_effect(before, seed)
        if not took_effect:
            warnings.warn(SeedWarning(f"planner {self.name}: OMPL's random source was used before in this process, so "
                                      "a plan's seed did not take effect (result.seed_took_effect is False); run each "
                                      "seed in a fresh process, as the benchmark does, to reproduce a path from its "
                                      "seed"), stacklevel=3)
        return took_effect

    @property
    def is_reproducible(self) -> bool:
        """False for planners whose result depends on wall time (see the module docstring)."""
        anytime = self.spec.optimizing and not getattr(self.options, "stop_at_first_solution", True)
        return not (self.spec.time_dependent or anytime)

    def _solve(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        ob, og, _ = ompl_modules()
        seed_process(seed)
        details = process_seed_info()
        note_random_use()
        problem = OmplProblem(self.checker, discrete_motions=self.spec.needs_last_valid)
        details["motion_validator"] = "ompl_discrete" if problem.discrete_motions else "delegating"
        ss = og.SimpleSetup(problem.si)
        ss.setStartAndGoalStates(problem.state(start), problem.state(goal))
        planner = getattr(og, self.spec.ompl_class)(problem.si)
        for f in fields(self.options):
            value = getattr(self.options, f.name)
            if f.name in _SETTERS and value is not None:
                getattr(planner, _SETTERS[f.name])(value)
        stop_first = getattr(self.options, "stop_at_first_solution", True)
        if self.spec.optimizing:
            objective = ob.PathLengthOptimizationObjective(problem.si)
            if stop_first:  # any solution satisfies an infinite cost threshold
                objective.setCostThreshold(ob.Cost(float("inf")))
                if hasattr(planner, "setStopOnSolnImprovement"):
                    planner.setStopOnSolnImprovement(True)
            ss.setOptimizationObjective(objective)
        ss.setPlanner(planner)
        ss.setup()
        started = time.perf_counter()
        remaining = max(1e-3, deadline - started)
        if stop_first or not self.spec.optimizing:
            timed = ob.timedPlannerTerminationCondition(remaining)
            ptc = (ob.plannerOrTerminationCondition(timed, ob.exactSolnPlannerTerminationCondition(
                ss.getProblemDefinition())) if stop_first else timed)
            status = ss.solve(ptc)
        else:  # an anytime run: its whole budget in slices, the best cost after each (as OMPL's benchmark records it)
            status, progress = self._solve_anytime(ss, ob, started, deadline)
            details["cost_progress"] = progress
        details["ompl_status"] = status.asString()
        details["ompl_settings"] = self._settings(planner)
        details["stop_at_first_solution"] = stop_first
        iterations = self._iterations(ss, planner, problem)
        outcome = self._outcome(ss, status, problem, iterations, details, time.perf_counter() > deadline)
        ss.clear()
        planner.clear()  # BIT* keeps its graph (and the space information) alive until cleared
        forward_ompl_log()
        return outcome

    @staticmethod
    def _solve_anytime(ss, ob, started: float, deadline: float, slices: int = ANYTIME_SLICES):
        """Solve until `deadline` in `slices` calls (a planner continues where it stopped); returns the
        last status and [[seconds since `started`, best path length], ...]: the first solution and every
        improvement, at the end of the call that found it (a resolution of the budget / `slices`). A call
        that returns early without an improvement (the planner has nothing left to do, e.g. BIT* at its
        cost bound) ends the run."""
        step = max(0.005, (deadline - started) / slices)
        progress: list[list[float]] = []
        status = None
        while True:
            remaining = deadline - time.perf_counter()
            if remaining <= 1e-3 and status is not None:
                break
            budget = max(1e-3, min(step, remaining))
            called = time.perf_counter()
            status = ss.solve(ob.timedPlannerTerminationCondition(budget))
            improved = False
            if ss.haveExactSolutionPath():
                cost = float(ss.getSolutionPath().length())
                if not progress or cost < progress[-1][1] - 1e-12:
                    progress.append([time.perf_counter() - started, cost])
                    improved = True
            if not improved and time.perf_counter() - called < 0.5 * budget:
                break
        return status, progress

    def _outcome(self, ss, status, problem: OmplProblem, iterations: int, details: dict,
                 out_of_time: bool) -> SolveOutcome:
        exact, approximate = ss.haveExactSolutionPath(), ss.haveSolutionPath() and not ss.haveExactSolutionPath()
        kind = classify_ompl_outcome(exact, approximate, status.getStatus().name, out_of_time)
        name = self.spec.ompl_class
        path = problem.to_array(ss.getSolutionPath()) if (exact or approximate) else None
        if approximate:
            details["approximate_gap"] = float(ss.getProblemDefinition().getSolutionDifference()) \
                if hasattr(ss.getProblemDefinition(), "getSolutionDifference") else None
            details["approximate_path"], path = path, None  # never handed back as a solution
        if kind is PlanStatus.SOLVED:
            how = "first solution" if details["stop_at_first_solution"] or not self.spec.optimizing \
                else "best solution within the time limit"
            message = f"{name}: {how} with {len(path)} waypoints"
        elif kind is PlanStatus.APPROXIMATE:
            message = f"{name}: only an approximate solution (it does not reach the goal)"
        elif kind is PlanStatus.TIMEOUT:
            message = (f"{name}: no path within the time limit ({iterations} vertices"
                       f"{', only an approximate one' if approximate else ''}); a sampling planner "
                       "cannot prove that none exists")
        elif kind is PlanStatus.NO_SOLUTION:
            message = f"{name}: the problem is infeasible"
        else:
            message = f"{name} ended with '{status.asString()}'"
        return SolveOutcome(kind, path, iterations, message, details)

    @staticmethod
    def _iterations(ss, planner, problem: OmplProblem) -> int:
        """The planner's own iteration count where it has one (BIT*), else its graph's vertex count.

        (Planner data of BIT* keeps its space information alive through the binding, so it is not asked.)
        """
        if hasattr(planner, "numIterations"):
            return int(planner.numIterations())
        ob, _, _ = ompl_modules()
        data = ob.PlannerData(problem.si)
        ss.getPlannerData(data)
        return int(data.numVertices())

    @staticmethod
    def _settings(planner) -> dict:
        out = {}
        for setter in _SETTERS.values():
            getter = getattr(planner, "get" + setter[3:], None)
            if getter is not None:
                try:
                    out[setter[3:]] = getter()
                except Exception:  # some getters are bound but not callable from Python
                    pass
        return out


def classify_ompl_outcome(exact: bool, approximate: bool, status_name: str, out_of_time: bool) -> PlanStatus:
    """harvestbench's status for an OMPL outcome; an approximate solution is never a success.

    An approximate path at the end of the budget is a timeout (its gap to the goal goes into the
    details); a planner that stops early with only an approximate path ends in `approximate`.
    exact / approximate : whether OMPL holds an exact / only an approximate solution path;
    status_name : the `ompl.base.PlannerStatus` type name (EXACT_SOLUTION, TIMEOUT, INFEASIBLE, ...).
    """
    if exact:
        return PlanStatus.SOLVED
    if status_name == "TIMEOUT" or out_of_time:
        return PlanStatus.TIMEOUT  # with or without an approximate path: the budget ran out
    if approximate or status_name == "APPROXIMATE_SOLUTION":
        return PlanStatus.APPROXIMATE
    if status_name == "INFEASIBLE":
        return PlanStatus.NO_SOLUTION
    if status_name == "INVALID_START":
        return PlanStatus.INVALID_START
    if status_name == "INVALID_GOAL":
        return PlanStatus.INVALID_GOAL
    return PlanStatus.ERROR


def ompl_factory(spec: OmplPlannerSpec):
    """A registry factory for one OMPL planner."""

    def factory(context: PlanningContext, options=None) -> OmplPlanner:
        return OmplPlanner(spec, context, options)

    factory.__doc__ = f"{spec.description} (OMPL {spec.ompl_class})"
    return factory
