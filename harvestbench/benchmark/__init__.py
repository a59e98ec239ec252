"""The benchmark: scenarios x planners x seeds, each trial in its own watched worker process."""

from .runner import run_trials
from .summary import HARVEST_CYCLE_BUDGET_S, format_table, harvest_cycle_table, rows_frame, summarize
from .trial import ROW_COLUMNS, TrialSpec, run_trial

__all__ = ["HARVEST_CYCLE_BUDGET_S", "ROW_COLUMNS", "harvest_cycle_table", "TrialSpec", "format_table", "rows_frame", "run_trial", "run_trials", "summarize"]
