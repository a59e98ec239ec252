"""The one collision checker every planner shares (python-fcl backend)."""

from ._checker import CollisionChecker, MotionResolution
from ._contact import Contact

__all__ = ["CollisionChecker", "Contact", "MotionResolution"]
