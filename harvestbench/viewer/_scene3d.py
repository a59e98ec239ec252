"""A `ViewContent` drawn into a viser scene: obstacles coloured by kind, the robot's collision
geometry (and its visual meshes where the URDF has them), start and goal ghosts, the tool-point
path and the contacts of an invalid start or goal; `show(t)` poses the robot at time t of the clip.

Scene tree: /scene/NAME (static obstacles), /clip/obstacles/NAME (the selected clip's own, e.g. the
vehicle at its stop), /robot/collision/I and /robot/visual/I, /robot/attached, /ghost/start/I and
/ghost/goal/I, /clip/tool_path, /clip/contacts/I (labels).
"""

from __future__ import annotations

import logging
from functools import lru_cache

import numpy as np

from .._geometry import Box, Capsule, Cylinder, Mesh, Shape, Sphere
from .._render import ATTACHED_COLOUR, KIND_COLOURS, ROBOT_COLOUR
from .._scene import Obstacle
from ._content import Clip, ViewContent

log = logging.getLogger(__name__)

START_COLOUR = "#1f6fd1"   # blue ghost
GOAL_COLOUR = "#8e44ad"    # purple ghost
PATH_COLOUR = "#d6336c"    # the tool point's path
CONTACT_COLOUR = "#ff1744"  # what touches at an invalid start or goal
SEEN_COLOUR = "#00a8a8"     # a camera's returns (a perceived scene's points)
TRUTH_OPACITY = 0.35        # a perceived scene's true obstacles, see-through
GHOST_OPACITY = 0.25
#: obstacle kinds of the robot's own surroundings (the camera looks past them, at the rest)
OWN_KINDS = ("floor", "pipe", "vehicle", "camera", "crate", "post")
#: ghosts are drawn a little smaller than the robot, so that where the robot stands in its start or
#: goal posture the ghost hides inside it instead of tinting it
GHOST_SCALE = 0.97


def rgb(colour: str) -> tuple[int, int, int]:
    """A matplotlib colour ('#rrggbb') -> (r, g, b), 0..255."""
    from matplotlib.colors import to_rgb

    return tuple(int(round(255 * c)) for c in to_rgb(colour))  # type: ignore[return-value]


@lru_cache(maxsize=4096)
def _primitive(kind: str, dims: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    if kind == "box":
        m = trimesh.creation.box(extents=dims)
    elif kind == "cylinder":
        m = trimesh.creation.cylinder(radius=dims[0], height=dims[1], sections=24)
    elif kind == "capsule":
        m = trimesh.creation.capsule(radius=dims[0], height=dims[1], count=(16, 16))
    else:
        m = trimesh.creation.icosphere(subdivisions=2, radius=dims[0])
    return np.asarray(m.vertices, dtype=np.float32), np.asarray(m.faces, dtype=np.uint32)


def triangles(shape: Shape) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V, 3) [m] in the shape's own frame and triangles (F, 3) of `shape` (cylinders and
    capsules along z, centred, as the checker has them)."""
    if isinstance(shape, Box):
        return _primitive("box", tuple(float(s) for s in shape.size))
    if isinstance(shape, Cylinder):
        return _primitive("cylinder", (float(shape.radius), float(shape.length)))
    if isinstance(shape, Capsule):
        return _primitive("capsule", (float(shape.radius), float(shape.length)))
    if isinstance(shape, Sphere):
        return _primitive("sphere", (float(shape.radius),))
    if isinstance(shape, Mesh):
        return shape.vertices.astype(np.float32), shape.triangles.astype(np.uint32)
    raise TypeError(f"cannot draw {shape!r}")


def wxyz_position(T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A pose (4, 4) as viser's (quaternion w, x, y, z) and position (3,)."""
    from viser import transforms

    return transforms.SO3.from_matrix(T[:3, :3]).wxyz, T[:3, 3].copy()


def _node_name(name: str) -> str:
    return "".join(c if c.isalnum() or c in "_-." else "_" for c in name)


class SceneView:
    """Draws `content` into `server`'s scene; `select(i)` picks a clip, `show(t)` poses the robot.

    collision, visual : draw the robot's collision geometry / its visual meshes (where it has them).
    """

    def __init__(self, server, content: ViewContent, *, collision: bool = True, visual: bool = False):
        self.server = server
        self.content = content
        self.clip: Clip = content.clips[0]
        self._clip_nodes: list = []
        self._attached_node = None
        self._attached_of = None
        robot = content.robot
        self._visuals = robot.visual_geometries() if visual else ()
        scene = server.scene
        scene.set_up_direction("+z")
        self.obstacle_nodes = {o.name: self._add_obstacle(f"/scene/{_node_name(o.name)}", o) for o in content.scene}
        # a perceived scene: the true obstacles see-through, and what the camera returned
        self.truth_nodes = [self._add_obstacle(f"/truth/{_node_name(o.name)}", o, opacity=TRUTH_OPACITY)
                            for o in (content.truth or ())]
        self.points_node = None if content.points is None or not len(content.points) else scene.add_point_cloud(
            "/seen/points", np.asarray(content.points, dtype=np.float32), rgb(SEEN_COLOUR), point_size=0.008)
        colour = rgb(ROBOT_COLOUR)
        self.collision_nodes = [scene.add_mesh_simple(f"/robot/collision/{i}", *triangles(g.shape), color=colour,
                                                      visible=collision)
                                for i, g in enumerate(robot.geometries)]
        self.visual_nodes = [scene.add_mesh_simple(f"/robot/visual/{i}", *triangles(g.shape),
                                                   color=tuple(int(255 * c) for c in g.rgba[:3]), visible=visual)
                             for i, g in enumerate(self._visuals)]
        self._frame_camera()
        self.select(0)

    # ----------------------------------------------------------------- building
    def _add_obstacle(self, name: str, o: Obstacle, colour: str | None = None, opacity: float | None = None):
        colour = colour or self.content.colours.get(o.name) or KIND_COLOURS.get(o.kind, KIND_COLOURS["other"])
        wxyz, position = wxyz_position(o.pose)
        return self.server.scene.add_mesh_simple(name, *triangles(o.shape), color=rgb(colour), wxyz=wxyz,
                                                 position=position, flat_shading=isinstance(o.shape, Box),
                                                 opacity=opacity)

    def _frame_camera(self) -> None:
        """Point the initial camera at the robot's motion (its start and goal postures and the tool
        path of the first clip) and the obstacles given their own colour (a row's fruits), from behind
        the robot and to its side, above, looking towards the obstacles around; a floor grid under it."""
        clip = self.clip
        robot = clip.segments[0].robot
        points = [T[:3, 3] for q, seg in ((clip.start, clip.segments[0]), (clip.goal, clip.segments[-1]))
                  for T in seg.robot.geometry_poses(q)]
        points = np.vstack([points, clip.tool_path()]
                           + [o.pose[None, :3, 3] for o in self.content.scene if o.name in self.content.colours])
        lo, hi = points.min(axis=0), points.max(axis=0)
        centre = (lo + hi) / 2
        reach = max(float(np.linalg.norm(hi - lo)), 1.0)
        base = robot.base_pose[:2, 3]
        around = np.array([o.pose[:2, 3] for o in self.content.scene if o.kind not in OWN_KINDS]).reshape(-1, 2)
        nearest = around[np.argsort(np.linalg.norm(around - base, axis=1))[:3]]  # what the robot works on
        towards = (nearest.mean(axis=0) if len(nearest) else base + [0.0, 1.0]) - base
        towards = towards / np.linalg.norm(towards) if np.linalg.norm(towards) > 0.05 else np.array([0.0, 1.0])
        turn = 0.3 if self.content.colours else 0.55  # a row is seen more from the front, so that all of it shows
        side = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]]) @ -towards
        direction = np.r_[side, 0.55]
        self.server.initial_camera.look_at = tuple(centre)
        self.server.initial_camera.position = tuple(centre + direction / np.linalg.norm(direction) * 1.6 * reach)
        extent = 2.0 * np.ceil(reach + 0.5)
        self.server.scene.add_grid("/grid", width=extent, height=extent, cell_size=0.1, section_size=0.5,
                                   position=(float(centre[0]), float(centre[1]), 0.0))

    def _ghost(self, where: str, q: np.ndarray, robot, colour: str, touching: set[str]) -> None:
        for i, (g, T) in enumerate(zip(robot.geometries, robot.geometry_poses(q))):
            wxyz, position = wxyz_position(T)
            hit = g.link in touching
            self._clip_nodes.append(self.server.scene.add_mesh_simple(
                f"/ghost/{where}/{i}", *triangles(g.shape), color=rgb(CONTACT_COLOUR if hit else colour),
                opacity=0.85 if hit else GHOST_OPACITY, wxyz=wxyz, position=position, cast_shadow=False,
                scale=GHOST_SCALE))

    def select(self, index: int) -> None:
        """Show clip `index`: its own obstacles, ghosts, tool path and contacts; the robot at its start."""
        for node in self._clip_nodes:
            node.remove()
        self._clip_nodes = []
        for name, node in self.obstacle_nodes.items():  # undo the last clip's contact colours
            node.visible = True
        self.clip = clip = self.content.clips[index]
        scene = self.server.scene
        for o in clip.obstacles:
            self._clip_nodes.append(self._add_obstacle(f"/clip/obstacles/{_node_name(o.name)}", o))
        touching = {where: set() for where in ("start", "goal")}
        for i, (where, contact) in enumerate(clip.contacts):
            touching[where] |= {contact.first, contact.second}
            robot, q = (clip.segments[0].robot, clip.start) if where == "start" else (clip.segments[-1].robot, clip.goal)
            poses, tcp = robot.collision_poses(q)
            at_link = [T[:3, 3] for g, T in zip(robot.geometries, poses) if g.link == contact.first]
            anchor = at_link[0] if at_link else tcp[:3, 3]  # the link that touches (the carried object: the tool)
            self._clip_nodes.append(scene.add_label(f"/clip/contacts/{i}", f"{where}: {contact}",
                                                    position=tuple(anchor)))
        for name in touching["start"] | touching["goal"]:
            if name in self.obstacle_nodes:  # the obstacle in contact, drawn again in the contact colour
                o = self.content.scene[name]
                self._clip_nodes.append(self._add_obstacle(f"/clip/contact_obstacles/{_node_name(name)}", o,
                                                           CONTACT_COLOUR))
                self.obstacle_nodes[name].visible = False
        self._ghost("start", clip.start, clip.segments[0].robot, START_COLOUR, touching["start"])
        self._ghost("goal", clip.goal, clip.segments[-1].robot, GOAL_COLOUR, touching["goal"])
        path = clip.tool_path()
        if len(path) > 1:
            segments = np.stack([path[:-1], path[1:]], axis=1)
            self._clip_nodes.append(scene.add_line_segments("/clip/tool_path", segments, rgb(PATH_COLOUR),
                                                            thickness=0.006))
        self.show(0.0)

    # ----------------------------------------------------------------- posing
    def show(self, t: float) -> np.ndarray:
        """Pose the robot (and what it carries) at time `t` [s] of the selected clip; returns the posture (dof,)."""
        segment, q = self.clip.at(t)
        poses, tcp = segment.robot.collision_poses(q)
        with self.server.atomic():
            for node, T in zip(self.collision_nodes, poses):
                node.wxyz, node.position = wxyz_position(T)
            if self.visual_nodes:
                for node, T in zip(self.visual_nodes, segment.robot.visual_poses(q)):
                    node.wxyz, node.position = wxyz_position(T)
            self._show_attached(segment.attached, tcp)
            carried = self.clip.carried
            if carried in self.obstacle_nodes:
                self.obstacle_nodes[carried].visible = not self.clip.picked(segment)
        return q

    def _show_attached(self, attached, tcp: np.ndarray) -> None:
        if attached is not self._attached_of:
            if self._attached_node is not None:
                self._attached_node.remove()
                self._attached_node = None
            if attached is not None:
                self._attached_node = self.server.scene.add_mesh_simple(
                    "/robot/attached", *triangles(attached.shape), color=rgb(ATTACHED_COLOUR))
            self._attached_of = attached
        if self._attached_node is not None:
            self._attached_node.wxyz, self._attached_node.position = wxyz_position(tcp @ attached.pose)

    def set_visibility(self, *, collision: bool | None = None, visual: bool | None = None,
                       ghosts: bool | None = None, path: bool | None = None, truth: bool | None = None,
                       points: bool | None = None) -> None:
        """Show or hide parts of the picture (None leaves a part as it is)."""
        seen = [self.points_node] if self.points_node is not None else []
        for nodes, on in ((self.collision_nodes, collision), (self.visual_nodes, visual), (self.truth_nodes, truth),
                          (seen, points)):
            if on is not None:
                for node in nodes:
                    node.visible = on
        for node in self._clip_nodes:
            name = getattr(node, "name", "")
            if ghosts is not None and name.startswith("/ghost/"):
                node.visible = ghosts
            if path is not None and name == "/clip/tool_path":
                node.visible = path
