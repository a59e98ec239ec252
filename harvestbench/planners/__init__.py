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
    "AStarOptions", "available_planners", "BasePlanner", "ConfigurationGrid", "GridAStar", "make_planner",
    "NativeAStarOptions", "NativeGridAStar", "NativeRRTConnect", "NativeRRTConnectOptions", "OMPL_PLANNERS",
    "OmplPlanner", "path_length", "Planner", "planner_entry", "PlannerOptionError", "PlanResult",
    "PlanStatus", "PortfolioOptions", "PortfolioRRTConnect", "register_planner", "SeedWarning",
    "SimplifiedPath", "simplify_path", "SolveOutcome", "unregister_planner"
]
