"""The one collision checker every planner shares: backend 'fast' (compiled kernels, the default) or
'fcl' (python-fcl, the reference)."""

from ._checker import BACKENDS, DEFAULT_BACKEND, CollisionChecker, MotionResolution
from ._contact import Contact

__all__ = ["BACKENDS", "CollisionChecker", "Contact", "DEFAULT_BACKEND", "MotionResolution"]
