"""Point clouds as obstacles: points (N, 3) with a radius, voxelised into boxes, and PLY files."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._errors import InputError
from .._geometry import Box, checked_pose
from .._limits import MAX_COORDINATE_M, MAX_OBSTACLES, MAX_SIZE_M, MIN_SIZE_M, require
from .._scene import OBSTACLE_KINDS, Obstacle

#: the most points a cloud holds (a 1280 x 720 depth image is 0.9 M)
MAX_CLOUD_POINTS = 5_000_000
#: the voxel edge of a cloud that names none: four times its points' radius
DEFAULT_VOXELS_PER_RADIUS = 4.0


@dataclass(frozen=True, eq=False)
class PointCloud:
    """Points (N, 3) [m] in the cloud's frame (`pose`, (4, 4), in the world), each the centre of a ball
    of `point_radius_m` [m]; `voxel_m` [m] the edge of the voxels it is checked as (None:
    `DEFAULT_VOXELS_PER_RADIUS` x the radius).

    A cloud is checked as boxes (`boxes`): the points of each run of occupied voxels along x in one
    box, the smallest that holds every point's ball; so no contact with a point is missed, and one up
    to a voxel's diagonal away from the nearest point may be reported (a coarser voxel: fewer boxes,
    more such false contacts).
    """

    points: np.ndarray
    point_radius_m: float = 0.005
    voxel_m: float | None = None
    pose: np.ndarray = field(default_factory=lambda: np.eye(4))

    def __post_init__(self) -> None:
        points = np.asarray(self.points, dtype=float)
        if points.ndim != 2 or points.shape[1] != 3:
            raise InputError(f"point cloud: points must be an (N, 3) array, got shape {points.shape}")
        if len(points) > MAX_CLOUD_POINTS:
            raise InputError(f"point cloud: at most {MAX_CLOUD_POINTS:,} points, got {len(points):,}")
        if not np.all(np.isfinite(points)) or (len(points) and np.abs(points).max() > MAX_COORDINATE_M):
            raise InputError(f"point cloud: points must be finite and within {MAX_COORDINATE_M:g} m")
        require("point cloud: point_radius_m", self.point_radius_m, MIN_SIZE_M, 1.0, unit="m")
        if self.voxel_m is not None:
            require("point cloud: voxel_m", self.voxel_m, MIN_SIZE_M, 10.0, unit="m")
        object.__setattr__(self, "points", points)
        object.__setattr__(self, "pose", checked_pose(self.pose, "point cloud"))

    @property
    def voxel_edge_m(self) -> float:
        """The voxel edge in use [m]."""
        return float(self.voxel_m if self.voxel_m is not None else DEFAULT_VOXELS_PER_RADIUS * self.point_radius_m)

    def _cells(self) -> tuple[np.ndarray, np.ndarray]:
        """(the occupied voxels (K, 3) sorted by (z, y, x), each point's index into them (N,))."""
        cells = np.floor(self.points / self.voxel_edge_m).astype(np.int64)
        order = np.lexsort((cells[:, 0], cells[:, 1], cells[:, 2]))
        unique, first, inverse = np.unique(cells[order], axis=0, return_index=True, return_inverse=True)
        # np.unique sorts lexicographically by (x, y, z): put the voxels in (z, y, x) order again
        by_zyx = np.lexsort((unique[:, 0], unique[:, 1], unique[:, 2]))
        rank = np.empty(len(unique), dtype=np.int64)
        rank[by_zyx] = np.arange(len(unique))
        of_point = np.empty(len(cells), dtype=np.int64)
        of_point[order] = rank[inverse.ravel()]
        return unique[by_zyx], of_point

    def voxels(self) -> np.ndarray:
        """The occupied voxels' integer indices (K, 3), sorted by (z, y, x): voxel (i, j, k) spans
        [i, i + 1) x [j, j + 1) x [k, k + 1) edges in the cloud's frame."""
        if not len(self.points):
            return np.empty((0, 3), dtype=np.int64)
        return self._cells()[0]

    def boxes(self, grow_m: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """(centres (B, 3), sizes (B, 3)) [m, cloud frame] of the boxes the cloud is checked as: for each
        run of occupied voxels along x, the bounding box of its points grown on every side by the
        points' radius (and by `grow_m` [m] more: a clearance kept from what was seen)."""
        grow = self.point_radius_m + float(require("PointCloud.boxes: grow_m", grow_m, 0.0, 1.0, unit="m"))
        if not len(self.points):
            return np.empty((0, 3)), np.empty((0, 3))
        cells, of_point = self._cells()
        # a run breaks where the row (y, z) changes or x is not the previous x + 1
        new_run = np.r_[True, (np.diff(cells[:, 0]) != 1) | np.any(np.diff(cells[:, 1:], axis=0) != 0, axis=1)]
        run_of_point = (np.cumsum(new_run) - 1)[of_point]
        runs = int(new_run.sum())
        lo, hi = np.full((runs, 3), np.inf), np.full((runs, 3), -np.inf)
        np.minimum.at(lo, run_of_point, self.points)
        np.maximum.at(hi, run_of_point, self.points)
        lo, hi = lo - grow, hi + grow
        return (lo + hi) / 2, hi - lo

    def obstacles(self, name: str, kind: str = "other", grow_m: float = 0.0) -> list[Obstacle]:
        """The cloud as scene obstacles: its boxes (`boxes(grow_m)`), named NAME/0, NAME/1, ..., of `kind`."""
        centres, sizes = self.boxes(grow_m)
        if len(centres) > MAX_OBSTACLES:
            raise InputError(f"point cloud '{name}': {len(centres):,} boxes at voxel {self.voxel_edge_m:g} m, more than "
                             f"a scene's {MAX_OBSTACLES:,} obstacles: give a larger voxel_m")
        if not len(centres):
            return []
        # checked here for all boxes at once (an Obstacle checks its own pose and sizes, ~0.2 ms each): the
        # rotation is the cloud's (checked), the sizes at least twice the radius, the positions bounded
        positions = centres @ self.pose[:3, :3].T + self.pose[:3, 3]
        if np.abs(positions).max() > MAX_COORDINATE_M or sizes.max() > MAX_SIZE_M:
            raise InputError(f"point cloud '{name}': its boxes must lie within {MAX_COORDINATE_M:g} m of the origin "
                             f"and be at most {MAX_SIZE_M:g} m")
        if kind not in OBSTACLE_KINDS:
            raise InputError(f"point cloud '{name}': kind '{kind}' is not one of {', '.join(OBSTACLE_KINDS)}")
        out = []
        for k, (p, s) in enumerate(zip(positions, sizes)):
            T = self.pose.copy()
            T[:3, 3] = p
            T.setflags(write=False)
            out.append(_checked_already(Obstacle, name=f"{name}/{k}", kind=kind,
                                        shape=_checked_already(Box, size=(float(s[0]), float(s[1]), float(s[2]))),
                                        pose=T))
        return out

    def in_world(self) -> np.ndarray:
        """The points (N, 3) in the world [m]."""
        return self.points @ self.pose[:3, :3].T + self.pose[:3, 3]


def _checked_already(cls, **fields):
    """An instance of the frozen dataclass `cls` with `fields` whose checks the caller made for many at once."""
    made = object.__new__(cls)
    for key, value in fields.items():
        object.__setattr__(made, key, value)
    return made


def write_ply(points: np.ndarray, out: str | Path, *, binary: bool = True) -> Path:
    """Write points (N, 3) [m] as the vertices (x, y, z as float64) of a PLY file `out`; returns it."""
    from plyfile import PlyData, PlyElement

    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 3:
        raise InputError(f"write_ply: points must be an (N, 3) array, got shape {points.shape}")
    vertex = np.empty(len(points), dtype=[("x", "f8"), ("y", "f8"), ("z", "f8")])
    vertex["x"], vertex["y"], vertex["z"] = points.T
    out = Path(out)
    PlyData([PlyElement.describe(vertex, "vertex")], text=not binary).write(str(out))
    return out


def read_ply(path: str | Path) -> np.ndarray:
    """The vertices' x, y, z (N, 3) [m] of the PLY file `path` (ASCII or binary; other properties,
    faces and colours ignored); an error that names the file where it is not one."""
    from plyfile import PlyData

    path = Path(path)
    try:
        data = PlyData.read(str(path))
        vertex = data["vertex"]
        points = np.stack([np.asarray(vertex[axis], dtype=float) for axis in ("x", "y", "z")], axis=1)
    except FileNotFoundError:
        raise InputError(f"{path}: point cloud file does not exist") from None
    except Exception as exc:  # plyfile's parse errors, a missing vertex element or property, an unreadable file
        raise InputError(f"{path}: not a PLY file of vertices with x, y and z ({type(exc).__name__}: "
                         f"{str(exc)[:200]})") from None
    return points


#: PCD field types: TYPE letter and SIZE in bytes -> numpy dtype
_PCD_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("I", 1): "<i1", ("I", 2): "<i2", ("I", 4): "<i4", ("I", 8): "<i8",
              ("U", 1): "<u1", ("U", 2): "<u2", ("U", 4): "<u4", ("U", 8): "<u8"}


def write_pcd(points: np.ndarray, out: str | Path, *, binary: bool = True) -> Path:
    """Write points (N, 3) [m] as a PCL .pcd file `out` (fields x y z as float64, DATA binary or ascii);
    returns it."""
    points = np.ascontiguousarray(points, dtype="<f8")
    if points.ndim != 2 or points.shape[1] != 3:
        raise InputError(f"write_pcd: points must be an (N, 3) array, got shape {points.shape}")
    header = (f"# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\n"
              f"COUNT 1 1 1\nWIDTH {len(points)}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(points)}\n"
              f"DATA {'binary' if binary else 'ascii'}\n")
    out = Path(out)
    with open(out, "wb") as f:
        f.write(header.encode("ascii"))
        if binary:
            f.write(points.tobytes())
        else:
            f.write("".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in points.tolist()).encode("ascii"))
    return out


def read_pcd(path: str | Path) -> np.ndarray:
    """The x, y, z (N, 3) [m] of the PCL .pcd file `path` (DATA ascii or binary, any other fields
    ignored, points with a non-finite coordinate, as organised clouds have, dropped); an error that
    names the file where it is not one (or is binary_compressed: convert it with pcl_convert_pcd_ascii_binary)."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{path}: point cloud file does not exist") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror})") from None

    def bad(why: str) -> InputError:
        return InputError(f"{path}: not a PCD file of x, y and z ({why})")

    header, at = {}, 0
    while "DATA" not in header:
        end = raw.find(b"\n", at)
        if end < 0 or at > 65536:
            raise bad("no DATA line in its header")
        line = raw[at:end].decode("ascii", errors="replace").strip()
        at = end + 1
        if line and not line.startswith("#"):
            key, _, value = line.partition(" ")
            header[key.upper()] = value.split()
    try:
        names = header["FIELDS"]
        sizes, types = [int(s) for s in header["SIZE"]], header["TYPE"]
        counts = [int(c) for c in header.get("COUNT", ["1"] * len(names))]
        n = int(header["POINTS"][0]) if "POINTS" in header else int(header["WIDTH"][0]) * int(header["HEIGHT"][0])
        kind = header["DATA"][0].lower()
    except (KeyError, IndexError, ValueError):
        raise bad("its header lacks FIELDS, SIZE, TYPE or POINTS") from None
    if not {"x", "y", "z"} <= set(names) or not len(names) == len(sizes) == len(types) == len(counts):
        raise bad(f"fields {names}")
    if n < 0 or n > MAX_CLOUD_POINTS:
        raise bad(f"{n} points, at most {MAX_CLOUD_POINTS:,} are read")
    if kind == "binary_compressed":
        raise bad("DATA binary_compressed is not read: convert it with pcl_convert_pcd_ascii_binary")
    try:
        dtype = np.dtype([(name if c == 1 else f"{name}_{k}", _PCD_TYPES[(t.upper(), s)])
                          for name, s, t, c in zip(names, sizes, types, counts) for k in range(c)])
        if kind == "binary":
            data = np.frombuffer(raw, dtype=dtype, count=n, offset=at)
            xyz = np.stack([data[a].astype(float) for a in ("x", "y", "z")], axis=1)
        elif kind == "ascii":
            table = np.loadtxt(raw[at:].decode("ascii").splitlines(), ndmin=2)
            columns = [dtype.names.index(a) for a in ("x", "y", "z")]
            xyz = table[:n, columns].astype(float)
            if len(xyz) != n:
                raise ValueError(f"{len(xyz)} rows for {n} points")
        else:
            raise bad(f"DATA {kind}")
    except InputError:
        raise
    except (KeyError, ValueError, TypeError) as exc:
        raise bad(f"{type(exc).__name__}: {str(exc)[:200]}") from None
    return xyz[np.all(np.isfinite(xyz), axis=1)]


def read_cloud(path: str | Path) -> np.ndarray:
    """The points (N, 3) [m] of a .ply or .pcd file (`read_ply`, `read_pcd`)."""
    suffix = Path(path).suffix.lower()
    if suffix == ".pcd":
        return read_pcd(path)
    if suffix == ".ply":
        return read_ply(path)
    raise InputError(f"{path}: expected a point cloud file ending .ply or .pcd")
