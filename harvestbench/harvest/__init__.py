"""The harvest task: fruit -> tool poses -> collision-free IK -> the pick cycle, leg by leg -> whole rows."""

from ._cycle import (CYCLE_BUDGET_S, PAPER_FIELD_CYCLE_S, PAPER_FIELD_SUCCESS, PickResult, RowResult, holding_links,
                     pick_fruit, run_pick, simulate_row)
from ._fruit import Fruit
from ._ik import IKResult, IKStatus, solve_ik
from ._leg import Leg, LegsCycle, plan_leg
from ._problem import (FRUIT_CARRY_SCALE, GRASP_SPEED_SCALE, LEGS, PLANNED_LEGS, ROW_ROBOT, CycleSettings,
                       HarvestOutcome, LegProblem, PickProblem, prepare_pick)
from ._row import GreenhouseRow, RowFruit, generate_row
from ._rows import CYCLE_OPTIONS, RowsSummary, all_options, cycle_parts, simulate_rows, summarize_rows, waterfall

__all__ = [
    "all_options", "CYCLE_BUDGET_S", "CYCLE_OPTIONS", "cycle_parts", "CycleSettings", "Fruit",
    "FRUIT_CARRY_SCALE", "generate_row", "GRASP_SPEED_SCALE", "GreenhouseRow", "HarvestOutcome",
    "holding_links", "IKResult", "IKStatus", "Leg", "LegProblem", "LEGS", "LegsCycle",
    "PAPER_FIELD_CYCLE_S", "PAPER_FIELD_SUCCESS", "pick_fruit", "PickProblem", "PickResult", "plan_leg",
    "PLANNED_LEGS", "prepare_pick", "ROW_ROBOT", "RowFruit", "RowResult", "RowsSummary", "run_pick",
    "simulate_row", "simulate_rows", "solve_ik", "summarize_rows", "waterfall"
]
