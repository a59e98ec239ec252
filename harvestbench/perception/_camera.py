"""A simulated depth camera: a pinhole that ray-casts the true scene's primitives exactly (first hit
per pixel: occlusion by construction), with seeded noise that grows with range and dropout."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._errors import InputError
from .._geometry import Box, Capsule, Cylinder, Sphere, checked_pose
from .._limits import require
from .._scene import Scene
from ._cloud import PointCloud

#: pixels of an image at most (a 1920 x 1080 camera's 2 M)
MAX_PIXELS = 4_000_000


@dataclass(frozen=True)
class DepthNoise:
    """Seeded errors of a depth image: each valid pixel's depth gets a normal error of standard
    deviation `sigma_at_1m_m` x (depth / 1 m) ** `exponent` [m] (2: stereo and structured light, whose
    error grows with the square of range), and a fraction `dropout` of the pixels returns nothing."""

    sigma_at_1m_m: float = 0.0
    exponent: float = 2.0
    dropout: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        require("DepthNoise: sigma_at_1m_m", self.sigma_at_1m_m, 0.0, 1.0, unit="m")
        require("DepthNoise: exponent", self.exponent, 0.0, 4.0)
        require("DepthNoise: dropout", self.dropout, 0.0, 1.0)
        require("DepthNoise: seed", self.seed, 0, 2**32 - 1, integer=True)

    def apply(self, depth: np.ndarray) -> np.ndarray:
        """`depth` (H, W) [m, NaN: no return] with the errors drawn from `seed` (the same seed, the same
        image); depths that the error makes non-positive are dropped."""
        rng = np.random.default_rng(self.seed)
        noisy = depth + rng.standard_normal(depth.shape) * self.sigma_at_1m_m * np.abs(depth) ** self.exponent
        lost = rng.random(depth.shape) < self.dropout
        return np.where(lost | ~(noisy > 0.0), np.nan, noisy)


@dataclass(frozen=True, eq=False)
class DepthImage:
    """What a camera saw: `depth` (H, W) [m along the optical axis, NaN: no return], `hits` (H, W) the
    index in the scene of the obstacle each pixel's ray met first (-1: none; kept where noise drops
    the return, so that a simulation knows what was missed) and the camera's `pose` (4, 4) in the
    world; `points()` the returns as a cloud."""

    depth: np.ndarray
    hits: np.ndarray
    pose: np.ndarray
    directions: np.ndarray  # (H, W, 3) each pixel's ray in the camera frame, z = 1

    def _mask(self, only: np.ndarray | None) -> np.ndarray:
        valid = np.isfinite(self.depth)
        return valid if only is None else valid & np.isin(self.hits, only)

    def points_camera(self, only: np.ndarray | None = None) -> np.ndarray:
        """The returns (N, 3) [m] in the camera frame (x right, y down, z forward), row by row; `only`:
        those of the obstacles of these scene indices."""
        mask = self._mask(only)
        return self.directions[mask] * self.depth[mask][:, None]

    def points(self, only: np.ndarray | None = None) -> np.ndarray:
        """The returns (N, 3) [m] in the world (`only` as in `points_camera`)."""
        return self.points_camera(only) @ self.pose[:3, :3].T + self.pose[:3, 3]

    def cloud(self, point_radius_m: float = 0.005, voxel_m: float | None = None,
              only: np.ndarray | None = None) -> PointCloud:
        """The returns as a `PointCloud` in the world frame (`only` as in `points_camera`)."""
        return PointCloud(self.points(only), point_radius_m, voxel_m)


@dataclass(frozen=True, eq=False)
class DepthCamera:
    """A pinhole depth camera: `width_px` x `height_px` pixels, horizontal field of view `fov_deg`, returns
    between `min_range_m` and `max_range_m` [m], at `pose` (4, 4) in the world (the optical frame: x
    right, y down, z forward, as OpenCV's and ROS's optical frames)."""

    width_px: int = 320
    height_px: int = 240
    fov_deg: float = 70.0
    min_range_m: float = 0.1
    max_range_m: float = 3.0
    pose: np.ndarray = field(default_factory=lambda: np.eye(4))

    def __post_init__(self) -> None:
        for name in ("width_px", "height_px"):
            require(f"DepthCamera: {name}", getattr(self, name), 1, 10_000, integer=True)
        if self.width_px * self.height_px > MAX_PIXELS:
            raise InputError(f"DepthCamera: at most {MAX_PIXELS:,} pixels, got {self.width_px} x {self.height_px}")
        require("DepthCamera: fov_deg", self.fov_deg, 1.0, 170.0, unit="deg")
        require("DepthCamera: min_range_m", self.min_range_m, 0.0, 100.0, unit="m")
        require("DepthCamera: max_range_m", self.max_range_m, self.min_range_m, 100.0, positive=True, unit="m")
        object.__setattr__(self, "pose", checked_pose(self.pose, "DepthCamera"))

    @staticmethod
    def looking_at(eye, target, up=(0.0, 0.0, 1.0), **settings) -> "DepthCamera":
        """A camera at `eye` [m] whose optical axis points at `target` [m], image up towards `up`."""
        eye, target, up = (np.asarray(v, dtype=float) for v in (eye, target, up))
        z = target - eye
        if np.linalg.norm(z) < 1e-9:
            raise InputError("DepthCamera.looking_at: eye and target are the same point")
        z /= np.linalg.norm(z)
        x = np.cross(z, up)
        if np.linalg.norm(x) < 1e-9:  # looking along `up`: any image x
            x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
        x /= np.linalg.norm(x)
        T = np.eye(4)
        T[:3, :3] = np.stack([x, np.cross(z, x), z], axis=1)
        T[:3, 3] = eye
        return DepthCamera(pose=T, **settings)

    def directions(self) -> np.ndarray:
        """(H, W, 3) each pixel centre's ray in the camera frame, scaled to z = 1."""
        f = (self.width_px / 2) / math.tan(math.radians(self.fov_deg) / 2)
        u = (np.arange(self.width_px) + 0.5 - self.width_px / 2) / f
        v = (np.arange(self.height_px) + 0.5 - self.height_px / 2) / f
        uu, vv = np.meshgrid(u, v)
        return np.stack([uu, vv, np.ones_like(uu)], axis=2)

    def capture(self, scene: Scene, noise: DepthNoise | None = None) -> DepthImage:
        """Ray-cast `scene` (every obstacle's exact primitive; the nearest hit per pixel) into a
        `DepthImage`, returns outside the camera's range dropped, then `noise` applied."""
        directions = self.directions()
        rays = directions.reshape(-1, 3)
        world = rays @ self.pose[:3, :3].T  # (R, 3), not unit: t is the depth along the optical axis
        origin = self.pose[:3, 3]
        depth = np.full(len(rays), np.inf)
        hits = np.full(len(rays), -1, dtype=np.int64)
        for k, o in enumerate(scene):
            t = _first_hit(o.shape, o.pose, origin, world)
            nearer = t < depth
            depth[nearer], hits[nearer] = t[nearer], k
        outside = (depth < self.min_range_m) | (depth > self.max_range_m)
        depth[outside], hits[outside] = np.inf, -1
        depth = np.where(np.isfinite(depth), depth, np.nan).reshape(self.height_px, self.width_px)
        if noise is not None:
            depth = noise.apply(depth)
        return DepthImage(depth, hits.reshape(self.height_px, self.width_px), self.pose.copy(), directions)


def _first_hit(shape, pose: np.ndarray, origin: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """The ray parameter t >= 0 (R,) of each ray origin + t * direction's first hit of `shape` at
    `pose` (inf: none), computed in the shape's frame."""
    R, p = pose[:3, :3], pose[:3, 3]
    o = (origin - p) @ R  # (3,)
    d = directions @ R  # (R, 3)
    if isinstance(shape, Box):
        return _box_hit(o, d, np.asarray(shape.size, dtype=float) / 2)
    if isinstance(shape, Sphere):
        return _sphere_hit(o, d, np.zeros(3), shape.radius)
    if isinstance(shape, Cylinder):
        return _cylinder_hit(o, d, shape.radius, shape.length / 2, caps=True)
    if isinstance(shape, Capsule):
        half = shape.length / 2
        hits = [_cylinder_hit(o, d, shape.radius, half, caps=False),
                _sphere_hit(o, d, np.array([0.0, 0.0, half]), shape.radius),
                _sphere_hit(o, d, np.array([0.0, 0.0, -half]), shape.radius)]
        return np.minimum.reduce(hits)
    raise InputError(f"DepthCamera: cannot ray-cast a {type(shape).__name__}")


def _box_hit(o: np.ndarray, d: np.ndarray, half: np.ndarray) -> np.ndarray:
    """Slab test of an axis-aligned box |x| <= half (a ray starting inside it: its exit is no hit)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        inverse = 1.0 / d
        t1, t2 = (-half - o) * inverse, (half - o) * inverse
    near = np.nanmax(np.minimum(t1, t2), axis=1)
    far = np.nanmin(np.maximum(t1, t2), axis=1)
    parallel_outside = np.any((d == 0.0) & (np.abs(o) > half), axis=1)
    hit = (near <= far) & (near >= 0.0) & ~parallel_outside
    return np.where(hit, near, np.inf)


def _sphere_hit(o: np.ndarray, d: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray:
    m = o - centre
    a = np.einsum("ij,ij->i", d, d)
    b = d @ m
    c = m @ m - radius * radius
    disc = b * b - a * c
    with np.errstate(invalid="ignore"):
        t = (-b - np.sqrt(disc)) / a
    return np.where((disc >= 0.0) & (t >= 0.0) & (c > 0.0), t, np.inf)


def _cylinder_hit(o: np.ndarray, d: np.ndarray, radius: float, half: float, caps: bool) -> np.ndarray:
    """A cylinder about z, |z| <= half: its side, and its two caps where `caps`."""
    a = d[:, 0] ** 2 + d[:, 1] ** 2
    b = d[:, 0] * o[0] + d[:, 1] * o[1]
    c = o[0] ** 2 + o[1] ** 2 - radius * radius
    disc = b * b - a * c
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (-b - np.sqrt(disc)) / a
    z = o[2] + t * d[:, 2]
    side = np.where((disc >= 0.0) & (a > 0.0) & (t >= 0.0) & (np.abs(z) <= half) & (c > 0.0), t, np.inf)
    if not caps:
        return side
    hits = [side]
    for cap in (half, -half):
        with np.errstate(invalid="ignore", divide="ignore"):
            tc = (cap - o[2]) / d[:, 2]
        x, y = o[0] + tc * d[:, 0], o[1] + tc * d[:, 1]
        hits.append(np.where((tc >= 0.0) & (x * x + y * y <= radius * radius) & (abs(o[2]) > half), tc, np.inf))
    return np.minimum.reduce(hits)
