"""`harvestbench speed`: the checker backends side by side, on the targets of the speed issues.

1. batched checking throughput per scenario: the fast backend's kernels and python-fcl (one state per
   call, as planners call it), medians of repeats (the first kernels, before issue 15, are measured
   by `docs/history/kernels_v1.py` in a checkout);
2. RRT-Connect (OMPL) on harvest_approach, one fresh process per seed, per backend: planning time,
   re-validation time and their sum (solve time);
3. grid A* on paper_6dof: nodes expanded per second per backend, and whether it solves in the budget.
"""

from __future__ import annotations

import tempfile
from typing import Any

import numpy as np

from ._mbm import MOTION_LENGTH, BlockSpeed, block_speed, mbm_block_speeds
from ..collision._throughput import measure_throughput
from ..planners import make_planner
from .._scenario import load_scenario
from ._run import run_benchmark
from ._spec import spec_from_mapping

#: The scenarios of the throughput table.
THROUGHPUT_SCENARIOS = ("harvest_approach", "harvest_retreat", "paper_6dof", "panda_shelf", "cans_top_grasp")


def throughput_table(samples: int = 20000, repeats: int = 5, scenarios=THROUGHPUT_SCENARIOS) -> list[dict[str, Any]]:
    """Per scenario: states/s of the fast kernels (batched) and python-fcl (one per call), on the same
    seeded uniform configurations."""
    rows = []
    for name in scenarios:
        s = load_scenario(name)
        fast = measure_throughput(s.checker(backend="fast"), samples=samples, seed=0, repeats=repeats)
        fcl = measure_throughput(s.checker(backend="fcl"), samples=max(500, samples // 20), seed=0, repeats=1)
        rows.append({"scenario": name, "obstacles": len(s.scene), "fast_states_per_s": fast["states_per_s_batch"],
                     "fcl_states_per_s": fcl["states_per_s_single"], "invalid_fraction": fast["collision_fraction"]})
    return rows


def speed_report(runs: int = 20, samples: int = 20000, astar_limit_s: float = 10.0, workers: int = 1) -> dict[str, Any]:
    """Measure the backends; returns the figures (see the module docstring)."""
    out: dict[str, Any] = {"runs": runs, "throughput": throughput_table(samples, repeats=max(3, min(runs, 7)))}
    with tempfile.TemporaryDirectory() as tmp:
        for backend in ("fast", "fcl"):
            spec = spec_from_mapping({"name": f"speed-{backend}", "scenarios": ["harvest_approach"],
                                      "planners": ["rrt_connect"], "runs": runs, "time_limit_s": 10.0,
                                      "trajectory": False, "backend": backend})
            trials = run_benchmark(spec, f"{tmp}/{backend}", workers=workers)
            out[f"rrt_connect_{backend}"] = {
                "solved": int(trials["success"].sum()), "runs": len(trials),
                "planning_median_s": float(trials["planning_time_s"].median()),
                "revalidation_median_s": float(trials["revalidation_time_s"].median()),
                "solve_median_s": float(trials["solve_time_s"].median()),
            }
    paper = load_scenario("paper_6dof")
    for backend in ("fast", "fcl"):
        result = make_planner("astar", paper.context(backend=backend), record_nodes=False).plan(
            paper.start, paper.goal, time_limit_s=astar_limit_s)
        out[f"astar_{backend}"] = {"status": result.status.value, "iterations": result.iterations,
                                   "nodes_per_s": result.iterations / result.planning_time_s,
                                   "states_checked": result.states_checked, "time_s": result.planning_time_s}
    return out


def format_speed(r: dict[str, Any]) -> str:
    """The figures as Markdown tables with the ratios."""
    lines = ["| scenario | obstacles | fast kernels [states/s] | python-fcl [states/s] | fast / fcl |",
             "|---|---|---|---|---|"]
    for t in r["throughput"]:
        lines.append(f"| {t['scenario']} | {t['obstacles']} | {t['fast_states_per_s']:,.0f} | "
                     f"{t['fcl_states_per_s']:,.0f} | {t['fast_states_per_s'] / t['fcl_states_per_s']:.0f}x |")
    rq, rf = r["rrt_connect_fast"], r["rrt_connect_fcl"]
    aq, af = r["astar_fast"], r["astar_fcl"]
    lines += ["", "| measure | fast | fcl | ratio |", "|---|---|---|---|"]
    for label, key in (("RRT-Connect harvest_approach, median planning [ms]", "planning_median_s"),
                       ("... median re-validation [ms]", "revalidation_median_s"),
                       ("... median solve (planning + re-validation) [ms]", "solve_median_s")):
        lines.append(f"| {label} | {1000 * rq[key]:.2f} | {1000 * rf[key]:.2f} | {rf[key] / rq[key]:.1f}x |")
    lines.append(f"| ... success | {rq['solved']}/{rq['runs']} | {rf['solved']}/{rf['runs']} | |")
    lines.append(f"| A* paper_6dof, nodes expanded per second | {aq['nodes_per_s']:,.0f} | {af['nodes_per_s']:,.0f} | "
                 f"{aq['nodes_per_s'] / af['nodes_per_s']:.1f}x |")
    lines.append(f"| ... outcome | {aq['status']} ({aq['iterations']:,} nodes, {aq['time_s']:.1f} s) | "
                 f"{af['status']} ({af['iterations']:,} nodes, {af['time_s']:.1f} s) | |")
    return "\n".join(lines) + (f"\n\n(throughput: medians of repeated batches of seeded uniform configurations, one "
                               f"thread; RRT-Connect: medians of {r['runs']} seeds, one fresh process per seed)")


def block_speeds(samples: int = 100_000, repeats: int = 3) -> list[BlockSpeed]:
    """The block table: every MBM scene (`panda_mbm`, its sphere model) and the throughput scenarios."""
    rows = mbm_block_speeds(samples, repeats=repeats)
    for name in THROUGHPUT_SCENARIOS:
        rows.append(block_speed(name, load_scenario(name).context(backend="fast").planning, samples, repeats=repeats))
    return rows


def format_blocks(rows: list[BlockSpeed]) -> str:
    """The block table as Markdown: CPU us per state of the three kernels and the verdicts that differ
    from the one-at-a-time kernel's, then the C kernel's motion checks."""
    lines = ["| scene | obstacles | valid | one at a time [us/state] | numba blocks of 8 | C vectors | one / C "
             "| verdicts differing (numba, C) | C motions [us/state] (valid) |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        c = "-" if np.isnan(r.c_block_us) else f"{r.c_block_us:.3f}"
        ratio = "-" if np.isnan(r.c_block_us) else f"{r.one_at_a_time_us / r.c_block_us:.2f}x"
        motion = "-" if np.isnan(r.c_motion_us) else f"{r.c_motion_us:.3f} ({100 * r.motion_valid_fraction:.0f} %)"
        lines.append(f"| {r.scene} | {r.obstacles} | {100 * r.valid_fraction:.1f} % | {r.one_at_a_time_us:.3f} | "
                     f"{r.block_us:.3f} | {c} | {ratio} | {r.disagreements}, "
                     f"{'-' if r.c_disagreements is None else r.c_disagreements} of {r.states:,} | {motion} |")
    lanes = sorted({r.c_lanes for r in rows if r.c_lanes})
    variant = f"the C kernel's {'/'.join(map(str, lanes))}-lane variant" if lanes else "no C kernel"
    return "\n".join(lines) + ("\n\n(CPU time, medians of 3 passes over the same seeded uniform states, one thread; "
                               f"{variant}; 'C motions': motions of {MOTION_LENGTH:g} rad from each state in a seeded "
                               "direction, checked as the planners check them (a block to its first contact, as VAMP "
                               "answers a block), per state evaluated; '-': not a sphere-model robot, which the C "
                               "kernel does not serve)")