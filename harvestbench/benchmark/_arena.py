"""Planner Arena export: the run as OMPL benchmark logs (one experiment per scenario) and the SQLite
database that `ompl_benchmark_statistics` builds from them, for every planner including A*."""

from __future__ import annotations

import contextlib
import io
import logging
import math
from pathlib import Path

import pandas as pd

from ..planners import PlanStatus

log = logging.getLogger(__name__)

STATUSES = [s.value for s in PlanStatus]
#: (column in the trial rows, OMPL property name, type)
PROPERTIES = (
    ("planning_time_s", "time", "REAL"),
    ("solve_time_s", "solve time", "REAL"),
    ("plan_cpu_time_s", "plan cpu time", "REAL"),
    ("revalidation_time_s", "revalidation time", "REAL"),
    ("success", "solved", "BOOLEAN"),
    ("status", "status", "ENUM"),
    ("path_length_raw", "solution length", "REAL"),
    ("path_length_simplified", "simplified solution length", "REAL"),
    ("simplify_time_s", "simplification time", "REAL"),
    ("revalidated", "correct solution", "BOOLEAN"),
    ("states_checked", "states checked", "INTEGER"),
    ("iterations", "iterations", "INTEGER"),
    ("trajectory_duration_s", "trajectory duration", "REAL"),
    ("cycle_time_s", "cycle time", "REAL"),
    ("seed", "seed", "INTEGER"),
)


def _value(column: str, value) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if column == "status":
        return str(STATUSES.index(value)) if value in STATUSES else ""
    if isinstance(value, bool):
        return "1" if value else "0"
    return str(value)


def write_logs(trials: pd.DataFrame, meta: dict, folder: Path) -> list[Path]:
    """One OMPL benchmark log per scenario in `folder`."""
    folder.mkdir(parents=True, exist_ok=True)
    spec = meta.get("spec", {})
    files = []
    for scenario, group in trials.groupby("scenario", sort=False):
        lines = [
            f"harvestbench version {meta.get('versions', {}).get('harvestbench', '0')}",
            f"Experiment {scenario}",
            "0 experiment properties",
            f"Running on {meta.get('host', 'unknown')}",
            f"Starting at {meta.get('started', '')}",
            "<<<|", f"harvestbench spec {spec.get('name', '')}, scenario {scenario}", "|>>>",
            "<<<|", str(meta.get("cpu", "")), "|>>>",
            f"{spec.get('seed', 0)} is the random seed",
            f"{float(group['time_limit_s'].max())} seconds per run",
            "0 MB per run",
            f"{spec.get('runs', len(group))} runs per planner",
            f"{float(pd.to_numeric(group['wall_time_s'], errors='coerce').fillna(0).sum())} seconds spent to collect the data",
            "1 enum type",
            "status|" + "|".join(STATUSES),
            f"{group['planner_label'].nunique()} planners",
        ]
        for label, runs in group.groupby("planner_label", sort=False):
            lines.append(f"geometric_{label}")
            options = runs["options"].iloc[0]
            lines += ["1 common properties", f"options = {options}"]
            lines.append(f"{len(PROPERTIES)} properties for each run")
            lines += [f"{name} {kind}" for _, name, kind in PROPERTIES]
            lines.append(f"{len(runs)} runs")
            for _, row in runs.iterrows():
                lines.append("".join(_value(col, row.get(col)) + "; " for col, _, _ in PROPERTIES))
            lines.append(".")
        path = folder / f"{scenario}.log"
        path.write_text("\n".join(lines) + "\n")
        files.append(path)
    return files


def build_database(logs: list[Path], database: Path) -> Path:
    """The Planner Arena SQLite database, built by OMPL's own `ompl_benchmark_statistics` code."""
    from ompl.tools import computeViews, readBenchmarkLog

    if database.exists():
        database.unlink()
    chatter = io.StringIO()
    with contextlib.redirect_stdout(chatter):  # OMPL's tool prints progress; keep it in the log
        readBenchmarkLog(str(database), [str(p) for p in logs], False)
        computeViews(str(database), False)
    for line in chatter.getvalue().splitlines():
        log.debug("ompl_benchmark_statistics: %s", line)
    return database
