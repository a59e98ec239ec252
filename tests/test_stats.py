"""Intervals and pairwise tests of the benchmark tables, and the tables' shape."""

import numpy as np
import pandas as pd
import pytest

from harvestbench.benchmark._stats import (bootstrap_median_interval, pairwise_comparisons, smallest_p,
                                           wilson_interval)
from harvestbench.benchmark._summary import format_table, sig3, summarize
from _limits import GENEROUS_LIMIT_S


def test_wilson_intervals_match_the_closed_form():
    assert wilson_interval(3, 3) == pytest.approx((0.4385, 1.0), abs=1e-4)
    assert wilson_interval(0, 3) == pytest.approx((0.0, 0.5615), abs=1e-4)
    low, high = wilson_interval(50, 100)
    assert low == pytest.approx(0.4038, abs=1e-4) and high == pytest.approx(0.5962, abs=1e-4)
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_the_bootstrap_interval_is_seeded_and_holds_the_median():
    x = np.random.default_rng(1).lognormal(0, 1, 25)
    a, b = bootstrap_median_interval(x), bootstrap_median_interval(x)
    assert a == b and a[0] <= np.median(x) <= a[1] and a[0] < a[1]
    assert bootstrap_median_interval([2.0]) == (2.0, 2.0)
    assert all(np.isnan(bootstrap_median_interval([])))


def _trials(times_a, times_b, scenario="s"):
    rows = [{"scenario": scenario, "planner_label": "a", "time_at_limit_s": t} for t in times_a]
    return pd.DataFrame(rows + [{"scenario": scenario, "planner_label": "b", "time_at_limit_s": t} for t in times_b])


def test_pairwise_comparisons_call_a_difference_only_where_the_seeds_allow_it():
    rng = np.random.default_rng(0)
    big = pairwise_comparisons(_trials(rng.uniform(1, 2, 10), rng.uniform(5, 6, 10)))
    assert big.loc[0, "p_value"] < 0.001 and big.loc[0, "verdict"] == "a faster"
    small = pairwise_comparisons(_trials([1.0, 1.1, 1.2], [5.0, 5.1, 5.2]))
    assert small.loc[0, "p_value"] == pytest.approx(0.1) and "not distinguishable at 3/3 seeds" in small.loc[0, "verdict"]
    assert smallest_p(3, 3) == pytest.approx(0.1) and smallest_p(10, 10) < 1e-4
    same = pairwise_comparisons(_trials([5.0] * 3, [5.0] * 3))
    assert same.loc[0, "p_value"] == 1.0


def test_the_faster_planner_is_told_by_ranks_even_where_the_medians_tie():
    """A solves 8 of 20 runs in 0.5 s, B none: both medians are the 10 s limit, A is faster."""
    pairs = pairwise_comparisons(_trials([0.5] * 8 + [10.0] * 12, [10.0] * 20))
    assert pairs.loc[0, "median_a_s"] == pairs.loc[0, "median_b_s"] == 10.0
    assert pairs.loc[0, "p_value"] < 0.05 and pairs.loc[0, "verdict"] == "a faster"
    reverse = pairwise_comparisons(_trials([10.0] * 20, [0.5] * 8 + [10.0] * 12))
    assert reverse.loc[0, "verdict"] == "b faster"


def test_malformed_cost_records_are_missing_not_a_crash():
    from harvestbench.benchmark._summary import normalized

    rows = pd.DataFrame({"scenario": ["s"] * 4, "planner_label": ["a"] * 4, "success": [True] * 4,
                         "status": ["solved"] * 4, "time_limit_s": [1.0] * 4, "planning_time_s": [0.5] * 4,
                         "best_cost_progress": [[[0.1]], [1, 2], "x", [[0.2, 3.0], [0.4, 2.5]]]})
    assert list(normalized(rows)["best_cost_progress"][:3]) == [None, None, None]
    summary = summarize(rows)
    assert summary.loc[0, "best_cost_first_median"] == 3.0 and summary.loc[0, "best_cost_final_median"] == 2.5


def test_three_significant_figures_without_exponents():
    assert [sig3(v) for v in (0.000123456, 0.0123456, 1.23456, 12.3456, 123.456, 123456.0)] == \
        ["0.000123", "0.0123", "1.23", "12.3", "123", "123,456"]
    assert sig3(float("nan")) == "-" and sig3(0.00241, 1e3) == "2.41"


def test_the_default_table_fits_120_columns_and_marks_unsolved_cells():
    rows = []
    for planner, ok in (("rrt_connect_native", True), ("astar", False)):
        for seed in range(3):
            rows.append({"scenario": "harvest_approach", "planner_label": planner, "seed": seed, "success": ok,
                         "status": "solved" if ok else "timeout", "time_limit_s": 5.0,
                         "planning_time_s": 0.002 + 0.001 * seed if ok else 5.01, "states_checked": 700 + seed,
                         "path_length_raw": 8.9 if ok else None, "trajectory_duration_s": 2.3 if ok else None,
                         "cycle_time_s": 2.4 if ok else None, "solve_time_s": 0.004, "revalidation_time_s": 0.002})
    text = format_table(summarize(pd.DataFrame(rows)))
    table = [line for line in text.splitlines() if line.startswith("|")]
    assert len(table) == 4 and max(len(line) for line in table) <= 120
    astar = next(line for line in table if "astar" in line)
    assert "0/3 [0-56%]" in astar and "5,010 [" in astar and astar.rstrip(" |").endswith("-")
    assert "3/3 [44-100%]" in table[2] and "3.00 [" in table[2]  # median of 2, 3, 4 ms
    assert "counted at its time limit" in text and "harvest_approach / astar: timeout 3" in text


@pytest.mark.slow
def test_an_anytime_run_records_its_best_cost_over_time():
    import harvestbench as hb
    from harvestbench.benchmark._report import best_cost_curve

    s = hb.load_scenario("paper_2dof")  # 2-D: a first solution and improvements in milliseconds
    result = hb.make_planner("rrt_star", s.context(), stop_at_first_solution=False).plan(
        s.start, s.goal, time_limit_s=2.0, seed=0)
    progress = result.details["cost_progress"]
    assert result.success and len(progress) >= 2  # the first solution and at least one improvement
    times, costs = np.array(progress).T
    assert np.all(np.diff(times) > 0) and times[-1] <= result.planning_time_s and np.all(np.diff(costs) < 0)
    assert costs[-1] == pytest.approx(result.path_length, rel=1e-9)
    curve = best_cost_curve(progress, np.array([0.0, times[0], times[-1] + 1]))
    assert np.isnan(curve[0]) and curve[1] == costs[0] and curve[2] == costs[-1]
    first_only = hb.make_planner("rrt_star", s.context()).plan(s.start, s.goal, time_limit_s=GENEROUS_LIMIT_S, seed=0)
    assert "cost_progress" not in first_only.details  # stopping at the first solution records none


def _cycle_trials(computations: dict[str, list[float]], motion_s: float = 4.0) -> pd.DataFrame:
    """Approach and retreat rows per seed: each leg `motion_s` of motion plus its seed's computation / 2."""
    rows = []
    for label, compute in computations.items():
        for seed, c in enumerate(compute):
            for scenario in ("harvest_approach", "harvest_retreat"):
                rows.append({"scenario": scenario, "planner_label": label, "planner": label, "seed": seed,
                             "success": True, "status": "solved", "time_limit_s": 10.0, "planning_time_s": c / 4,
                             "trajectory_duration_s": motion_s, "cycle_time_s": motion_s + c / 2})
    return pd.DataFrame(rows)


def test_the_cycle_verdict_is_its_intervals_not_a_bit_the_noise_flips():
    """A cycle whose seeds straddle 10 s is undecided; within and over only where the median's interval
    over the seeds is all on one side (the motion here 8 s, cut and release 1.5 s)."""
    from harvestbench.benchmark._summary import cycle_verdict, harvest_cycle_table, normalized

    trials = normalized(_cycle_trials({"steady": [0.1, 0.12, 0.11, 0.1, 0.13], "noisy": [0.3, 0.6, 0.45, 0.7, 0.35],
                                       "slow": [1.0, 1.2, 1.1, 1.3, 1.05]}))
    table = harvest_cycle_table(summarize(trials), trials=trials).set_index("planner")
    assert list(table["vs 10 s"]) == ["within", "undecided", "over"]
    assert table.loc["noisy", "cycle [s]"] == sig3(8.0 + 1.5 + 0.45)  # the medians' sum, as before
    low, high = (float(x) for x in table.loc["noisy", "cycle 95 % interval [s]"].split("-"))
    assert low < 10.0 < high
    assert harvest_cycle_table(summarize(trials)).set_index("planner").loc["noisy", "vs 10 s"] == "within"  # the median alone
    assert cycle_verdict(float("nan"), 1.0) == "-"


def test_the_notes_explain_the_motion_column_only_where_the_table_has_it():
    """Without trajectories (`--no-trajectory`) the motion column is left out, and its note with it."""
    rows = pd.DataFrame({"scenario": ["s"] * 2, "planner_label": ["a"] * 2, "planner": ["a"] * 2, "seed": [0, 1],
                         "success": [True] * 2, "status": ["solved"] * 2, "time_limit_s": [1.0] * 2,
                         "planning_time_s": [0.1, 0.2]})
    without = format_table(summarize(rows))
    assert "motion" not in without
    with_motion = format_table(summarize(rows.assign(trajectory_duration_s=[2.0, 3.0])))
    assert "| motion [s] |" in with_motion and "motion [s]: median trajectory duration" in with_motion
