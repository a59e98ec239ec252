"""harvestbench: plan and compare collision-free motions of fruit-harvesting manipulators.

Pipeline: robot model -> scene -> collision checker -> planners -> trajectory -> harvest task ->
benchmark -> report. The library never prints; it logs to the 'harvestbench' logger.
"""

import logging

from .collision import CollisionChecker, Contact, MotionResolution
from .errors import HarvestBenchError, RobotModelError, ScenarioError
from .geometry import Box, Capsule, Cylinder, Sphere, pose
from .planners import (PlannerOptionError, PlanResult, PlanStatus, SimplifiedPath, available_planners,
                       make_planner, register_planner, simplify_path)
from .robot import LinkGeometry, Robot, load_robot
from .scenario import Scenario, load_scenario
from .scene import OBSTACLE_KINDS, AttachedObject, Obstacle, Scene

logging.getLogger(__name__).addHandler(logging.NullHandler())

__version__ = "0.1.0"

__all__ = [
    "AttachedObject", "Box", "Capsule", "CollisionChecker", "Contact", "Cylinder", "HarvestBenchError",
    "LinkGeometry", "MotionResolution", "OBSTACLE_KINDS", "Obstacle", "PlanResult", "PlanStatus",
    "PlannerOptionError", "Robot", "RobotModelError", "Scenario", "ScenarioError", "Scene", "SimplifiedPath", "Sphere", "simplify_path",
    "available_planners", "load_robot", "load_scenario", "make_planner", "pose", "register_planner", "__version__",
]
