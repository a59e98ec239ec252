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

__all__ = ["CYCLE_BUDGET_S", "CycleSettings", "FRUIT_CARRY_SCALE", "Fruit", "GRASP_SPEED_SCALE", "GreenhouseRow",
           "HarvestOutcome", "IKResult", "IKStatus", "LEGS", "Leg", "LegProblem", "PLANNED_LEGS",
           "PAPER_FIELD_CYCLE_S", "PAPER_FIELD_SUCCESS",
           "PickProblem", "PickResult", "ROW_ROBOT", "RowFruit", "RowResult", "generate_row", "holding_links",
           "LegsCycle", "pick_fruit", "plan_leg", "prepare_pick", "run_pick", "simulate_row", "solve_ik", "CYCLE_OPTIONS",
           "RowsSummary", "all_options", "cycle_parts", "simulate_rows", "summarize_rows", "waterfall"]
