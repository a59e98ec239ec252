"""A cucumber as the camera sees it, and the tool poses that pick it.

World frame of the greenhouse scenes: x along the rail, y from the path toward the crop row, z up.
Tool frame (the robot's tool-centre point): z is the approach direction (out of the gripper),
x runs along the fruit (down the hanging cucumber), y completes the right-handed frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._errors import InputError
from .._limits import MAX_COORDINATE_M, MAX_SIZE_M, MIN_SIZE_M, require
from .._geometry import Cylinder, pose
from .._scene import AttachedObject, Obstacle

#: The gripper closes this far below the peduncle, along the fruit [m] (assumption).
GRASP_BELOW_PEDUNCLE_M = 0.03
#: The pre-grasp pose stands this far back from the grasp pose along the approach [m] (assumption).
PREGRASP_DISTANCE_M = 0.12


@dataclass(frozen=True, eq=False)
class Fruit:
    """A hanging fruit.

    peduncle : (3,) world position of the top of the fruit where the stalk is cut [m].
    axis : (3,) unit direction in which it hangs (default straight down).
    length, diameter : [m] (cucumber: about 0.30 m and 0.04-0.05 m).
    name : its obstacle name in a scene.
    """

    name: str
    peduncle: np.ndarray
    axis: np.ndarray = None  # type: ignore[assignment]
    length: float = 0.30
    diameter: float = 0.042

    def __post_init__(self) -> None:
        axis = np.array([0.0, 0.0, -1.0]) if self.axis is None else np.asarray(self.axis, dtype=float)
        norm = np.linalg.norm(axis) if axis.shape == (3,) and np.all(np.isfinite(axis)) else 0.0
        if not norm > 0:
            raise InputError(f"fruit '{self.name}': axis must be a non-zero vector")
        object.__setattr__(self, "axis", axis / norm)
        peduncle = np.asarray(self.peduncle, dtype=float)
        if peduncle.shape != (3,) or not np.all(np.isfinite(peduncle)) or np.max(np.abs(peduncle)) > MAX_COORDINATE_M:
            raise InputError(f"fruit '{self.name}': peduncle must be 3 finite coordinates within "
                             f"+-{MAX_COORDINATE_M:g} m, got {self.peduncle!r}"[:200])
        object.__setattr__(self, "peduncle", peduncle)
        require(f"fruit '{self.name}': length", self.length, MIN_SIZE_M, MAX_SIZE_M, unit="m")
        require(f"fruit '{self.name}': diameter", self.diameter, MIN_SIZE_M, MAX_SIZE_M, unit="m")

    @property
    def centre(self) -> np.ndarray:
        return self.peduncle + self.axis * self.length / 2

    def _frame(self) -> np.ndarray:
        """Rotation (3, 3) whose z is the fruit axis."""
        z = self.axis
        helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        return np.column_stack([x, np.cross(z, x), z])

    def obstacle(self) -> Obstacle:
        """The fruit as a cylinder obstacle (kind 'fruit')."""
        T = np.eye(4)
        T[:3, :3] = self._frame()
        T[:3, 3] = self.centre
        return Obstacle(self.name, "fruit", Cylinder(self.diameter / 2, self.length), T)

    def grasp_pose(self, approach: np.ndarray = (0.0, 1.0, 0.0)) -> np.ndarray:
        """Tool pose (4, 4) at the grasp: `GRASP_BELOW_PEDUNCLE_M` below the peduncle, approaching along
        `approach` (made perpendicular to the fruit axis; default +y, from the path into the row)."""
        a = np.asarray(approach, dtype=float)
        a = a - np.dot(a, self.axis) * self.axis
        if np.linalg.norm(a) < 1e-9:
            raise InputError(f"fruit '{self.name}': the approach cannot be parallel to the fruit axis")
        z = a / np.linalg.norm(a)
        x = self.axis
        T = np.eye(4)
        T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
        T[:3, 3] = self.peduncle + self.axis * GRASP_BELOW_PEDUNCLE_M
        return T

    def pregrasp_pose(self, approach: np.ndarray = (0.0, 1.0, 0.0)) -> np.ndarray:
        """Tool pose (4, 4) `PREGRASP_DISTANCE_M` back from the grasp along the approach."""
        T = self.grasp_pose(approach).copy()
        T[:3, 3] -= T[:3, 2] * PREGRASP_DISTANCE_M
        return T

    def held(self, touch_links: tuple[str, ...]) -> AttachedObject:
        """The fruit in the gripper after the cut: posed in the tool frame of `grasp_pose`."""
        return AttachedObject(self.name, Cylinder(self.diameter / 2, self.length),
                              pose([self.length / 2 - GRASP_BELOW_PEDUNCLE_M, 0.0, 0.0], [0.0, np.pi / 2, 0.0]),
                              kind="fruit", touch_links=touch_links)


def approach_direction(angle_deg: float) -> np.ndarray:
    """Horizontal unit approach (3,): +y (from the path into the row) turned by `angle_deg` about z."""
    a = np.radians(angle_deg)
    return np.array([-np.sin(a), np.cos(a), 0.0])
