"""`harvestbench report RUN_DIR`: tables (Markdown, CSV, LaTeX), figures and the Planner Arena export."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .._render import new_figure, save_figure
from ._arena import build_database, write_logs
from ._store import RunStore
from ._summary import format_table, harvest_cycle_table, normalized, seed_warning, summarize

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Report:
    """What `build_report` wrote, and the tables themselves; `warning` names lines of the run that are
    not rows and trials whose seed did not take effect ('' when there are none)."""

    trials: pd.DataFrame
    summary: pd.DataFrame
    markdown: str
    files: list[Path]
    warning: str = ""


def unreadable_warning(store: RunStore) -> str:
    """A warning naming the lines of `trials.jsonl` that the last read left out ('' when none)."""
    if not store.unreadable:
        return ""
    lines = ", ".join(f"{n} ({why})" for n, why in store.unreadable[:8])
    more = f" and {len(store.unreadable) - 8} more" if len(store.unreadable) > 8 else ""
    return (f"WARNING: {len(store.unreadable)} line(s) of {store.trials_path} are not trial rows and are left "
            f"out of this report: line {lines}{more}.")


def _latex(summary: pd.DataFrame) -> str:
    cols = ["scenario", "planner_label", "runs", "solved", "planning_time_median_s", "planning_time_q1_s",
            "planning_time_q3_s", "planning_time_p95_s", "trajectory_duration_median_s", "cycle_time_median_s"]
    heads = ["scenario", "planner", "runs", "solved", "median [s]", "Q1 [s]", "Q3 [s]", "p95 [s]",
             "motion [s]", "leg [s]"]

    def cell(v):
        if isinstance(v, float):
            return "--" if np.isnan(v) else f"{v:.3f}"
        return str(v).replace("_", r"\_")

    lines = [r"\begin{tabular}{ll" + "r" * (len(cols) - 2) + "}", r"\hline", " & ".join(heads) + r" \\", r"\hline"]
    for _, row in summary.iterrows():
        lines.append(" & ".join(cell(row[c]) for c in cols) + r" \\")
    lines += [r"\hline", r"\end{tabular}"]
    return "\n".join(lines) + "\n"


def _figures(trials: pd.DataFrame, folder: Path) -> list[Path]:
    files = []
    scenarios = list(dict.fromkeys(trials["scenario"]))
    labels = list(dict.fromkeys(trials["planner_label"]))
    n = len(scenarios)
    times = pd.to_numeric(trials["planning_time_s"], errors="coerce")
    limit = trials["time_limit_s"].astype(float)
    shown = np.where(trials["success"].astype(bool), times, np.maximum(limit, times.fillna(limit)))
    trials = trials.assign(shown_time_s=shown)

    fig = new_figure(figsize=(4.5 * n, 4.2))
    axes = fig.subplots(1, n, squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        data = trials[trials["scenario"] == scenario]
        for k, label in enumerate(labels):
            d = data[data["planner_label"] == label]
            if d.empty:
                continue
            ok = d[d["success"].astype(bool)]
            bad = d[~d["success"].astype(bool)]
            if len(ok):
                ax.boxplot([ok["shown_time_s"]], positions=[k], widths=0.5, showfliers=False)
            jitter = np.linspace(-0.15, 0.15, max(1, len(d)))[: len(ok)]
            ax.plot(k + jitter, ok["shown_time_s"], ".", color="#1f77b4", alpha=0.7)
            ax.plot(np.full(len(bad), k), bad["shown_time_s"], "x", color="#d62728", ms=8,
                    label="failed (at the limit)" if k == 0 and len(bad) else None)
        ax.set_yscale("log")
        ax.set_xticks(range(len(labels)), labels, rotation=30, fontsize=8)
        ax.set_title(scenario, fontsize=10)
        ax.set_ylabel("planning time [s]")
        ax.grid(alpha=0.3, which="both")
    fig.suptitle("planning time per planner (log scale; red x: failures, counted at the time limit)")
    files.append(save_figure(fig, folder / "planning_time.png"))

    fig = new_figure(figsize=(4.5 * n, 3.8))
    axes = fig.subplots(1, n, squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        data = trials[trials["scenario"] == scenario]
        rates = [data[data["planner_label"] == l]["success"].astype(bool).mean() if (data["planner_label"] == l).any()
                 else 0.0 for l in labels]
        ax.bar(range(len(labels)), [100 * r for r in rates], color="#2ca02c")
        ax.set_xticks(range(len(labels)), labels, rotation=30, fontsize=8)
        ax.set_ylim(0, 105)
        ax.set_ylabel("success [%]")
        ax.set_title(scenario, fontsize=10)
    files.append(save_figure(fig, folder / "success_rate.png"))

    fig = new_figure(figsize=(4.5 * n, 3.8))
    axes = fig.subplots(1, n, squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        data = trials[trials["scenario"] == scenario]
        tmax = float(data["time_limit_s"].max())
        grid = np.logspace(-3, np.log10(tmax), 200)
        for label in labels:
            d = data[data["planner_label"] == label]
            if d.empty:
                continue
            solved = np.sort(pd.to_numeric(d[d["success"].astype(bool)]["planning_time_s"], errors="coerce").dropna())
            ax.plot(grid, [np.searchsorted(solved, t, side="right") / len(d) for t in grid], label=label)
        ax.set_xscale("log")
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("fraction solved")
        ax.set_title(scenario, fontsize=10)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    files.append(save_figure(fig, folder / "time_to_solution.png"))
    return files


def build_report(run_dir: str | Path, figures: bool = True, arena: bool = True) -> Report:
    """Tables, figures and the Planner Arena export of a run folder (written into it)."""
    store = RunStore(run_dir)
    meta = store.meta()
    trials = pd.DataFrame(store.rows())
    if not trials.empty:
        trials = normalized(trials)
    summary = summarize(trials)
    warnings = [w for w in (unreadable_warning(store), seed_warning(trials)) if w]
    warning = " ".join(warnings)
    markdown = format_table(summary)
    if warning:
        markdown = f"**{warning}**\n\n{markdown}"
        log.warning("%s: %s", store.folder, warning)
    cycle = harvest_cycle_table(summary)
    if not cycle.empty:
        markdown += "\n\nHarvest cycle (approach + retreat, medians; leg = planning + computation + motion):\n\n"
        markdown += cycle.to_markdown(index=False)
    folder = store.folder
    files = []
    (folder / "summary.md").write_text(markdown + "\n")
    summary.to_csv(folder / "summary.csv", index=False)
    (folder / "summary.tex").write_text(_latex(summary) if not summary.empty else "")
    files += [folder / "summary.md", folder / "summary.csv", folder / "summary.tex"]
    if not trials.empty and figures:
        files += _figures(trials, folder)
    if not trials.empty and arena:
        logs = write_logs(trials, meta, folder / "arena")
        files += logs + [build_database(logs, folder / "arena" / "benchmark.db")]
    log.info("report of %s: %d trials", folder, len(trials))
    return Report(trials, summary, markdown, files, warning)
