"""One benchmark trial: a scenario, a planner with its options, a seed -> one flat row.

Every column carries its unit. Rows are plain dicts of JSON-able values, so that a trial can run in a
worker process and its row be written as soon as it finishes.
"""

from __future__ import annotations

import json
import platform
import time
from dataclasses import asdict, dataclass, field
from typing import Any

from ..collision import DEFAULT_BACKEND
from .._limits import DEFAULT_MEMORY_MB
from ._families import PerceivedReference, ScenarioResolver, parse_reference, reference_name
from ..pipeline import Problem, post_planning_steps, solve


@dataclass(frozen=True)
class TrialSpec:
    """What one trial runs.

    scenario : scenario file (path string) or a generated family reference (`families`); planner : registry name; label : the planner's name in
    tables (defaults to `planner`); options : planner options; seed : random seed;
    time_limit_s : planning budget; simplify_s : simplification budget in seconds (0: no simplification).
    trajectory : time-parametrise a solved path (at the scenario's `speed_scale`); smooth : shortcut
    it first (the trajectory stage's smoothing). backend : the checker backend ('fcl' or 'fast').
    memory_limit_mb : the trial process's address-space limit (a trial over it ends in `memory_limit`).
    """

    scenario: str
    planner: str
    seed: int
    time_limit_s: float
    options: dict[str, Any] = field(default_factory=dict)
    label: str = ""
    simplify_s: float = 0.0
    trajectory: bool = True
    smooth: bool = False
    backend: str = DEFAULT_BACKEND
    memory_limit_mb: int = DEFAULT_MEMORY_MB

    @property
    def planner_label(self) -> str:
        return self.label or self.planner

    @property
    def trial_id(self) -> str:
        """A stable key: scenario, label and seed joined by '|' (what `--resume` matches on); a '|' or
        '\\' inside a part is escaped with '\\', so distinct (name, label, seed) never share an id."""
        return trial_key(self.scenario_name, self.planner_label, self.seed)

    @property
    def scenario_name(self) -> str:
        return reference_name(self.scenario)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def trial_key(scenario_name: str, planner_label: str, seed: int) -> str:
    """The trial id of (scenario name, planner label, seed): the three joined by '|', a '|' or '\\'
    inside a name escaped with '\\' (distinct triples never share an id)."""
    return "|".join(part.replace("\\", "\\\\").replace("|", "\\|") for part in (scenario_name, planner_label, str(seed)))


def base_row(spec: TrialSpec) -> dict[str, Any]:
    """The columns a row has whatever happens to the trial (a perceived family's member: its noise,
    padding and seed too, so that a trial that crashes still counts)."""
    reference = parse_reference(spec.scenario)
    perceived = {} if not isinstance(reference, PerceivedReference) else {
        "perceived_base": reference.base, "perceived_noise_m": reference.noise_m,
        "perceived_padding_m": reference.padding_m, "perceived_seed": reference.seed}
    return perceived | {
        "trial_id": spec.trial_id, "scenario": spec.scenario_name, "planner_label": spec.planner_label,
        "planner": spec.planner, "options": json.dumps(spec.options, sort_keys=True), "seed": spec.seed,
        "time_limit_s": spec.time_limit_s, "status": None, "success": False, "planning_time_s": None,
        "states_checked": None, "iterations": None, "check_time_s": None, "revalidation_time_s": None,
        "solve_time_s": None, "plan_cpu_time_s": None, "winner_seed": None,
        "seed_took_effect": None, "reproducible": None, "path_waypoints": 0,
        "path_length_raw": None, "path_length_simplified": None, "simplify_time_s": None,
        "simplify_states_checked": None, "revalidated": None, "simplified_revalidated": None,
        "trajectory_status": None, "trajectory_method": None, "trajectory_duration_s": None,
        "trajectory_compute_time_s": None, "max_velocity_fraction": None, "max_acceleration_fraction": None,
        "trajectory_collision_free": None, "cycle_time_s": None,
        "backend": None, "message": "", "wall_time_s": None, "path": None, "trajectory_path": None,
        "best_cost_progress": None,
    }


def run_trial(spec: TrialSpec, resolver: ScenarioResolver | None = None) -> dict[str, Any]:
    """Run one trial in this process and return its row (planning outcomes are statuses, not exceptions):
    the spec's columns, then the solution's (`Solution.record`). resolver : where its scenario comes
    from (a trial process's holds the scenario its parent sent; None: resolved here)."""
    t0 = time.perf_counter()
    row = base_row(spec)
    scenario = (ScenarioResolver() if resolver is None else resolver).resolve(spec.scenario)
    problem = Problem.of_scenario(scenario, spec.backend, spec.time_limit_s, spec.seed)
    steps = post_planning_steps(spec.simplify_s, spec.smooth, spec.trajectory)
    solution = solve(problem, spec.planner, steps, options=spec.options)
    row.update(solution.record())
    if scenario.truth is not None:  # planned on a perceived scene: what the plan does in the true one
        from ..perception._perceived import truth_columns

        trajectory = solution.trajectory
        row.update(truth_columns(scenario, solution.path if solution.success else None,
                                 None if trajectory is None else trajectory.positions, solution.success))
    row["wall_time_s"] = time.perf_counter() - t0
    row["host"] = platform.node()
    return row


#: Columns every row has, in order (a row may carry more: host, executor, traceback).
ROW_COLUMNS = tuple(base_row(TrialSpec(scenario="x.yaml", planner="astar", seed=0, time_limit_s=1.0)))
