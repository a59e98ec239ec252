"""Add your own planner and benchmark it against RRT-Connect.

The planner tries the straight line first and falls back to RRT-Connect. It follows the planner
protocol through `harvestbench.BasePlanner`: the base class validates start and goal, times the
call, counts the checker's work and re-validates the path; the planner only implements `_solve`.
"""

import tempfile
from dataclasses import dataclass

import harvestbench as hb
from harvestbench.benchmark import run_benchmark, spec_from_mapping, summarize


@dataclass(frozen=True)
class StraightFirstOptions:
    """fallback : the registered planner to use when the straight line collides."""

    fallback: str = "rrt_connect"


class StraightFirst(hb.BasePlanner):
    """The straight joint-space line if it is free, else the fallback planner."""

    name = "straight_first"
    Options = StraightFirstOptions

    def _solve(self, start, goal, deadline, seed):
        if self.checker.is_motion_valid(start, goal):
            return hb.SolveOutcome(hb.PlanStatus.SOLVED, [start, goal], 1, "the straight line is free")
        import time

        fallback = hb.make_planner(self.options.fallback, self.context)
        result = fallback.plan(start, goal, time_limit_s=max(1e-3, deadline - time.perf_counter()), seed=seed)
        return hb.SolveOutcome(result.status, result.path if result.success else None, result.iterations,
                               f"fallback {self.options.fallback}: {result.message}")


hb.register_planner("straight_first", StraightFirst)

if __name__ == "__main__":
    spec = spec_from_mapping({"name": "straight-first", "scenarios": ["paper_2dof", "paper_6dof"],
                              "planners": ["straight_first", "rrt_connect"], "runs": 3, "time_limit_s": 5.0})
    with tempfile.TemporaryDirectory() as out:
        trials = run_benchmark(spec, out, workers=2)
    table = summarize(trials)
    print(table[["scenario", "planner_label", "solved", "runs", "planning_time_median_s"]].to_string(index=False))
    assert set(table["planner_label"]) == {"straight_first", "rrt_connect"} and trials["success"].all()
