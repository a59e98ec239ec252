"""Primitive collision shapes and rigid poses shared by robots, scenes and attached objects.

Units are metres and radians. A pose is a homogeneous transform, a (4, 4) float array. Cylinders
and capsules have their axis along the local z axis and are centred on their frame's origin.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

import numpy as np

from ._errors import InputError
from ._limits import (MAX_ANGLE_RAD, MAX_COORDINATE_M, MAX_MESH_TRIANGLES, MAX_MESH_VERTICES, MAX_SIZE_M,
                      MIN_SIZE_M, require)


@dataclass(frozen=True)
class Box:
    """Box with full side lengths `size` = (x, y, z) in metres."""

    size: tuple[float, float, float]

    def __post_init__(self) -> None:
        if isinstance(self.size, (str, bytes)) or not hasattr(self.size, "__len__") or len(self.size) != 3:
            raise InputError(f"Box.size: expected 3 side lengths in metres, got {self.size!r}"[:160])
        _check_size("Box.size", *self.size)


@dataclass(frozen=True)
class Cylinder:
    """Cylinder of `radius` and full `length` along local z, in metres."""

    radius: float
    length: float

    def __post_init__(self) -> None:
        _check_size("Cylinder (radius, length)", self.radius, self.length)


@dataclass(frozen=True)
class Capsule:
    """Capsule: a cylinder of `radius` and `length` (along z, without the caps) with hemispherical caps."""

    radius: float
    length: float

    def __post_init__(self) -> None:
        _check_size("Capsule (radius, length)", self.radius, self.length)


@dataclass(frozen=True)
class Sphere:
    """Sphere of `radius` in metres."""

    radius: float

    def __post_init__(self) -> None:
        _check_size("Sphere.radius", self.radius)


@dataclass(frozen=True, eq=False)
class Mesh:
    """Triangle mesh (a robot link's collision mesh): `vertices` (V, 3) in metres in the shape's
    frame, `triangles` (T, 3) vertex indices, `source` the file it came from. python-fcl tests its
    triangles; the fast backend a conservative set of spheres fitted to it (`collision._spheres`),
    then its convex hull where a sphere touches."""

    vertices: np.ndarray
    triangles: np.ndarray
    source: str = ""

    def __post_init__(self) -> None:
        try:
            v = np.array(self.vertices, dtype=float).reshape(-1, 3)
            t = np.array(self.triangles, dtype=np.int64).reshape(-1, 3)
        except (TypeError, ValueError, OverflowError):
            raise InputError(f"Mesh {self.source!r}: expected (V, 3) vertices and (T, 3) triangles") from None
        if len(v) > MAX_MESH_VERTICES or len(t) > MAX_MESH_TRIANGLES:
            raise InputError(f"Mesh {self.source!r}: {len(v):,} vertices and {len(t):,} triangles; a collision mesh has "
                             f"at most {MAX_MESH_VERTICES:,} and {MAX_MESH_TRIANGLES:,} (simplify it)")
        if not len(v) or not len(t) or not np.all(np.isfinite(v)) or t.min() < 0 or t.max() >= len(v):
            raise InputError(f"Mesh {self.source!r}: expected finite vertices and triangles that index them")
        if np.max(np.abs(v)) > MAX_SIZE_M:
            raise InputError(f"Mesh {self.source!r}: a vertex lies more than {MAX_SIZE_M:g} m from the shape's origin")
        v.setflags(write=False)
        t.setflags(write=False)
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "triangles", t)

    def __repr__(self) -> str:
        return f"Mesh({len(self.vertices)} vertices, {len(self.triangles)} triangles, {self.source!r})"


Shape = Union[Box, Cylinder, Capsule, Sphere, Mesh]
SHAPE_TYPES = (Box, Cylinder, Capsule, Sphere, Mesh)
#: the shapes an obstacle may have (meshes only as robot links and carried objects)
PRIMITIVE_TYPES = (Box, Cylinder, Capsule, Sphere)
SHAPE_NAMES = ("box", "cylinder", "capsule", "sphere")


def _check_size(what: str, *values: float) -> None:
    """Every dimension a number in [MIN_SIZE_M, MAX_SIZE_M] metres (the limits of a scenario file), else
    an `InputError`."""
    for v in values:
        require(what, float(v) if isinstance(v, (np.floating, np.integer)) else v, MIN_SIZE_M, MAX_SIZE_M, unit="m")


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
    """Homogeneous transform (4, 4) from a translation `xyz` (m, each within `MAX_COORDINATE_M`) and URDF
    roll-pitch-yaw `rpy` (rad, each within `MAX_ANGLE_RAD`): the limits of a scenario file."""
    for name, values, limit, unit in (("xyz", xyz, MAX_COORDINATE_M, "m"), ("rpy", rpy, MAX_ANGLE_RAD, "rad")):
        if np.ndim(values) != 1 or len(values) != 3:
            raise InputError(f"pose: {name}: expected 3 numbers, got {values!r}"[:160])
        for v in values:
            require(f"pose: {name}", float(v) if isinstance(v, (np.floating, np.integer)) else v, -limit, limit,
                    unit=unit)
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
    if isinstance(shape, Mesh):
        return np.max(np.abs(shape.vertices), axis=0)
    return np.array([shape.radius, shape.radius, shape.length / 2.0 + shape.radius])


def inflate(shape: Shape, margin: float) -> Shape:
    """`shape` grown by `margin` metres on every side (a superset of its Minkowski sum with a ball)."""
    if margin == 0:
        return shape
    if margin < 0:
        raise InputError(f"inflate: margin must be >= 0, got {margin}")
    if isinstance(shape, Box):
        return Box(tuple(v + 2 * margin for v in shape.size))
    if isinstance(shape, Sphere):
        return Sphere(shape.radius + margin)
    if isinstance(shape, Cylinder):
        return Cylinder(shape.radius + margin, shape.length + 2 * margin)
    if isinstance(shape, Mesh):
        raise InputError(f"inflate: a mesh cannot be padded ({shape.source!r}); pad primitive obstacles only")
    return Capsule(shape.radius + margin, shape.length)


def checked_pose(value: np.ndarray, name: str) -> np.ndarray:
    """`value` as a read-only finite (4, 4) rigid transform within `MAX_COORDINATE_M`, or an `InputError`."""
    try:
        T = np.array(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"'{name}': pose must be a (4, 4) array of numbers") from None
    if T.shape != (4, 4) or not np.all(np.isfinite(T)) or not np.allclose(T[3], [0, 0, 0, 1]):
        raise InputError(f"'{name}': pose must be a finite (4, 4) homogeneous transform")
    if np.max(np.abs(T[:3, 3])) > MAX_COORDINATE_M:
        raise InputError(f"'{name}': position {np.round(T[:3, 3], 3).tolist()} m: each coordinate must be at most "
                         f"{MAX_COORDINATE_M:g} m from the origin")
    R = T[:3, :3]
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise InputError(f"'{name}': pose rotation must be orthonormal and right-handed")
    T.setflags(write=False)
    return T
