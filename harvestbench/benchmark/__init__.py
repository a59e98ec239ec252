"""The benchmark: scenarios x planners x seeds, each trial in its own watched worker process.

spec (YAML or flags) -> trials -> rows appended to a run folder -> summary tables, figures, Planner Arena.
"""

from ._families import ScenarioResolver
from ._report import Report, build_report
from ._run import run_benchmark
from ._runner import run_trials
from ._spec import BenchSpec, BenchSpecError, PlannerConfig, default_spec, load_spec, spec_from_mapping
from ._store import RunStore
from ._summary import format_table, harvest_cycle_table, rows_frame, summarize
from ._trial import ROW_COLUMNS, TrialSpec, run_trial

__all__ = [
    "BenchSpec", "BenchSpecError", "build_report", "default_spec", "format_table", "harvest_cycle_table",
    "load_spec", "PlannerConfig", "Report", "ROW_COLUMNS", "rows_frame", "run_benchmark", "run_trial",
    "run_trials", "RunStore", "ScenarioResolver", "spec_from_mapping", "summarize", "TrialSpec"
]
