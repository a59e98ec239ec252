"""`harvestbench speed`: the two checker backends side by side, on the targets of the speed issue.

1. checking throughput on harvest_approach (fcl one state per call vs fast batched), medians of runs;
2. RRT-Connect on harvest_approach, one fresh process per seed, planning time and planning +
   simplification time per backend;
3. grid A* on paper_6dof: nodes expanded per second per backend, and whether it solves in the budget.
"""

from __future__ import annotations

import tempfile
from typing import Any


from ..collision._throughput import measure_throughput
from ..planners import make_planner
from .._scenario import load_scenario
from ._run import run_benchmark
from ._spec import spec_from_mapping


def speed_report(runs: int = 20, samples: int = 2000, astar_limit_s: float = 10.0, workers: int = 1) -> dict[str, Any]:
    """Measure both backends; returns the figures (see the module docstring)."""
    out: dict[str, Any] = {"runs": runs}
    approach = load_scenario("harvest_approach")
    for backend in ("fcl", "fast"):
        out[f"throughput_{backend}"] = measure_throughput(approach.checker(backend=backend), samples=samples,
                                                          seed=0, repeats=runs)
    with tempfile.TemporaryDirectory() as tmp:
        for backend in ("fcl", "fast"):
            spec = spec_from_mapping({"name": f"speed-{backend}", "scenarios": ["harvest_approach"],
                                      "planners": ["rrt_connect"], "runs": runs, "time_limit_s": 10.0,
                                      "simplify_s": 1.0, "trajectory": False, "backend": backend})
            trials = run_benchmark(spec, f"{tmp}/{backend}", workers=workers)
            total = trials["planning_time_s"] + trials["simplify_time_s"].fillna(0.0)
            out[f"rrt_connect_{backend}"] = {
                "solved": int(trials["success"].sum()), "runs": len(trials),
                "planning_median_s": float(trials["planning_time_s"].median()),
                "with_simplification_median_s": float(total.median()),
                "revalidated": int(trials["revalidated"].fillna(False).astype(bool).sum()),
            }
    paper = load_scenario("paper_6dof")
    for backend in ("fcl", "fast"):
        result = make_planner("astar", paper.context(backend=backend), record_nodes=False).plan(
            paper.start, paper.goal, time_limit_s=astar_limit_s)
        out[f"astar_{backend}"] = {"status": result.status.value, "iterations": result.iterations,
                                   "nodes_per_s": result.iterations / result.planning_time_s,
                                   "states_checked": result.states_checked, "time_s": result.planning_time_s}
    return out


def format_speed(r: dict[str, Any]) -> str:
    """The figures as a Markdown table with the ratios."""
    tf, tq = r["throughput_fcl"], r["throughput_fast"]
    rf, rq = r["rrt_connect_fcl"], r["rrt_connect_fast"]
    af, aq = r["astar_fcl"], r["astar_fast"]
    rows = [
        ("checking throughput, harvest_approach [states/s]", f"{tf['states_per_s_single']:,.0f} (one per call)",
         f"{tq['states_per_s_batch']:,.0f} (batched)", f"{tq['states_per_s_batch'] / tf['states_per_s_single']:.1f}x"),
        ("RRT-Connect harvest_approach, median planning [ms]", f"{1000 * rf['planning_median_s']:.1f}",
         f"{1000 * rq['planning_median_s']:.1f}", f"{rf['planning_median_s'] / rq['planning_median_s']:.1f}x"),
        ("... including simplification [ms]", f"{1000 * rf['with_simplification_median_s']:.1f}",
         f"{1000 * rq['with_simplification_median_s']:.1f}",
         f"{rf['with_simplification_median_s'] / rq['with_simplification_median_s']:.1f}x"),
        ("... success", f"{rf['solved']}/{rf['runs']}", f"{rq['solved']}/{rq['runs']}", ""),
        ("A* paper_6dof, nodes expanded per second", f"{af['nodes_per_s']:,.0f}", f"{aq['nodes_per_s']:,.0f}",
         f"{aq['nodes_per_s'] / af['nodes_per_s']:.1f}x"),
        ("... outcome", f"{af['status']} ({af['iterations']:,} nodes, {af['time_s']:.1f} s)",
         f"{aq['status']} ({aq['iterations']:,} nodes, {aq['time_s']:.1f} s)", ""),
    ]
    lines = ["| measure | fcl | fast | ratio |", "|---|---|---|---|"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    return "\n".join(lines) + f"\n\n(medians of {r['runs']} seeded runs; RRT-Connect: one fresh process per seed)"
