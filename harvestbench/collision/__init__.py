"""The one collision checker every planner shares (python-fcl backend)."""

from .checker import CollisionChecker, MotionResolution
from .contact import Contact

__all__ = ["CollisionChecker", "Contact", "MotionResolution"]
