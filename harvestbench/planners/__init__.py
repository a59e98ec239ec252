"""Planners behind one interface: `make_planner(name, context, **options).plan(start, goal, time_limit_s, seed)`."""

from ._astar import AStarOptions, ConfigurationGrid, GridAStar
from ._base import BasePlanner, Planner, SolveOutcome
from ._native_astar import NativeAStarOptions, NativeGridAStar
from ._native_rrt import NativeRRTConnect, NativeRRTConnectOptions, PortfolioOptions, PortfolioRRTConnect
from ._ompl import OMPL_PLANNERS, OmplPlanner, SeedWarning, ompl_factory
from ._options import PlannerOptionError
from ._registry import (available_planners, make_planner, mark_builtin, planner_entry, register_planner,
                        unregister_planner)
from ._result import PlanResult, PlanStatus, path_length
from ._simplify import SimplifiedPath, simplify_path

register_planner("astar", GridAStar, AStarOptions)
register_planner("astar_native", NativeGridAStar, NativeAStarOptions)
register_planner("rrt_connect_native", NativeRRTConnect, NativeRRTConnectOptions)
register_planner("rrt_connect_portfolio", PortfolioRRTConnect, PortfolioOptions)
for _spec in OMPL_PLANNERS:
    register_planner(_spec.name, ompl_factory(_spec), _spec.options, f"{_spec.description} (OMPL {_spec.ompl_class})")
mark_builtin()

__all__ = [
    "AStarOptions", "BasePlanner", "NativeAStarOptions", "NativeGridAStar", "NativeRRTConnect", "NativeRRTConnectOptions", "PortfolioOptions", "PortfolioRRTConnect", "OMPL_PLANNERS", "OmplPlanner", "ConfigurationGrid", "GridAStar", "PlanResult", "PlanStatus", "Planner",
    "PlannerOptionError", "SeedWarning", "SolveOutcome", "available_planners", "make_planner", "path_length", "planner_entry",
    "register_planner", "unregister_planner", "SimplifiedPath", "simplify_path",
]
