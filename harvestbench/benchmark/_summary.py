"""From trial rows to comparison tables (pandas)."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd

from ..harvest import CYCLE_BUDGET_S, CycleSettings
from ._stats import LEVEL, bootstrap_median_interval, wilson_interval


def rows_frame(rows: list[dict]) -> pd.DataFrame:
    """The trial rows as a DataFrame (one row per trial)."""
    return pd.DataFrame(rows)


#: the row columns the summary computes with, read as numbers
NUMERIC_COLUMNS = ("time_limit_s", "planning_time_s", "solve_time_s", "plan_cpu_time_s", "revalidation_time_s",
                   "states_checked",
                   "path_length_raw", "path_length_simplified",
                   "trajectory_duration_s", "trajectory_compute_time_s", "cycle_time_s")


def measured(value) -> float:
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
        df[column] = df[column].map(measured) if column in df else np.nan
    df["success"] = df["success"].map(lambda v: v is True) if "success" in df else False
    if "best_cost_progress" in df:  # a list of finite (time [s], cost) pairs, else missing
        df["best_cost_progress"] = df["best_cost_progress"].map(_progress_or_none)
    return df


def _progress_or_none(value):
    if not isinstance(value, list) or not value:
        return None
    pairs = []
    for item in value:
        if not (isinstance(item, list) and len(item) == 2 and all(not np.isnan(measured(v)) for v in item)):
            return None
        pairs.append([float(item[0]), float(item[1])])
    return pairs


def summarize(trials: pd.DataFrame) -> pd.DataFrame:
    """Per scenario x planner label: runs, successes, success rate and time statistics.

    Planning times of failed trials count at their time limit (so that medians and quartiles are
    not flattered by dropping failures); `censored` says how many such times there are. Intervals
    (`LEVEL`): Wilson for the success rate, a seeded bootstrap for the median planning time.
    """
    if trials.empty:
        return pd.DataFrame()
    df = with_censored_times(normalized(trials))
    # the cycle's parts over the same rows: those whose trajectory succeeded (they have a cycle time)
    cycled = df["cycle_time_s"].notna()
    df["cycle_motion_s"] = df["trajectory_duration_s"].where(cycled)
    df["cycle_compute_s"] = (df["cycle_time_s"] - df["trajectory_duration_s"]).where(cycled)
    progress = "best_cost_progress" in df and bool(df["best_cost_progress"].notna().any())
    if progress:
        df["best_cost_first"] = df["best_cost_progress"].map(lambda p: p[0][1] if p is not None else np.nan)
        df["best_cost_final"] = df["best_cost_progress"].map(lambda p: p[-1][1] if p is not None else np.nan)
    groups = df.groupby(["scenario", "planner_label"], sort=False)
    out = groups.agg(
        runs=("success", "size"),
        solved=("success", "sum"),
        planning_time_median_s=("time_at_limit_s", "median"),
        planning_time_q1_s=("time_at_limit_s", lambda s: s.quantile(0.25)),
        planning_time_q3_s=("time_at_limit_s", lambda s: s.quantile(0.75)),
        planning_time_p95_s=("time_at_limit_s", lambda s: s.quantile(0.95)),
        solve_time_median_s=("solve_time_s", "median"),
        plan_cpu_time_median_s=("plan_cpu_time_s", "median"),
        revalidation_time_median_s=("revalidation_time_s", "median"),
        states_checked_median=("states_checked", "median"),
        path_length_raw_median=("path_length_raw", "median"),
        path_length_simplified_median=("path_length_simplified", "median"),
        trajectory_duration_median_s=("trajectory_duration_s", "median"),
        trajectory_compute_median_s=("trajectory_compute_time_s", "median"),
        cycle_time_median_s=("cycle_time_s", "median"),
        cycle_motion_median_s=("cycle_motion_s", "median"),
        cycle_compute_median_s=("cycle_compute_s", "median"),
    )
    out["success_rate"] = out["solved"] / out["runs"]
    wilson = [wilson_interval(int(k), int(n)) for k, n in zip(out["solved"], out["runs"])]
    out["success_ci_low"], out["success_ci_high"] = [w[0] for w in wilson], [w[1] for w in wilson]
    boot = groups["time_at_limit_s"].agg(lambda s: bootstrap_median_interval(s))
    out["planning_time_median_ci_low_s"] = [b[0] for b in boot]
    out["planning_time_median_ci_high_s"] = [b[1] for b in boot]
    out["censored"] = out["runs"] - out["solved"]
    if progress:  # normalized: a list of (time, cost) pairs or None
        out["best_cost_first_median"] = groups["best_cost_first"].median()
        out["best_cost_final_median"] = groups["best_cost_final"].median()
    statuses = groups["status"].agg(lambda s: ", ".join(f"{k} {v}" for k, v in s.value_counts().items()))
    out["statuses"] = statuses
    if "revalidated" in df:
        out["revalidation_failures"] = groups["revalidated"].agg(lambda s: int((s == False).sum()))  # noqa: E712
    if "reproducible" in df:  # a planner is reproducible when every trial that ran it says so
        out["reproducible"] = groups["reproducible"].agg(lambda s: bool(s.dropna().astype(bool).all()))
    if "seed_took_effect" in df:
        out["seed_not_effective"] = groups["seed_took_effect"].agg(lambda s: int((s == False).sum()))  # noqa: E712
    order = ["runs", "solved", "success_rate", "success_ci_low", "success_ci_high", "planning_time_median_s",
             "planning_time_median_ci_low_s", "planning_time_median_ci_high_s", "planning_time_q1_s", "planning_time_q3_s",
             "planning_time_p95_s", "censored", "solve_time_median_s", "plan_cpu_time_median_s",
             "revalidation_time_median_s",
             "states_checked_median", "path_length_raw_median", "best_cost_first_median", "best_cost_final_median",
             "path_length_simplified_median", "trajectory_duration_median_s", "trajectory_compute_median_s",
             "cycle_time_median_s", "cycle_motion_median_s", "cycle_compute_median_s", "revalidation_failures", "reproducible", "seed_not_effective", "statuses"]
    return out[[c for c in order if c in out]].reset_index()


def markdown_table(view: pd.DataFrame) -> str:
    """A DataFrame of text cells as a tight Markdown table (each column as wide as its widest cell)."""
    cells = [[str(c) for c in view.columns]] + [[str(v) for v in row] for row in view.itertuples(index=False)]
    widths = [max(len(r[k]) for r in cells) for k in range(len(view.columns))]
    line = lambda r: "| " + " | ".join(c.ljust(w) for c, w in zip(r, widths)) + " |"  # noqa: E731
    return "\n".join([line(cells[0]), "|" + "|".join("-" * (w + 2) for w in widths) + "|"] + [line(r) for r in cells[1:]])


def with_censored_times(df: pd.DataFrame) -> pd.DataFrame:
    """The rows with `time_at_limit_s`: the planning time of a solved trial, the time limit of a failed one."""
    limit, measured = df["time_limit_s"], df["planning_time_s"]
    return df.assign(time_at_limit_s=np.where(df["success"], measured, np.maximum(limit, measured.fillna(limit))))


def sig3(value: float, scale: float = 1.0) -> str:
    """`value * scale` to 3 significant figures, without exponents ('-' for a missing value)."""
    if value is None or pd.isna(value):
        return "-"
    v = float(value) * scale
    if v == 0:
        return "0"
    if abs(v) >= 100:
        return f"{v:,.0f}"
    digits = max(0, 2 - int(np.floor(np.log10(abs(v)))))
    return f"{v:.{digits}f}"


#: the notes' sentence on the motion column (left out with the column, where no run has a trajectory)
_MOTION_NOTE = "motion [s]: median trajectory duration of the solved runs. "
#: what the default table's columns mean and how failures enter them (printed under the table)
TABLE_NOTES = (
    f"success: solved/runs [{LEVEL:.0%} Wilson interval]. planning [ms]: median over all runs, a failed run counted "
    f"at its time limit [{LEVEL:.0%} bootstrap interval of the median]. states: median states "
    "checked. path [rad, m]: median joint-space length of the solved paths (rad for revolute, m for prismatic joints). "
    f"{_MOTION_NOTE}-: no solved run. Details (statuses, quartiles, solve, re-validation and leg times) are in "
    "summary.csv.")


def format_table(summary: pd.DataFrame) -> str:
    """The default Markdown table of a summary (at most 120 columns for short names), notes under it."""
    if summary.empty:
        return "(no trials)"
    view = pd.DataFrame({
        "scenario": summary["scenario"],
        "planner": summary["planner_label"],
        "success": [f"{s}/{r} [{100 * lo:.0f}-{100 * hi:.0f}%]" for s, r, lo, hi in
                    zip(summary["solved"], summary["runs"], summary["success_ci_low"], summary["success_ci_high"])],
        "planning [ms]": [f"{sig3(m, 1e3)} [{sig3(lo, 1e3)}-{sig3(hi, 1e3)}]" for m, lo, hi in
                          zip(summary["planning_time_median_s"], summary["planning_time_median_ci_low_s"],
                              summary["planning_time_median_ci_high_s"])],
        "states": summary["states_checked_median"].map(sig3),
        "path [rad, m]": summary["path_length_raw_median"].map(sig3),
        "motion [s]": summary["trajectory_duration_median_s"].map(sig3),
    })
    if "best_cost_final_median" in summary:  # anytime runs: the best path length at the first and the last slice
        view["best cost, first -> final"] = [f"{sig3(a)} -> {sig3(b)}" if not pd.isna(b) else "-" for a, b in
                                             zip(summary["best_cost_first_median"], summary["best_cost_final_median"])]
    if view["motion [s]"].eq("-").all():
        view = view.drop(columns=["motion [s]"])
    table = markdown_table(view)
    failures = [f"- {sc} / {pl}: " + ", ".join(p for p in st.split(", ") if not p.startswith("solved "))
                for sc, pl, st, ok, n in zip(summary["scenario"], summary["planner_label"], summary["statuses"],
                                             summary["solved"], summary["runs"]) if ok < n]  # the failed runs only
    notes = TABLE_NOTES if "motion [s]" in view else TABLE_NOTES.replace(_MOTION_NOTE, "")
    if "best_cost_final_median" in summary:
        notes += (" best cost, first -> final: anytime runs (an optimising planner with its whole budget), median "
                  "path length at its first and its last record (best_cost.png)")
    notes += ("\n\nFailures:\n" + "\n".join(failures) if failures else "")
    return f"{table}\n\n{notes}"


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


def cycle_verdict(low: float, high: float, budget_s: float = CYCLE_BUDGET_S, runs: int | None = None) -> str:
    """'within' where the whole interval [low, high] of a cycle [s] is within the budget, 'over' where
    all of it is over, 'undecided' where it straddles the budget or comes from fewer than 2 `runs`
    (one run has no spread); '-': no interval."""
    if pd.isna(low) or pd.isna(high):
        return "-"
    if runs is not None and runs < 2:
        return "undecided"
    return "within" if high <= budget_s else "over" if low > budget_s else "undecided"


def seed_cycles(trials: pd.DataFrame, label: str, approach: str, retreat: str, fixed_s: float) -> np.ndarray:
    """The cycles [s] (approach + retreat + `fixed_s`) of the seeds whose approach and retreat trials
    of planner `label` both have one (solved, with a trajectory)."""
    mine = trials[(trials["planner_label"] == label) & trials["cycle_time_s"].notna()]
    legs = [mine[mine["scenario"] == name].groupby("seed")["cycle_time_s"].first() for name in (approach, retreat)]
    both = legs[0].index.intersection(legs[1].index)
    return (legs[0][both] + legs[1][both]).to_numpy(dtype=float) + fixed_s


def harvest_cycle_table(summary: pd.DataFrame, approach: str = "harvest_approach",
                        retreat: str = "harvest_retreat", trials: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per planner label: the approach + retreat against the paper's cycle budget (`CYCLE_BUDGET_S`),
    split into what does not depend on the computer and what does.

    motion : the two trajectories' durations (deterministic for a reproducible planner);
    cut + release : the fixed task times (`CycleSettings`, assumed);
    computation : planning, simplification and trajectory computation as measured on this machine
    (the robot waits for them); the cycle is their sum. Medians over the solved trials; empty when
    the summary lacks either scenario or has no trajectories. With `trials` (the rows), each seed's
    cycle (its approach + retreat) gives the median cycle's bootstrap interval (`LEVEL`), and the
    verdict against the budget is that interval's (`cycle_verdict`: within, over or undecided), not a
    bit that the machine's noise in the computation flips; without them, the median's side of it.
    """
    if summary.empty or not {approach, retreat} <= set(summary["scenario"]) \
            or summary["cycle_time_median_s"].isna().all():
        return pd.DataFrame()
    fixed = CycleSettings().fixed_time_s
    rows = []
    for label, group in summary.groupby("planner_label", sort=False):
        legs = group.set_index("scenario")
        if approach not in legs.index or retreat not in legs.index:
            continue
        a, r = legs.loc[approach], legs.loc[retreat]
        motion = a["cycle_motion_median_s"] + r["cycle_motion_median_s"]
        computation = a["cycle_compute_median_s"] + r["cycle_compute_median_s"]
        total = motion + fixed + computation
        row = {"planner": label, "solved (a, r)": f"{a['solved']}/{a['runs']}, {r['solved']}/{r['runs']}",
               "motion [s]": sig3(motion), "cut+release [s]": sig3(fixed), "compute [s]": sig3(computation),
               "cycle [s]": sig3(total)}
        verdict = cycle_verdict(total, total)
        if trials is not None:
            cycles = seed_cycles(trials, label, approach, retreat, fixed)
            low, high = bootstrap_median_interval(cycles)
            row[f"cycle {100 * LEVEL:.0f} % interval [s]"] = "-" if pd.isna(low) else f"{sig3(low)}-{sig3(high)}"
            verdict = cycle_verdict(low, high, runs=len(cycles))
        row[f"vs {CYCLE_BUDGET_S:g} s"] = verdict
        row["compute share"] = "-" if pd.isna(total) else f"{100 * computation / total:.0f} %"
        rows.append(row)
    return pd.DataFrame(rows)


#: how the cycle table counts (printed under it)
CYCLE_NOTES = (f"cycle = motion + cut + release + compute (planning, simplification, trajectory computation as "
               f"measured on this machine: the robot waits for them), judged against {CYCLE_BUDGET_S:g} s by the "
               f"median cycle's {100 * LEVEL:.0f} % interval over the seeds (bootstrap): within or over where all of "
               "it is, undecided where it holds the budget (more seeds, or a quieter machine, decide it). Motion is "
               "what the computer does not change; the compute share is what a faster computer would shrink. "
               "-: no solved run.")


_MEMBER = re.compile(r"^(?P<family>.+)-\d{4}$")          # a MoveIt problem: FOLDER-NNNN
_ROW_MEMBER = re.compile(r"^row\d+-.+-(?P<leg>[a-z]+)$")  # a row's problem: row<seed>-<fruit>-<leg>
_PERCEIVED_MEMBER = re.compile(r"^(?P<base>.+)-n(?P<noise>[^-]+)-p(?P<padding>[^-]+)-s\d+$")  # BASE-n<>-p<>-s<seed>


def scenario_family(name: str) -> str:
    """The family a scenario's table name belongs to: FOLDER for a MoveIt problem FOLDER-NNNN,
    'rows: LEG' for a generated row's problems, 'BASE noise N padding P' for a perceived scene's noise
    seeds, else the scenario itself."""
    row = _ROW_MEMBER.match(name)
    if row:
        return f"rows: {row.group('leg')}"
    seen = _PERCEIVED_MEMBER.match(name)
    if seen:
        return f"{seen.group('base')} noise {seen.group('noise')} padding {seen.group('padding')}"
    member = _MEMBER.match(name)
    return member.group("family") if member else name


def has_families(trials: pd.DataFrame) -> bool:
    """Whether some family holds more than one of the trials' scenarios (a table per problem then
    outgrows a screen: the report leads with `family_table`)."""
    if trials.empty:
        return False
    names = pd.Series(trials["scenario"].unique())
    return bool(names.map(scenario_family).value_counts().max() > 1)


def family_table(trials: pd.DataFrame) -> pd.DataFrame:
    """Per family (`scenario_family`) and planner label, in the trials' order: problems, solved/runs
    [Wilson interval], median and 95th percentile of the solved runs' planning time, and the failures
    by status, as the README's MotionBenchMaker table."""
    if trials.empty:
        return pd.DataFrame()
    df = trials.assign(family=trials["scenario"].map(scenario_family))
    rows = []
    for (family, label), d in df.groupby(["family", "planner_label"], sort=False):
        ok = d["success"].astype(bool)
        solved, runs = int(ok.sum()), len(d)
        low, high = wilson_interval(solved, runs)
        times = pd.to_numeric(d.loc[ok, "planning_time_s"], errors="coerce").dropna()
        failures = d.loc[~ok, "status"].fillna("unknown").value_counts()
        rows.append({"family": family, "planner": label, "problems": d["scenario"].nunique(),
                     "success": f"{solved}/{runs} ({100 * solved / runs:.1f} %) [{100 * low:.0f}-{100 * high:.0f}%]",
                     "median planning [ms]": sig3(times.median(), 1e3) if len(times) else "-",
                     "p95 [ms]": sig3(times.quantile(0.95), 1e3) if len(times) else "-",
                     "failures": ", ".join(f"{s} {n}" for s, n in failures.items()) or "-"})
    return pd.DataFrame(rows)


#: how the family table counts (printed under it)
FAMILY_NOTES = (f"A family: a MoveIt folder's problems (FOLDER-NNNN) or a row's legs; a scenario of its own is its own "
                f"family. success: solved/runs [{LEVEL:.0%} Wilson interval]; planning: wall time of the solved runs. "
                "Every problem's own row is in summary.md and summary.csv.")


def perceived_table(trials: pd.DataFrame) -> pd.DataFrame:
    """The perceived-scene trials (rows with `perceived_base`: a trial that crashed counts as a run) per base
    scenario, noise level, padding and planner: runs, plans found on the perceived scene, those that
    collide in the true one (count, rate over the plans found, its Wilson interval), refusals of problems
    the truth allows, and the median true clearance and motion (trajectory duration) of the plans found
    [m, s]. Empty without such trials."""
    if trials.empty or "perceived_base" not in trials:
        return pd.DataFrame()
    df = trials[trials["perceived_base"].notna()]
    rows = []
    keys = ["perceived_base", "perceived_noise_m", "perceived_padding_m", "planner_label"]
    for (base, noise, padding, label), d in df.groupby(keys, sort=True):
        solved = d[d["success"].astype(bool)]
        collided = int((solved["true_collision"] == True).sum())  # noqa: E712
        low, high = wilson_interval(collided, len(solved))
        rows.append({"scenario": base, "noise at 1 m [m]": noise, "padding [m]": padding, "planner": label,
                     "runs": len(d), "solved": len(solved), "collide in truth": collided,
                     "true-collision rate": collided / len(solved) if len(solved) else np.nan,
                     "rate low": low, "rate high": high,
                     "refused, feasible in truth": int((d["perceived_outcome"] == "refused, feasible in truth").sum()),
                     "true clearance [m]": float(pd.to_numeric(solved["true_clearance_m"], errors="coerce").median())
                     if len(solved) else np.nan,
                     "motion [s]": float(pd.to_numeric(solved.get("trajectory_duration_s"), errors="coerce").median())
                     if len(solved) and "trajectory_duration_s" in solved else np.nan})
    return pd.DataFrame(rows)


def padding_needed(table: pd.DataFrame, rate: float = 0.01) -> pd.DataFrame:
    """Per scenario, noise level and planner of a `perceived_table`: the smallest padding [m] from which
    on every padding that found plans has an observed true-collision rate of at most `rate` (NaN:
    none), the Wilson upper bound of the rate there, and the success (solved / runs) it costs."""
    rows = []
    for (base, noise, label), d in table.groupby(["scenario", "noise at 1 m [m]", "planner"], sort=True):
        d = d[d["solved"] > 0].sort_values("padding [m]")  # (a padding that found no plan has no rate)
        ok = d["true-collision rate"] <= rate
        tail = ok[::-1].cumprod()[::-1].astype(bool)  # this padding and every larger one within the rate
        first = d[tail].head(1)
        rows.append({"scenario": base, "noise at 1 m [m]": noise, "planner": label,
                     "padding needed [m]": float(first["padding [m]"].iloc[0]) if len(first) else np.nan,
                     "plans there": int(first["solved"].iloc[0]) if len(first) else 0,
                     "rate high there": float(first["rate high"].iloc[0]) if len(first) else np.nan,
                     "success there": f"{int(first['solved'].iloc[0])}/{int(first['runs'].iloc[0])}" if len(first) else "-"})
    return pd.DataFrame(rows)


#: how the perceived-scene table counts (printed under it)
PERCEIVED_NOTES = (f"noise: the depth error's standard deviation at 1 m (growing with range to the family's exponent, "
                   "2 by default); padding: the clearance kept from the seen cloud's boxes, on top of the scenario's "
                   "own padding. true-collision rate: of the plans found on the perceived scene, those whose path (at "
                   "the re-validation resolution) or trajectory touches a true obstacle "
                   f"[{LEVEL:.0%} Wilson interval]; refused, feasible in truth: no plan on the perceived scene (an "
                   "endpoint inside what was seen, a timeout) where the compiled RRT-Connect solved the true problem "
                   "(5 s); true clearance: median of the plans' smallest distance to the true obstacles; motion: "
                   "median trajectory duration of the plans.")
