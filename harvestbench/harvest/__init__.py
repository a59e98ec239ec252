"""The harvest task: fruit -> tool poses -> collision-free IK -> the pick cycle, leg by leg -> whole rows."""

from ._cycle import CycleSettings, PickResult, RowResult, holding_links, pick_fruit, simulate_row
from ._fruit import Fruit
from ._ik import IKResult, IKStatus, solve_ik
from ._leg import FRUIT_CARRY_SCALE, Leg, plan_leg
from ._row import GreenhouseRow, RowFruit, generate_row

__all__ = ["CycleSettings", "FRUIT_CARRY_SCALE", "Fruit", "GreenhouseRow", "IKResult", "IKStatus", "Leg",
           "PickResult", "RowFruit", "RowResult", "generate_row", "holding_links", "pick_fruit", "plan_leg",
           "simulate_row", "solve_ik"]
