"""The static world a robot moves in, and objects the tool carries.

Poses are (4, 4) homogeneous transforms in metres. Scenes are plain immutable values: build them
in code (`Scene([Obstacle(...), ...])`) or load them from a scenario file.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Iterable, Iterator

import numpy as np

from ._errors import InputError
from ._geometry import PRIMITIVE_TYPES, SHAPE_TYPES, Shape, checked_pose
from ._limits import MAX_OBSTACLES

OBSTACLE_KINDS = ("stem", "leaf", "fruit", "pipe", "vehicle", "camera", "crate", "construction",
                  "floor", "post", "other")


@dataclass(frozen=True, eq=False)
class Obstacle:
    """A named static obstacle: `kind` is one of `OBSTACLE_KINDS`, `pose` (4, 4) places the shape in the world."""

    name: str
    kind: str
    shape: Shape
    pose: np.ndarray = field(default_factory=lambda: np.eye(4))

    def __post_init__(self) -> None:
        if not isinstance(self.shape, PRIMITIVE_TYPES):
            raise InputError(f"obstacle '{self.name}': shape must be a Box, Cylinder, Capsule or Sphere (meshes only "
                             f"as robot links or carried objects), got {type(self.shape).__name__}")
        if self.kind not in OBSTACLE_KINDS:
            raise InputError(f"obstacle '{self.name}': kind '{self.kind}' is not one of {', '.join(OBSTACLE_KINDS)}")
        object.__setattr__(self, "pose", checked_pose(self.pose, self.name))


@dataclass(frozen=True, eq=False)
class AttachedObject:
    """An object rigidly held by the tool (the harvested fruit).

    `pose` (4, 4) places the shape in the tool-centre-point frame. `touch_links` are robot links
    allowed to touch it (the gripper holding it); it is checked against the world and every other link.
    """

    name: str
    shape: Shape
    pose: np.ndarray = field(default_factory=lambda: np.eye(4))
    kind: str = "fruit"
    touch_links: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.shape, SHAPE_TYPES):
            raise InputError(f"attached object '{self.name}': shape must be a Box, Cylinder, Capsule, Sphere or Mesh, "
                             f"got {type(self.shape).__name__}")
        object.__setattr__(self, "pose", checked_pose(self.pose, self.name))
        object.__setattr__(self, "touch_links", tuple(self.touch_links))


class Scene:
    """An ordered collection of uniquely named obstacles."""

    def __init__(self, obstacles: Iterable[Obstacle] = ()):
        self.obstacles: tuple[Obstacle, ...] = tuple(obstacles)
        wrong = next((o for o in self.obstacles if not isinstance(o, Obstacle)), None)
        if wrong is not None:
            raise InputError(f"scene: expected Obstacle objects, got {type(wrong).__name__}")
        if len(self.obstacles) > MAX_OBSTACLES:
            raise InputError(f"scene: at most {MAX_OBSTACLES:,} obstacles, got {len(self.obstacles):,}")
        names = [o.name for o in self.obstacles]
        duplicates = sorted(n for n, count in Counter(names).items() if count > 1)
        if duplicates:
            raise InputError(f"scene: obstacle names must be unique; repeated: {', '.join(duplicates)}")

    def __iter__(self) -> Iterator[Obstacle]:
        return iter(self.obstacles)

    def __len__(self) -> int:
        return len(self.obstacles)

    def __getitem__(self, name: str) -> Obstacle:
        for o in self.obstacles:
            if o.name == name:
                return o
        raise KeyError(f"scene has no obstacle named '{name}'")

    def with_obstacles(self, *extra: Obstacle) -> "Scene":
        """A new scene with `extra` obstacles appended."""
        return Scene(self.obstacles + tuple(extra))

    def of_kind(self, kind: str) -> list[Obstacle]:
        """The obstacles of one kind, in order."""
        return [o for o in self.obstacles if o.kind == kind]

    def __repr__(self) -> str:
        return f"Scene({len(self.obstacles)} obstacles)"
