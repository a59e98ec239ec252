"""Many seeded rows, the cycle options one at a time, and where every second of a cycle goes."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from .._robot import Robot
from ._cycle import CYCLE_BUDGET_S, PAPER_FIELD_CYCLE_S, PAPER_FIELD_SUCCESS, RowResult, simulate_row
from ._problem import CycleSettings
from ._row import generate_row

#: the time-aware cycle's options, in the order the waterfall adds them (label, settings changed)
#: (the waterfall starts from the settings given: `harvest-row --no-smooth --waterfall` from today's)
CYCLE_OPTIONS: tuple[tuple[str, dict[str, Any]], ...] = (
    ("smoothing", {"smooth": True}),
    ("crate -> next fruit", {"chain_fruits": True}),
    ("pipelined planning", {"pipeline": True}),
    ("time-aware IK", {"ik_choice": "time"}),
)


def option_on(settings: CycleSettings, change: dict[str, Any]) -> bool:
    """Whether `settings` already has the option `change` (a `CYCLE_OPTIONS` entry's settings)."""
    return all(getattr(settings, k) == v for k, v in change.items())


def all_options(settings: CycleSettings) -> CycleSettings:
    """`settings` with every option of `CYCLE_OPTIONS` on."""
    changes: dict[str, Any] = {}
    for _, change in CYCLE_OPTIONS:
        changes.update(change)
    return dataclasses.replace(settings, **changes)


def simulate_rows(robot: Robot, seeds: list[int], length_m: float, settings: CycleSettings,
                  progress: Callable[[int, int, RowResult], None] | None = None) -> list[RowResult]:
    """One seeded row (`generate_row(seed, length_m)`) per seed, each harvested with `settings` (the
    planner and IK seeded by the row's seed)."""
    results = []
    for k, seed in enumerate(seeds):
        results.append(simulate_row(robot, generate_row(seed, length_m=length_m),
                                    dataclasses.replace(settings, seed=seed)))
        if progress is not None:
            progress(k + 1, len(seeds), results[-1])
    return results


@dataclass(frozen=True)
class RowsSummary:
    """Across rows: fruits, those the generator made reachable, harvested; cycle time per harvested
    fruit (median, 90th percentile) [s]; fruits per hour (all attempts' time counted); the mean
    parts of a harvested fruit's cycle [s]; every failure among the reachable fruits with its reason."""

    rows: int
    fruits: int
    reachable: int
    harvested: int
    cycle_median_s: float
    cycle_p90_s: float
    fruits_per_hour: float
    parts_s: dict[str, float]
    failures: list[str]

    @property
    def success_rate(self) -> float:
        """Harvested among the reachable fruits."""
        return self.harvested / self.reachable if self.reachable else float("nan")


def cycle_parts(pick) -> dict[str, float]:
    """Where a pick's cycle time goes [s]: the motion of each leg, cut and release, and the IK and
    computation the robot waits for (the parts add up to `cycle_time_s`)."""
    parts = {f"motion: {leg.name}": leg.duration_s for leg in pick.legs}
    parts["cut + release"] = pick.fixed_time_s if pick.success else 0.0
    parts["IK (exposed)"] = pick.ik_time_s - pick.ik_hidden_s
    parts["planning + trajectory (exposed)"] = pick.exposed_compute_time_s
    if pick.given_up_s:
        parts["given-up approach from the crate"] = pick.given_up_s
    return parts


def summarize_rows(results: list[RowResult]) -> RowsSummary:
    """The `RowsSummary` of harvested rows."""
    picks = [p for r in results for p in r.picks]
    reachable = [p for p in picks if p.category != "unreachable"]
    harvested = [p for p in picks if p.success]
    cycles = np.array([p.cycle_time_s for p in harvested]) if harvested else np.array([np.nan])
    spent = sum(p.cycle_time_s for p in picks)
    parts: dict[str, float] = {}
    for p in harvested:
        for name, value in cycle_parts(p).items():
            parts[name] = parts.get(name, 0.0) + value / len(harvested)
    return RowsSummary(len(results), len(picks), len(reachable), len(harvested), float(np.median(cycles)),
                       float(np.percentile(cycles, 90)), 3600.0 * len(harvested) / spent if spent > 0 else 0.0,
                       parts, [f"{p.fruit} ({p.category}): {p.outcome}: {p.reason}" for p in reachable if not p.success])


def waterfall(robot: Robot, seeds: list[int], length_m: float, settings: CycleSettings,
              progress: Callable[[str], None] | None = None) -> list[tuple[str, RowsSummary]]:
    """The rows harvested with `settings`, then with each option of `CYCLE_OPTIONS` that is not on yet
    added in turn: [(label, summary), ...], 'as given' first."""
    steps = [("as given", settings)]
    current = settings
    for label, change in CYCLE_OPTIONS:
        if option_on(current, change):
            continue  # already on in the settings given
        current = dataclasses.replace(current, **change)
        steps.append((f"+ {label}", current))
    out = []
    for label, step in steps:
        out.append((label, summarize_rows(simulate_rows(robot, seeds, length_m, step))))
        if progress is not None:
            progress(label)
    return out


def rows_table(summary: RowsSummary) -> str:
    """The summary against the field test and the requirement, as a Markdown table."""
    lines = ["| measure | harvestbench (simulated) | IMAG field test 2001 | requirement |", "|---|---|---|---|",
             f"| harvested among reachable fruits | {100 * summary.success_rate:.1f} % ({summary.harvested}/"
             f"{summary.reachable}; {summary.fruits} fruits in {summary.rows} rows) | {100 * PAPER_FIELD_SUCCESS:.0f} % "
             "| |",
             f"| cycle per harvested fruit, median / 90th percentile | {summary.cycle_median_s:.1f} / "
             f"{summary.cycle_p90_s:.1f} s | {PAPER_FIELD_CYCLE_S:.0f} s | {CYCLE_BUDGET_S:.0f} s |",
             f"| fruits per hour (all attempts counted) | {summary.fruits_per_hour:.0f} | "
             f"{3600 * PAPER_FIELD_SUCCESS / PAPER_FIELD_CYCLE_S:.0f} | |"]
    return "\n".join(lines)


def speed_sweep(results: list[RowResult], speeds: list[float]) -> list[tuple[float, float, float, float]]:
    """(speed, median cycle [s], 90th percentile [s], share of harvested fruits within the requirement)
    of the harvested fruits were the arm `speed` times as fast (`PickResult.cycle_time_at`)."""
    picks = [p for r in results for p in r.picks if p.success]
    out = []
    for speed in speeds:
        cycles = np.array([p.cycle_time_at(speed) for p in picks]) if picks else np.array([np.nan])
        out.append((speed, float(np.median(cycles)), float(np.percentile(cycles, 90)),
                    float(np.mean(cycles <= CYCLE_BUDGET_S))))
    return out
