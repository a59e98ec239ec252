"""The results of a fixed benchmark, pinned: the same seeds give the same rows and table as when the
reference was recorded (`tests/data/pinned/rows.json`), so a refactoring that changes a path, a
status or a column fails here.

The run (`tests/data/pinned/spec.yaml`) is the default suite's scenarios with its reproducible
planners (OMPL's RRT-Connect and BIT*, the compiled RRT-Connect), one seed, simplification, smoothing
and trajectories on; trials run in the benchmark's trial processes, as every run does. Times are not
compared (they are measurements; only whether a row has one); everything else in a row and in the table
is, floats to a relative 1e-9 (the paths come from double arithmetic; the last bits may differ between CPUs).

After a change that is meant to change results, re-record with
`python tests/test_results_pinned.py --write` and say why in the commit.
"""

from __future__ import annotations

import csv
import json
import math
import sys
from pathlib import Path

import pytest

DATA = Path(__file__).parent / "data" / "pinned"
#: Row and table columns that hold measurements (times, the host): never pinned.
MEASURED = {"planning_time_s", "check_time_s", "revalidation_time_s", "solve_time_s", "plan_cpu_time_s",
            "simplify_time_s", "trajectory_compute_time_s", "cycle_time_s", "wall_time_s", "host"}


def _measured_table_column(name: str) -> bool:
    return ("time" in name and name != "time_limit_s") or "compute" in name or name.startswith("cycle_")


def run_pinned(out: Path) -> dict:
    """The pinned spec's rows (by trial id, measurements dropped) and table (by scenario and label)."""
    from harvestbench.benchmark import build_report, load_spec, run_benchmark

    trials = run_benchmark(load_spec(DATA / "spec.yaml"), out, workers=2)
    build_report(out, figures=False, arena=False)
    with open(out / "trials.jsonl") as f:
        raw = [json.loads(line) for line in f]
    # a measurement's value is not pinned, whether the row has one is
    rows = {r["trial_id"]: {k: (v if k not in MEASURED else v is not None) for k, v in r.items() if k != "host"}
            for r in raw}
    with open(out / "summary.csv") as f:
        table = {f"{r['scenario']}|{r['planner_label']}": {k: v for k, v in r.items() if not _measured_table_column(k)}
                 for r in csv.DictReader(f)}
    return {"row_columns": list(raw[0]), "rows": rows, "table": table, "trials": len(trials)}


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)
    if isinstance(a, str) and isinstance(b, str) and a != b:
        try:
            return _same(float(a), float(b))
        except ValueError:
            return False
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return a == b


def differences(reference: dict, now: dict) -> list[str]:
    out = []
    if reference["row_columns"] != now["row_columns"]:
        out.append(f"row columns: {reference['row_columns']} -> {now['row_columns']}")
    for part in ("rows", "table"):
        if set(reference[part]) != set(now[part]):
            out.append(f"{part}: keys {sorted(reference[part])} -> {sorted(now[part])}")
        for key in sorted(set(reference[part]) & set(now[part])):
            a, b = reference[part][key], now[part][key]
            for column in sorted(set(a) | set(b)):
                if not _same(a.get(column), b.get(column)):
                    out.append(f"{part} {key} {column}: {str(a.get(column))[:80]} -> {str(b.get(column))[:80]}")
    return out


@pytest.mark.slow
def test_the_pinned_benchmark_gives_the_recorded_rows_and_table(tmp_path):
    reference = json.loads((DATA / "rows.json").read_text())
    now = run_pinned(tmp_path / "run")
    assert now["trials"] == 20 and all(r["success"] for r in now["rows"].values())
    found = differences(reference, now)
    assert not found, "results changed:\n" + "\n".join(found[:30])


if __name__ == "__main__":
    if sys.argv[1:] != ["--write"]:
        sys.exit("usage: python tests/test_results_pinned.py --write  (re-records tests/data/pinned/rows.json)")
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        result = run_pinned(Path(tmp) / "run")
    (DATA / "rows.json").write_text(json.dumps(result, indent=1, sort_keys=True) + "\n")
    print(f"recorded {len(result['rows'])} rows in {DATA / 'rows.json'}")
