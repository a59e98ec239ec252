"""Statistics a reviewer asks of a benchmark table: intervals for success rates and medians, and
pairwise tests, so that a table of a few seeds does not read as a ranking."""

from __future__ import annotations

import math
from itertools import combinations

import numpy as np
import pandas as pd

#: confidence level of every interval
LEVEL = 0.95
#: bootstrap resamples of a median (seeded: the same rows give the same interval)
RESAMPLES = 2000
#: a pair's difference is called where its p-value is below this (uncorrected for the number of pairs)
ALPHA = 0.05


def wilson_interval(successes: int, runs: int, level: float = LEVEL) -> tuple[float, float]:
    """Wilson score interval (low, high) of a success rate, in [0, 1]; (0, 1) for no runs."""
    if runs <= 0:
        return 0.0, 1.0
    from scipy.stats import norm

    z = float(norm.ppf(0.5 + level / 2))
    p = successes / runs
    centre = (p + z * z / (2 * runs)) / (1 + z * z / runs)
    half = z * math.sqrt(p * (1 - p) / runs + z * z / (4 * runs * runs)) / (1 + z * z / runs)
    return max(0.0, centre - half), min(1.0, centre + half)


def bootstrap_median_interval(values, level: float = LEVEL, resamples: int = RESAMPLES,
                              seed: int = 0) -> tuple[float, float]:
    """Percentile-bootstrap interval (low, high) of the median of `values` (NaN dropped); NaN for none."""
    x = np.asarray(pd.to_numeric(pd.Series(values), errors="coerce").dropna(), dtype=float)
    if len(x) == 0:
        return math.nan, math.nan
    if len(x) == 1:
        return float(x[0]), float(x[0])
    rng = np.random.default_rng(seed)
    medians = np.median(x[rng.integers(0, len(x), size=(resamples, len(x)))], axis=1)
    tail = (1 - level) / 2
    return float(np.quantile(medians, tail)), float(np.quantile(medians, 1 - tail))


def smallest_p(n1: int, n2: int) -> float:
    """The smallest two-sided p-value a Mann-Whitney test of samples of n1 and n2 can give (no ties)."""
    return min(1.0, 2.0 / math.comb(n1 + n2, n1)) if n1 and n2 else 1.0


def pairwise_comparisons(trials: pd.DataFrame, column: str = "time_at_limit_s") -> pd.DataFrame:
    """Per scenario, every pair of planner labels: medians of `column`, the two-sided Mann-Whitney
    p-value and a verdict ('A faster', 'B faster' or 'not distinguishable at n1/n2 seeds')."""
    from scipy.stats import mannwhitneyu

    rows = []
    for scenario, data in trials.groupby("scenario", sort=False):
        by_label = {label: pd.to_numeric(d[column], errors="coerce").dropna().to_numpy()
                    for label, d in data.groupby("planner_label", sort=False)}
        for a, b in combinations(by_label, 2):
            xa, xb = by_label[a], by_label[b]
            if len(xa) == 0 or len(xb) == 0:
                continue
            together = np.concatenate([xa, xb])
            if np.ptp(together) == 0:
                p, u = 1.0, len(xa) * len(xb) / 2
            else:
                test = mannwhitneyu(xa, xb, alternative="two-sided")
                p, u = float(test.pvalue), float(test.statistic)
            ma, mb = float(np.median(xa)), float(np.median(xb))
            half = len(xa) * len(xb) / 2  # U of A below half: A's times rank lower (faster), whatever the medians
            if p < ALPHA and u != half:
                verdict = f"{a if u < half else b} faster"
            else:
                floor = smallest_p(len(xa), len(xb))
                ties = len(np.unique(together)) < len(together)
                verdict = (f"not distinguishable at {len(xa)}/{len(xb)} seeds"
                           + (f" (p >= {floor:.2g} at this size)" if floor >= ALPHA and not ties else ""))
            rows.append({"scenario": scenario, "planner_a": a, "planner_b": b, "median_a_s": ma, "median_b_s": mb,
                         "runs_a": len(xa), "runs_b": len(xb), "p_value": p, "verdict": verdict})
    return pd.DataFrame(rows)
