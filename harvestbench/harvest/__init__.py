"""The harvest task: legs of the pick cycle, from planned paths to executable trajectories."""

from .leg import FRUIT_CARRY_SCALE, Leg, plan_leg

__all__ = ["FRUIT_CARRY_SCALE", "Leg", "plan_leg"]
