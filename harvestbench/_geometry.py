"""Primitive collision shapes and rigid poses shared by robots, scenes and attached objects.

Units are metres and radians. A pose is a homogeneous transform, a (4, 4) float array. Cylinders
and capsules have their axis along the local z axis and are centred on their frame's origin.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

import numpy as np


@dataclass(frozen=True)
class Box:
    """Box with full side lengths `size` = (x, y, z) in metres."""

    size: tuple[float, float, float]

    def __post_init__(self) -> None:
        _check_positive("Box.size", *self.size)


@dataclass(frozen=True)
class Cylinder:
    """Cylinder of `radius` and full `length` along local z, in metres."""

    radius: float
    length: float

    def __post_init__(self) -> None:
        _check_positive("Cylinder", self.radius, self.length)


@dataclass(frozen=True)
class Capsule:
    """Capsule: a cylinder of `radius` and `length` (along z, without the caps) with hemispherical caps."""

    radius: float
    length: float

    def __post_init__(self) -> None:
        _check_positive("Capsule", self.radius, self.length)


@dataclass(frozen=True)
class Sphere:
    """Sphere of `radius` in metres."""

    radius: float

    def __post_init__(self) -> None:
        _check_positive("Sphere.radius", self.radius)


Shape = Union[Box, Cylinder, Capsule, Sphere]
SHAPE_NAMES = ("box", "cylinder", "capsule", "sphere")


def _check_positive(what: str, *values: float) -> None:
    for v in values:
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{what}: dimensions must be positive finite metres, got {values}")


def rotation_rpy(rpy: np.ndarray | tuple[float, float, float]) -> np.ndarray:
    """Rotation matrix (3, 3) of URDF-convention roll, pitch, yaw (radians): R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def pose(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Homogeneous transform (4, 4) from a translation `xyz` (m) and URDF roll-pitch-yaw `rpy` (rad)."""
    T = np.eye(4)
    T[:3, :3] = rotation_rpy(rpy)
    T[:3, 3] = np.asarray(xyz, dtype=float)
    return T


def shape_extent(shape: Shape) -> np.ndarray:
    """Half extents (3,) of the shape's axis-aligned box in its own frame, in metres."""
    if isinstance(shape, Box):
        return np.asarray(shape.size, dtype=float) / 2.0
    if isinstance(shape, Sphere):
        return np.full(3, shape.radius)
    if isinstance(shape, Cylinder):
        return np.array([shape.radius, shape.radius, shape.length / 2.0])
    return np.array([shape.radius, shape.radius, shape.length / 2.0 + shape.radius])


def inflate(shape: Shape, margin: float) -> Shape:
    """`shape` grown by `margin` metres on every side (a superset of its Minkowski sum with a ball)."""
    if margin == 0:
        return shape
    if margin < 0:
        raise ValueError(f"inflate: margin must be >= 0, got {margin}")
    if isinstance(shape, Box):
        return Box(tuple(v + 2 * margin for v in shape.size))
    if isinstance(shape, Sphere):
        return Sphere(shape.radius + margin)
    if isinstance(shape, Cylinder):
        return Cylinder(shape.radius + margin, shape.length + 2 * margin)
    return Capsule(shape.radius + margin, shape.length)
