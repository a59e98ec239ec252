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
from ._stats import ALPHA, pairwise_comparisons, wilson_interval
from ._summary import (CYCLE_NOTES, FAMILY_NOTES, PERCEIVED_NOTES, family_table, format_table, harvest_cycle_table,
                       has_families, markdown_table, normalized, padding_needed, perceived_table, scenario_family,
                       seed_warning, sig3, summarize, with_censored_times)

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
    #: what a terminal shows: the markdown, or where families make it long, the per-family table with its
    #: notes (and the warning)
    brief: str = ""


def unreadable_warning(store: RunStore) -> str:
    """A warning naming the lines of `trials.jsonl` that the last read left out ('' when none)."""
    if not store.unreadable:
        return ""
    lines = ", ".join(f"{n} ({why})" for n, why in store.unreadable[:8])
    more = f" and {len(store.unreadable) - 8} more" if len(store.unreadable) > 8 else ""
    return (f"WARNING: {len(store.unreadable)} line(s) of {store.trials_path} are not rows harvestbench wrote for "
            f"this run and are left out of this report: line {lines}{more}.")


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


def seconds_label(value: float, _position=None) -> str:
    """A tick label in plain seconds or milliseconds (0.002 -> '2 ms', 1.5 -> '1.5 s')."""
    if value <= 0:
        return "0"
    if value < 1:
        ms = value * 1e3
        return f"{ms:.3g} ms"
    return f"{value:.3g} s"


def _plain_time_axis(axis, subs: tuple[float, ...] = (1.0, 2.0, 5.0)) -> None:
    """A log time axis labelled in plain units (ms, s) at `subs` of every decade."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    axis.set_major_locator(LogLocator(base=10, subs=subs))
    axis.set_major_formatter(FuncFormatter(seconds_label))
    axis.set_minor_formatter(NullFormatter())


#: panels of a figure at most (the first ones in the spec's order; the title says how many there were)
MAX_PANELS = 16
#: panels in a row of a figure at most
PANEL_COLUMNS = 4


def figure_panels(trials: pd.DataFrame) -> tuple[list[tuple[str, pd.DataFrame]], int]:
    """(title, trials) of each panel: a scenario, or where families hold several (`has_families`) a
    family's problems pooled, in the trials' order, at most `MAX_PANELS`; and how many there would be."""
    pooled = has_families(trials)
    key = trials["scenario"].map(scenario_family) if pooled else trials["scenario"]
    groups = list(dict.fromkeys(key))
    panels = [(f"{g} ({trials.loc[key == g, 'scenario'].nunique()} problems)" if pooled else g, trials[key == g])
              for g in groups[:MAX_PANELS]]
    return panels, len(groups)


def _panel_grid(n: int, of: int, height: float, title: str):
    """A figure of `n` axes (of `of` panels there would be), `PANEL_COLUMNS` a row, each 4.5 in wide
    and `height` tall; the unused axes hidden; the title says where panels were left out."""
    columns = min(n, PANEL_COLUMNS)
    rows = -(-n // columns)
    fig = new_figure(figsize=(4.5 * columns, height * rows + 0.3))
    axes = fig.subplots(rows, columns, squeeze=False).ravel()
    for ax in axes[n:]:
        ax.set_visible(False)
    fig.suptitle(title + (f" (the first {n} of {of} panels)" if of > n else ""))
    return fig, axes[:n]


def _perceived_figure(table: pd.DataFrame, out: Path) -> Path:
    """True-collision rate (over the plans found, Wilson whiskers) and success against padding: a colour
    per noise level, a marker per planner (each planner a little apart on the padding axis, so that
    equal results stay visible), a pair of panels per base scenario, one legend under them."""
    bases = list(dict.fromkeys(table["scenario"]))
    noises = sorted(table["noise at 1 m [m]"].unique())
    planners = list(dict.fromkeys(table["planner"]))
    colours = [f"C{k % 10}" for k in range(len(noises))]
    markers = "osD^vP*X"
    step = 1000 * float(np.diff(sorted(table["padding [m]"].unique())).min()) if table["padding [m]"].nunique() > 1 else 1.0
    fig = new_figure(figsize=(11.0, 3.8 * len(bases) + 1.2))
    axes = fig.subplots(len(bases), 2, squeeze=False)
    for (ax_rate, ax_success), base in zip(axes, bases):
        data = table[table["scenario"] == base]
        for (noise, label), d in data.groupby(["noise at 1 m [m]", "planner"], sort=True):
            d = d.sort_values("padding [m]")
            k = planners.index(label)
            offset = step * 0.12 * (k - (len(planners) - 1) / 2)
            style = dict(color=colours[noises.index(noise)], marker=markers[k % len(markers)], ms=5, lw=1.2)
            found = d[d["solved"] > 0]  # (no plan found: no rate)
            rate = 100 * found["true-collision rate"]
            whiskers = [np.clip(rate - 100 * found["rate low"], 0, None), np.clip(100 * found["rate high"] - rate, 0, None)]
            ax_rate.errorbar(1000 * found["padding [m]"] + offset, rate, yerr=whiskers, capsize=2, **style)
            ax_success.plot(1000 * d["padding [m]"] + offset, 100 * d["solved"] / d["runs"], **style)
        ax_rate.axhline(1.0, color="#d62728", lw=0.8, ls="--")
        ax_rate.set_title(f"{base}: plans that collide in the true scene", fontsize=10)
        ax_rate.set_ylabel("true-collision rate [%]")
        ax_rate.set_ylim(-3, 103)
        ax_success.set_title(f"{base}: problems solved on the perceived scene", fontsize=10)
        ax_success.set_ylabel("success [%]")
        ax_success.set_ylim(-3, 103)
        for ax in (ax_rate, ax_success):
            ax.set_xlabel("padding of what was seen [mm]")
            ax.grid(alpha=0.3)
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=c, lw=2, label=f"noise {1000 * n:g} mm at 1 m") for c, n in zip(colours, noises)]
    handles += [Line2D([], [], color="grey", marker=markers[k % len(markers)], ls="", label=p)
                for k, p in enumerate(planners)]
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 4), fontsize=8, frameon=False)
    fig.suptitle("planning on a camera's cloud, executing in the true scene (whiskers: 95 % Wilson interval; "
                 "dashed: 1 %)", fontsize=10)
    legend_rows = -(-len(handles) // 4)
    return save_figure(fig, out, rect=(0.0, (0.25 * legend_rows + 0.1) / float(fig.get_size_inches()[1]), 1.0,
                                       1.0 - 0.35 / float(fig.get_size_inches()[1])))


def _below_title(fig) -> tuple[float, float, float, float]:
    """The layout rectangle (figure fractions) of a grid's panels: all but the title's 0.35 in at the top."""
    return 0.0, 0.0, 1.0, 1.0 - 0.35 / float(fig.get_size_inches()[1])


def _figures(trials: pd.DataFrame, folder: Path) -> list[Path]:
    """The report's figures of `trials` (normalized, with `time_at_limit_s`): a panel per scenario or
    family (`figure_panels`), in a grid."""
    files = []
    labels = list(dict.fromkeys(trials["planner_label"]))
    panels, of = figure_panels(trials)

    fig, axes = _panel_grid(len(panels), of, 4.4, "planning time per planner and scenario (log scale; box: solved runs)")
    for ax, (scenario, data) in zip(axes, panels):
        for k, label in enumerate(labels):
            d = data[data["planner_label"] == label]
            if d.empty:
                continue
            ok = d[d["success"].astype(bool)]
            bad = d[~d["success"].astype(bool)]
            if len(ok):
                ax.boxplot([ok["time_at_limit_s"]], positions=[k], widths=0.5, showfliers=False)
            jitter = np.linspace(-0.15, 0.15, max(1, len(d)))[: len(ok)]
            ax.plot(k + jitter, ok["time_at_limit_s"], ".", color="#1f77b4", alpha=0.7,
                    label="solved" if len(ok) and "solved" not in ax.get_legend_handles_labels()[1] else None)
            ax.plot(np.full(len(bad), k), bad["time_at_limit_s"], "x", color="#d62728", ms=9, mew=2,
                    label="failed: censored at the limit" if len(bad)
                    and "failed: censored at the limit" not in ax.get_legend_handles_labels()[1] else None)
        limit = float(data["time_limit_s"].max())
        ax.axhline(limit, color="#d62728", lw=0.8, ls="--")
        ax.text(len(labels) - 0.5, limit, "time limit", color="#d62728", fontsize=7, ha="right", va="bottom")
        ax.set_yscale("log")
        _plain_time_axis(ax.yaxis)
        ax.set_xlim(-0.6, len(labels) - 0.4)
        ax.set_xticks(range(len(labels)), labels, rotation=30, fontsize=8)
        ax.set_title(scenario, fontsize=10)
        ax.set_ylabel("planning time")
        ax.grid(alpha=0.3, which="major")
        if ax.get_legend_handles_labels()[1]:
            ax.legend(fontsize=7, loc="center right")
    files.append(save_figure(fig, folder / "planning_time.png", rect=_below_title(fig)))

    fig, axes = _panel_grid(len(panels), of, 4.0, "success rate per planner and scenario (solved/runs on each bar; "
                            "whiskers: 95 % Wilson interval)")
    for ax, (scenario, data) in zip(axes, panels):
        for k, label in enumerate(labels):
            d = data[data["planner_label"] == label]
            if d.empty:
                continue
            solved, runs = int(d["success"].astype(bool).sum()), len(d)
            low, high = wilson_interval(solved, runs)
            rate = 100 * solved / runs
            ax.bar(k, rate, color="#2ca02c", edgecolor="#1a6b1a", width=0.7)
            ax.errorbar(k, rate, yerr=[[max(0.0, rate - 100 * low)], [max(0.0, 100 * high - rate)]], color="black",
                        capsize=4, lw=1)
            if solved == 0:  # a 0 % bar as a red floor, so it is seen
                ax.bar(k, 1.5, color="#d62728", width=0.7)
            ax.text(k, 100 * high + 2, f"{solved}/{runs}", ha="center", va="bottom", fontsize=9,
                    color="#d62728" if solved == 0 else "black", fontweight="bold" if solved == 0 else "normal")
        ax.set_xlim(-0.6, len(labels) - 0.4)
        ax.set_xticks(range(len(labels)), labels, rotation=30, fontsize=8)
        ax.set_ylim(0, 115)
        ax.set_yticks(range(0, 101, 20))
        ax.set_ylabel("success [%]")
        ax.set_title(scenario, fontsize=10)
        ax.grid(alpha=0.3, axis="y")
    files.append(save_figure(fig, folder / "success_rate.png", rect=_below_title(fig)))

    fig, axes = _panel_grid(len(panels), of, 4.0, "runs solved within a planning time")
    for ax, (scenario, data) in zip(axes, panels):
        tmax = float(data["time_limit_s"].max())
        grid = np.logspace(-4, np.log10(tmax), 300)
        for label in labels:
            d = data[data["planner_label"] == label]
            if d.empty:
                continue
            solved = np.sort(pd.to_numeric(d[d["success"].astype(bool)]["planning_time_s"], errors="coerce").dropna())
            ax.plot(grid, [np.searchsorted(solved, t, side="right") / len(d) for t in grid], label=label)
        ax.set_xscale("log")
        ax.set_xlim(grid[0] / 1.6, tmax * 1.6)  # the end decades' labels inside the panel, not in its neighbour's
        _plain_time_axis(ax.xaxis, subs=(1.0,))  # decades only: 1, 2, 5 ran together over 4+ decades
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("planning time")
        ax.set_ylabel("fraction of runs solved")
        ax.set_title(scenario, fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    files.append(save_figure(fig, folder / "time_to_solution.png", rect=_below_title(fig)))
    if "best_cost_progress" in trials:
        anytime = trials[trials["best_cost_progress"].notna()]
        if not anytime.empty:
            files.append(_best_cost_figure(anytime, folder / "best_cost.png"))
    return files


def best_cost_curve(progress: list, grid: np.ndarray) -> np.ndarray:
    """The best cost of one anytime run at each time of `grid` [s] (NaN before its first solution)."""
    times = np.array([p[0] for p in progress])
    costs = np.minimum.accumulate(np.array([p[1] for p in progress]))
    index = np.searchsorted(times, grid, side="right") - 1
    return np.where(index >= 0, costs[np.maximum(index, 0)], np.nan)


def _best_cost_figure(anytime: pd.DataFrame, out: Path) -> Path:
    """Median best path length over time per planner (anytime runs), one panel per scenario."""
    scenarios = list(dict.fromkeys(anytime["scenario"]))
    fig = new_figure(figsize=(min(4.8 * len(scenarios), 40.0), 4.0))
    axes = fig.subplots(1, len(scenarios), squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        data = anytime[anytime["scenario"] == scenario]
        grid = np.linspace(0.0, float(data["time_limit_s"].max()), 200)
        for label, d in data.groupby("planner_label", sort=False):
            curves = np.array([best_cost_curve(p, grid) for p in d["best_cost_progress"]])
            solved = (~np.isnan(curves)).sum(axis=0)
            median = np.array([np.nanmedian(c) if n else np.nan for c, n in zip(curves.T, solved)])
            ax.plot(grid, median, label=f"{label} ({len(d)} runs)")
        ax.set_xlabel("planning time [s]")
        ax.set_ylabel("best path length [rad, m]")
        ax.set_title(scenario, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("best cost over time of the optimising planners run with their whole budget (median of the runs "
                 "with a solution)")
    return save_figure(fig, out)


def run_heading(meta: dict, folder: Path) -> str:
    """The heading of summary.md: the run's name, date, machine, commit, backend and spec fingerprint."""
    spec = meta.get("spec") if isinstance(meta.get("spec"), dict) else {}
    commit = str(meta.get("git_commit") or "unknown")[:10]
    machine = f"{meta.get('host', '?')} ({meta.get('cpu', '?')}, {meta.get('cpu_count', '?')} cores)"
    return (f"# Benchmark {spec.get('name', folder.name)}\n\n{meta.get('started', 'date unknown')} · {machine} · "
            f"commit {commit} · backend {spec.get('backend', '?')} · spec {meta.get('fingerprint', '?')} · "
            f"folder {folder.name}")


def pairwise_markdown(pairs: pd.DataFrame) -> str:
    """The pairwise comparisons as a Markdown table."""
    view = pd.DataFrame({
        "scenario": pairs["scenario"], "A": pairs["planner_a"], "B": pairs["planner_b"],
        "median A [ms]": pairs["median_a_s"].map(lambda v: sig3(v, 1e3)),
        "median B [ms]": pairs["median_b_s"].map(lambda v: sig3(v, 1e3)),
        "p": pairs["p_value"].map(lambda v: f"{v:.3g}"), "verdict": pairs["verdict"]})
    return markdown_table(view)


def _wrap(text: str, width: int = 120) -> str:
    """Prose lines of `text` wrapped to `width` columns (table rows kept as they are)."""
    import textwrap

    out = []
    for line in text.split("\n"):
        if line.startswith("|") or len(line) <= width:
            out.append(line)
        else:
            out.extend(textwrap.wrap(line, width, subsequent_indent="  " if line.startswith("- ") else ""))
    return "\n".join(out)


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
    folder = store.folder
    # the tables: `markdown` (summary.md) and `brief` (the terminal's: where families make the table per
    # problem long, the table per family in its place), the same sections after it
    markdown = brief = format_table(summary)
    if has_families(trials):
        families = f"Per family:\n\n{markdown_table(family_table(trials))}\n\n{FAMILY_NOTES}"
        markdown = f"{families}\n\nPer problem:\n\n{markdown}"
        brief = f"{families}\n\n(every problem's own row: summary.md)"
    if warning:
        markdown, brief = f"**{warning}**\n\n{markdown}", f"**{warning}**\n\n{brief}"
        log.warning("%s: %s", store.folder, warning)
    sections = ""
    perceived = perceived_table(trials)
    if not perceived.empty:
        shown = perceived.assign(**{"true-collision rate": [
            f"{100 * r:.1f} % [{100 * lo:.0f}-{100 * hi:.0f}%]" if not pd.isna(r) else "-"
            for r, lo, hi in zip(perceived["true-collision rate"], perceived["rate low"], perceived["rate high"])]})
        shown = shown.drop(columns=["rate low", "rate high"])
        shown["true clearance [m]"] = shown["true clearance [m]"].map(sig3)
        shown["motion [s]"] = shown["motion [s]"].map(sig3)
        needed = padding_needed(perceived)
        needed["rate high there"] = ["-" if pd.isna(x) else f"{100 * x:.1f} %" for x in needed["rate high there"]]
        sections += ("\n\nPerceived scenes (planned on a camera's cloud, re-checked in the true scene):\n\n"
                     + markdown_table(shown) + "\n\n" + PERCEIVED_NOTES
                     + "\n\nPadding from which the observed true-collision rate is at most 1 % (the plans there and "
                       "the rate's Wilson upper bound: a few plans cannot show 1 %):\n\n" + markdown_table(needed))
    cycle = harvest_cycle_table(summary, trials=trials)
    if not cycle.empty:
        sections += ("\n\nHarvest cycle (approach + retreat, medians of the solved trials):\n\n"
                     + markdown_table(cycle) + "\n\n" + CYCLE_NOTES)
    timed = with_censored_times(trials) if not trials.empty else trials
    pairs = pairwise_comparisons(timed) if not trials.empty else pd.DataFrame()
    pairs_table = pairwise_markdown(pairs) if not pairs.empty else ""
    if not pairs.empty:
        called = int((pairs["p_value"] < ALPHA).sum())
        sections += (f"\n\nPairwise (planning time, failures at the limit; two-sided Mann-Whitney, p < {ALPHA:g} "
                     f"uncorrected): {called} of {len(pairs)} pairs differ; every pair in pairwise.md.")
    markdown, brief = _wrap(markdown + sections), _wrap(brief + sections)
    files = []
    pairs_section = f"\n\n{pairs_table}" if pairs_table and len(pairs) <= 60 else ""
    (folder / "summary.md").write_text(_wrap(run_heading(meta, folder)) + "\n\n" + markdown + pairs_section + "\n")
    summary.to_csv(folder / "summary.csv", index=False)
    (folder / "summary.tex").write_text(_latex(summary) if not summary.empty else "")
    files += [folder / "summary.md", folder / "summary.csv", folder / "summary.tex"]
    if not perceived.empty:
        perceived.to_csv(folder / "perceived.csv", index=False)
        files.append(folder / "perceived.csv")
    if not pairs.empty:
        (folder / "pairwise.md").write_text(pairs_table + "\n")
        pairs.to_csv(folder / "pairwise.csv", index=False)
        files += [folder / "pairwise.md", folder / "pairwise.csv"]
    if not trials.empty and figures:
        files += _figures(timed, folder)
    if not perceived.empty and figures:
        files.append(_perceived_figure(perceived, folder / "perceived.png"))
    if not trials.empty and arena:
        logs = write_logs(trials, meta, folder / "arena")
        files += logs + [build_database(logs, folder / "arena" / "benchmark.db")]
    log.info("report of %s: %d trials", folder, len(trials))
    return Report(trials, summary, markdown, files, warning, brief)
