"""From trial rows to comparison tables (pandas)."""

from __future__ import annotations

import numpy as np
import pandas as pd


def rows_frame(rows: list[dict]) -> pd.DataFrame:
    """The trial rows as a DataFrame (one row per trial)."""
    return pd.DataFrame(rows)


def summarize(trials: pd.DataFrame) -> pd.DataFrame:
    """Per scenario x planner label: runs, successes, success rate and time statistics.

    Planning times of failed trials count at their time limit (so that medians and quartiles are
    not flattered by dropping failures); `censored` says how many such times there are.
    """
    if trials.empty:
        return pd.DataFrame()
    df = trials.copy()
    limit = df["time_limit_s"].astype(float)
    measured = pd.to_numeric(df["planning_time_s"], errors="coerce")
    df["time_at_limit_s"] = np.where(df["success"].astype(bool), measured, np.maximum(limit, measured.fillna(limit)))
    groups = df.groupby(["scenario", "planner_label"], sort=False)
    out = groups.agg(
        runs=("success", "size"),
        solved=("success", "sum"),
        planning_time_median_s=("time_at_limit_s", "median"),
        planning_time_q1_s=("time_at_limit_s", lambda s: s.quantile(0.25)),
        planning_time_q3_s=("time_at_limit_s", lambda s: s.quantile(0.75)),
        planning_time_p95_s=("time_at_limit_s", lambda s: s.quantile(0.95)),
        states_checked_median=("states_checked", "median"),
        path_length_raw_median=("path_length_raw", "median"),
        path_length_simplified_median=("path_length_simplified", "median"),
    )
    out["success_rate"] = out["solved"] / out["runs"]
    out["censored"] = out["runs"] - out["solved"]
    statuses = groups["status"].agg(lambda s: ", ".join(f"{k} {v}" for k, v in s.value_counts().items()))
    out["statuses"] = statuses
    if "revalidated" in df:
        out["revalidation_failures"] = groups["revalidated"].agg(lambda s: int((s == False).sum()))  # noqa: E712
    order = ["runs", "solved", "success_rate", "planning_time_median_s", "planning_time_q1_s", "planning_time_q3_s",
             "planning_time_p95_s", "censored", "states_checked_median", "path_length_raw_median",
             "path_length_simplified_median", "revalidation_failures", "statuses"]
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
        "states median": summary["states_checked_median"].map(lambda v: "-" if pd.isna(v) else f"{v:.0f}"),
        "length raw": summary["path_length_raw_median"].map(lambda v: "-" if pd.isna(v) else f"{v:.2f}"),
        "length simpl.": summary["path_length_simplified_median"].map(lambda v: "-" if pd.isna(v) else f"{v:.2f}"),
        "statuses": summary["statuses"],
    })
    return view.to_markdown(index=False) if _has_tabulate() else view.to_string(index=False)


def _has_tabulate() -> bool:
    try:
        import tabulate  # noqa: F401
    except ImportError:
        return False
    return True
