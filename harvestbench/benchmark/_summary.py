"""From trial rows to comparison tables (pandas)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..harvest import CYCLE_BUDGET_S


def rows_frame(rows: list[dict]) -> pd.DataFrame:
    """The trial rows as a DataFrame (one row per trial)."""
    return pd.DataFrame(rows)


#: the row columns the summary computes with, read as numbers
NUMERIC_COLUMNS = ("time_limit_s", "planning_time_s", "solve_time_s", "revalidation_time_s", "states_checked",
                   "path_length_raw", "path_length_simplified",
                   "trajectory_duration_s", "trajectory_compute_time_s", "cycle_time_s")


def _measure(value) -> float:
    """A row's measured value as a float: a finite, non-negative number, else missing (NaN)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return np.nan
    try:
        value = float(value)
    except OverflowError:
        return np.nan
    return value if np.isfinite(value) and value >= 0 else np.nan


def normalized(trials: pd.DataFrame) -> pd.DataFrame:
    """The rows with `NUMERIC_COLUMNS` as numbers (text a hand-edited row holds counts as missing) and
    `success` as a bool (only a real `true` is a success)."""
    df = trials.copy()
    for column in NUMERIC_COLUMNS:
        df[column] = df[column].map(_measure) if column in df else np.nan
    df["success"] = df["success"].map(lambda v: v is True) if "success" in df else False
    return df


def summarize(trials: pd.DataFrame) -> pd.DataFrame:
    """Per scenario x planner label: runs, successes, success rate and time statistics.

    Planning times of failed trials count at their time limit (so that medians and quartiles are
    not flattered by dropping failures); `censored` says how many such times there are.
    """
    if trials.empty:
        return pd.DataFrame()
    df = normalized(trials)
    limit = df["time_limit_s"]
    measured = df["planning_time_s"]
    df["time_at_limit_s"] = np.where(df["success"], measured, np.maximum(limit, measured.fillna(limit)))
    groups = df.groupby(["scenario", "planner_label"], sort=False)
    out = groups.agg(
        runs=("success", "size"),
        solved=("success", "sum"),
        planning_time_median_s=("time_at_limit_s", "median"),
        planning_time_q1_s=("time_at_limit_s", lambda s: s.quantile(0.25)),
        planning_time_q3_s=("time_at_limit_s", lambda s: s.quantile(0.75)),
        planning_time_p95_s=("time_at_limit_s", lambda s: s.quantile(0.95)),
        solve_time_median_s=("solve_time_s", "median"),
        revalidation_time_median_s=("revalidation_time_s", "median"),
        states_checked_median=("states_checked", "median"),
        path_length_raw_median=("path_length_raw", "median"),
        path_length_simplified_median=("path_length_simplified", "median"),
        trajectory_duration_median_s=("trajectory_duration_s", "median"),
        trajectory_compute_median_s=("trajectory_compute_time_s", "median"),
        cycle_time_median_s=("cycle_time_s", "median"),
    )
    out["success_rate"] = out["solved"] / out["runs"]
    out["censored"] = out["runs"] - out["solved"]
    statuses = groups["status"].agg(lambda s: ", ".join(f"{k} {v}" for k, v in s.value_counts().items()))
    out["statuses"] = statuses
    if "revalidated" in df:
        out["revalidation_failures"] = groups["revalidated"].agg(lambda s: int((s == False).sum()))  # noqa: E712
    if "reproducible" in df:  # a planner is reproducible when every trial that ran it says so
        out["reproducible"] = groups["reproducible"].agg(lambda s: bool(s.dropna().astype(bool).all()))
    if "seed_took_effect" in df:
        out["seed_not_effective"] = groups["seed_took_effect"].agg(lambda s: int((s == False).sum()))  # noqa: E712
    order = ["runs", "solved", "success_rate", "planning_time_median_s", "planning_time_q1_s", "planning_time_q3_s",
             "planning_time_p95_s", "censored", "solve_time_median_s", "revalidation_time_median_s",
             "states_checked_median", "path_length_raw_median",
             "path_length_simplified_median", "trajectory_duration_median_s", "trajectory_compute_median_s",
             "cycle_time_median_s", "revalidation_failures", "reproducible", "seed_not_effective", "statuses"]
    return out[[c for c in order if c in out]].reset_index()


def format_table(summary: pd.DataFrame) -> str:
    """A compact Markdown table of a summary for the terminal and notes."""
    if summary.empty:
        return "(no trials)"
    view = pd.DataFrame({
        "scenario": summary["scenario"],
        "planner": summary["planner_label"],
        "success": [f"{s}/{r}" for s, r in zip(summary["solved"], summary["runs"])],
        "time median [s]": summary["planning_time_median_s"].map(lambda v: f"{v:.3f}"),
        "time IQR [s]": [f"{a:.3f}-{b:.3f}" for a, b in zip(summary["planning_time_q1_s"], summary["planning_time_q3_s"])],
        "time p95 [s]": summary["planning_time_p95_s"].map(lambda v: f"{v:.3f}"),
        "solve median [s]": summary["solve_time_median_s"].map(lambda v: "-" if pd.isna(v) else f"{v:.4f}"),
        "states median": summary["states_checked_median"].map(lambda v: "-" if pd.isna(v) else f"{v:.0f}"),
        "length raw": summary["path_length_raw_median"].map(lambda v: "-" if pd.isna(v) else f"{v:.2f}"),
        "length simpl.": summary["path_length_simplified_median"].map(lambda v: "-" if pd.isna(v) else f"{v:.2f}"),
        "motion [s]": summary["trajectory_duration_median_s"].map(lambda v: "-" if pd.isna(v) else f"{v:.2f}"),
        "leg time [s]": summary["cycle_time_median_s"].map(lambda v: "-" if pd.isna(v) else f"{v:.2f}"),
        "reproducible": summary["reproducible"].map(lambda v: "yes" if v else "no")
        if "reproducible" in summary else "-",
        "statuses": summary["statuses"],
    })
    return view.to_markdown(index=False) if _has_tabulate() else view.to_string(index=False)


def seed_warning(trials: pd.DataFrame) -> str:
    """A warning naming how many trials ran with a seed that did not take effect ('' when none did)."""
    if trials.empty or "seed_took_effect" not in trials:
        return ""
    bad = int((trials["seed_took_effect"] == False).sum())  # noqa: E712
    if not bad:
        return ""
    return (f"WARNING: in {bad} of {len(trials)} trials the seed did not take effect (OMPL's random source had "
            "been used before in their process): those rows are not reproducible from their seeds, and rows with "
            "different seeds may be copies of one run. Rerun them with `harvestbench bench` (every trial in a "
            "fresh process).")


def _has_tabulate() -> bool:
    try:
        import tabulate  # noqa: F401
    except ImportError:
        return False
    return True


def harvest_cycle_table(summary: pd.DataFrame, approach: str = "harvest_approach",
                        retreat: str = "harvest_retreat") -> pd.DataFrame:
    """Per planner label: median leg times of the approach and the retreat and their sum against the
    paper's cycle budget (`CYCLE_BUDGET_S`).

    A leg's time is planning + simplification + trajectory computation + motion (medians over the
    solved trials). Empty when the summary lacks either scenario.
    """
    if summary.empty or not {approach, retreat} <= set(summary["scenario"]) \
            or summary["cycle_time_median_s"].isna().all():
        return pd.DataFrame()
    rows = []
    for label, group in summary.groupby("planner_label", sort=False):
        legs = group.set_index("scenario")
        if approach not in legs.index or retreat not in legs.index:
            continue
        a, r = legs.loc[approach], legs.loc[retreat]
        total = a["cycle_time_median_s"] + r["cycle_time_median_s"]
        rows.append({
            "planner": label, "approach success": f"{a['solved']}/{a['runs']}", "retreat success": f"{r['solved']}/{r['runs']}",
            "approach motion [s]": a["trajectory_duration_median_s"], "retreat motion [s]": r["trajectory_duration_median_s"],
            "approach leg [s]": a["cycle_time_median_s"], "retreat leg [s]": r["cycle_time_median_s"],
            "approach + retreat [s]": total,
            f"vs {CYCLE_BUDGET_S:g} s": "-" if pd.isna(total) else ("within" if total <= CYCLE_BUDGET_S else "over"),
        })
    return pd.DataFrame(rows).round(3)
