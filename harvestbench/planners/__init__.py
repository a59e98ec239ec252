"""Planners behind one interface: `make_planner(name, robot, checker, **options).plan(start, goal)`."""

from .astar import AStarOptions, ConfigurationGrid, GridAStar
from .base import BasePlanner, Planner, SolveOutcome
from .options import PlannerOptionError
from .registry import available_planners, make_planner, planner_entry, register_planner, unregister_planner
from .result import PlanResult, PlanStatus, path_length

register_planner("astar", GridAStar, AStarOptions)

__all__ = [
    "AStarOptions", "BasePlanner", "ConfigurationGrid", "GridAStar", "PlanResult", "PlanStatus", "Planner",
    "PlannerOptionError", "SolveOutcome", "available_planners", "make_planner", "path_length", "planner_entry",
    "register_planner", "unregister_planner",
]
