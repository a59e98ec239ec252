"""Pictures of a scene and robot postures: a top view and a perspective view (matplotlib).

Every shape is drawn as its own primitive (boxes as boxes, cylinders as prisms), so what is seen is
what the checker checks. matplotlib is imported only when a picture is asked for.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Sequence

import numpy as np

from ._geometry import Box, Capsule, Cylinder, Mesh, Shape, Sphere
from ._robot import Robot
from ._scene import AttachedObject, Scene

log = logging.getLogger(__name__)

KIND_COLOURS = {
    "stem": "#3a7d2c", "leaf": "#7cc464", "fruit": "#c7d94a", "pipe": "#8a8a8a", "vehicle": "#4f6d8f",
    "camera": "#2b2b2b", "crate": "#b07b3d", "construction": "#9a9a9a", "floor": "#d9d2c3",
    "post": "#6b4f2a", "other": "#aaaaaa",
}
ROBOT_COLOUR = "#e0662b"
ATTACHED_COLOUR = "#f2d43a"
TARGET_COLOUR = "#d62728"


def new_figure(**kwargs):
    """A `matplotlib.figure.Figure` that belongs to no pyplot state (the library never picks a backend)."""
    from matplotlib.figure import Figure

    return Figure(**kwargs)


def save_figure(fig, out: str | Path, dpi: int = 90, rect: tuple[float, float, float, float] | None = None) -> Path:
    """Lay out `fig` (inside `rect`, figure fractions, if given), write it as a PNG to `out` (creating
    folders) and return the path."""
    fig.tight_layout(rect=rect)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    log.debug("wrote %s", out)
    return out


def shape_mesh(shape: Shape, pose: np.ndarray, segments: int = 16) -> tuple[np.ndarray, list[list[int]]]:
    """Vertices (V, 3) in the world and faces (lists of vertex indices) approximating `shape` at `pose`."""
    if isinstance(shape, Box):
        hx, hy, hz = np.asarray(shape.size) / 2
        v = np.array([[sx * hx, sy * hy, sz * hz] for sz in (-1, 1) for sy in (-1, 1) for sx in (-1, 1)])
        faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    elif isinstance(shape, (Cylinder, Capsule)):
        half = shape.length / 2 + (shape.radius if isinstance(shape, Capsule) else 0.0)
        a = np.linspace(0, 2 * np.pi, segments, endpoint=False)
        ring = np.stack([shape.radius * np.cos(a), shape.radius * np.sin(a)], axis=1)
        v = np.vstack([np.c_[ring, np.full(segments, -half)], np.c_[ring, np.full(segments, half)]])
        faces = [list(range(segments)), list(range(segments, 2 * segments))]
        faces += [[i, (i + 1) % segments, segments + (i + 1) % segments, segments + i] for i in range(segments)]
    elif isinstance(shape, Sphere):
        lat = np.linspace(-np.pi / 2, np.pi / 2, segments // 2 + 1)
        lon = np.linspace(0, 2 * np.pi, segments, endpoint=False)
        v = np.array([[np.cos(t) * np.cos(p), np.cos(t) * np.sin(p), np.sin(t)] for t in lat for p in lon])
        v *= shape.radius
        n = segments
        faces = [[i * n + j, i * n + (j + 1) % n, (i + 1) * n + (j + 1) % n, (i + 1) * n + j]
                 for i in range(len(lat) - 1) for j in range(n)]
    elif isinstance(shape, Mesh):
        v = shape.vertices
        faces = shape.triangles.tolist()
    else:
        raise TypeError(f"cannot draw {shape!r}")
    world = v @ pose[:3, :3].T + pose[:3, 3]
    return world, faces


def _robot_parts(robot: Robot, q: np.ndarray, attached: AttachedObject | None):
    poses, tcp = robot.collision_poses(q)
    parts = [(g.shape, T, ROBOT_COLOUR) for g, T in zip(robot.geometries, poses)]
    if attached is not None:
        parts.append((attached.shape, tcp @ attached.pose, ATTACHED_COLOUR))
    return parts


def _draw_shape(shape, T, colour, alpha, edge, lo, hi, top=None, persp=None) -> None:
    """One shape: its convex outline in the top view, its faces (clipped to the box lo..hi) in 3-D."""
    from matplotlib.patches import Polygon
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    from scipy.spatial import ConvexHull

    verts, faces = shape_mesh(shape, T)
    if top is not None:
        xy = verts[:, :2]
        try:
            hull = xy[ConvexHull(xy).vertices]
        except Exception:  # degenerate in the top view (e.g. a flat vertical leaf)
            hull = xy
        top.add_patch(Polygon(hull, closed=True, facecolor=colour, edgecolor=edge, alpha=alpha, lw=0.6))
    if persp is not None:
        clipped = np.clip(verts, lo, hi)
        persp.add_collection3d(Poly3DCollection([clipped[f] for f in faces], facecolor=colour, edgecolor=edge,
                                                linewidths=0.2, alpha=alpha), autolim=False)


def _view_box(parts_list) -> tuple[np.ndarray, np.ndarray]:
    points = np.vstack([shape_mesh(s, T)[0] for parts in parts_list for s, T, _ in parts] or [np.zeros((1, 3))])
    lo, hi = points.min(axis=0) - 0.45, points.max(axis=0) + 0.45
    lo[2], hi[2] = min(lo[2], 0.0), max(hi[2], lo[2] + 0.5)
    return lo, hi


def _set_3d(persp, lo, hi) -> None:
    persp.set_xlim(lo[0], hi[0])
    persp.set_ylim(lo[1], hi[1])
    persp.set_zlim(lo[2], hi[2])
    persp.set_box_aspect(hi - lo)
    persp.view_init(elev=22, azim=-60)


def draw_snapshots(robot: Robot, scene: Scene, configurations: Sequence[np.ndarray], labels: Sequence[str],
                   out: str | Path, attached: Sequence[AttachedObject | None] | None = None, title: str = "",
                   target=None) -> Path:
    """One perspective panel per configuration (like the paper's Fig. 8 snapshots), three a row, into
    the PNG `out`, with a legend of what is drawn.

    attached : per configuration, the object held by the tool (or None).
    target : an obstacle to highlight (red) in the panels where nothing is held (the fruit to pick).
    """
    from matplotlib.patches import Patch

    attached = list(attached) if attached is not None else [None] * len(configurations)
    parts = [_robot_parts(robot, np.asarray(q, dtype=float), a) for q, a in zip(configurations, attached)]
    lo, hi = _view_box(parts)
    n = len(configurations)
    columns = min(n, 3)
    rows = -(-n // columns)
    fig = new_figure(figsize=(5.2 * columns, 4.8 * rows + 0.8))
    for k, (robot_parts, label) in enumerate(zip(parts, labels)):
        ax = fig.add_subplot(rows, columns, k + 1, projection="3d")
        for o in scene:
            _draw_shape(o.shape, o.pose, KIND_COLOURS.get(o.kind, "#aaaaaa"), 0.5, "k", lo, hi, persp=ax)
        if target is not None and attached[k] is None:
            _draw_shape(target.shape, target.pose, TARGET_COLOUR, 1.0, "#7a0000", lo, hi, persp=ax)
            ax.scatter(*target.pose[:3, 3], s=160, facecolors="none", edgecolors=TARGET_COLOUR, linewidths=2)
        for shape, T, colour in robot_parts:
            _draw_shape(shape, T, colour, 0.9, "#5a2a10", lo, hi, persp=ax)
        _set_3d(ax, lo, hi)
        ax.set_title(f"({k + 1}) {label}", fontsize=11)
        ax.tick_params(labelsize=7)
        for axis, name in ((ax.set_xlabel, "x [m]"), (ax.set_ylabel, "y [m]"), (ax.set_zlabel, "z [m]")):
            axis(name, fontsize=8)
    kinds = sorted({o.kind for o in scene})
    handles = [Patch(color=KIND_COLOURS.get(kind, "#aaaaaa"), label=kind) for kind in kinds]
    handles.append(Patch(color=ROBOT_COLOUR, label="robot"))
    if target is not None:
        handles.append(Patch(color=TARGET_COLOUR, label=f"target: {target.name}"))
    if any(a is not None for a in attached):
        handles.append(Patch(color=ATTACHED_COLOUR, label="carried fruit"))
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 8), fontsize=9, frameon=False)
    fig.suptitle(title, fontsize=13)
    return save_figure(fig, out, dpi=80, rect=(0, 0.05, 1, 0.95))


def posture_colours(n: int) -> list:
    """`n` colours of a sequential map (first posture dark purple, last orange), so the order shows."""
    from matplotlib import colormaps

    cmap = colormaps["plasma"]
    return [cmap(0.05 + 0.65 * k / max(n - 1, 1)) for k in range(n)]  # purple to orange (yellow: the fruit)


def draw_scene(robot: Robot, scene: Scene, configurations: Sequence[np.ndarray], out: str | Path,
               attached: AttachedObject | None = None, title: str = "", labels: Sequence[str] = ()) -> Path:
    """Draw `scene` and the robot at each configuration (top view + perspective) into the PNG `out`.

    configurations : (dof,) arrays, coloured in order by a sequential colour map, each tool point
    labelled in the top view; labels : one name per configuration (default 1, 2, ...).
    The legend (obstacle kinds, postures) sits under the panels. Returns the path written.
    """
    from matplotlib.patches import Patch

    labels = list(labels) or [str(k + 1) for k in range(len(configurations))]
    robot_parts = [_robot_parts(robot, np.asarray(q, dtype=float), attached) for q in configurations]
    lo, hi = _view_box(robot_parts)
    fig = new_figure(figsize=(13, 6.8))
    top = fig.add_subplot(1, 2, 1)
    persp = fig.add_subplot(1, 2, 2, projection="3d")
    for o in scene:
        _draw_shape(o.shape, o.pose, KIND_COLOURS.get(o.kind, "#aaaaaa"), 0.55, "k", lo, hi, top, persp)
    colours = posture_colours(len(robot_parts))
    for k, (parts, colour) in enumerate(zip(robot_parts, colours)):
        for shape, T, part_colour in parts:
            own = colour if part_colour == ROBOT_COLOUR else part_colour
            _draw_shape(shape, T, own, 0.75, "#333333", lo, hi, top, persp)
        tcp = robot.tcp_pose(np.asarray(configurations[k], dtype=float))[:3, 3]
        top.plot(*tcp[:2], "o", color=colour, mec="black", ms=6, zorder=5)
        top.annotate(labels[k], tcp[:2], xytext=(6, 6), textcoords="offset points", fontsize=8, zorder=6,
                     bbox=dict(boxstyle="round,pad=0.2", fc="white", ec=colour, alpha=0.85))

    top.set_xlim(lo[0], hi[0])
    top.set_ylim(lo[1], hi[1])
    top.set_aspect("equal")
    top.set_xlabel("x along the row [m]")
    top.set_ylabel("y toward the crop [m]")
    top.set_title("top view (dots: tool point)")
    top.grid(alpha=0.3)
    _set_3d(persp, lo, hi)
    persp.set_xlabel("x [m]")
    persp.set_ylabel("y [m]")
    persp.set_zlabel("z [m]")
    persp.set_title("perspective")
    kinds = sorted({o.kind for o in scene})
    handles = [Patch(color=KIND_COLOURS.get(k, "#aaaaaa"), label=k) for k in kinds]
    handles += [Patch(color=c, label=f"robot: {label}") for c, label in zip(colours, labels)]
    if attached is not None:
        handles.append(Patch(color=ATTACHED_COLOUR, label=f"carried: {attached.name}"))
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 6), fontsize=8, frameon=False)
    fig.suptitle(title)
    return save_figure(fig, out, dpi=110, rect=(0, 0.12, 1, 0.95))


