"""Scenario files: one planning problem (robot, obstacles, start, goal, carried object, resolution).

A scenario is YAML; see `scenarios/README.md` for the format. `load_scenario` validates every
field strictly and raises `ScenarioError` naming the file, the field and what was expected.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ._context import PlanningContext
from ._fields import Fields, describe, is_regular_file, load_yaml_mapping, short
from .collision import DEFAULT_BACKEND, CollisionChecker, MotionResolution
from ._errors import InputError, RobotModelError, ScenarioError
from ._geometry import SHAPE_NAMES, Box, Capsule, Cylinder, Shape, Sphere, pose
from ._limits import (MAX_ANGLE_RAD, MAX_ANGLE_STEP_RAD, MAX_COORDINATE_M, MAX_DISTANCE_STEP_M, MAX_NAME_CHARS,
                      MAX_OBSTACLES, MAX_PADDING_M, MAX_SIZE_M, MAX_TEXT_CHARS, MIN_ANGLE_STEP_RAD,
                      MIN_DISTANCE_STEP_M, MIN_SIZE_M, MIN_SPEED_SCALE)
from ._resources import scenarios_dir
from ._robot import JOINT_LIMIT_TOLERANCE, Robot, load_robot
from ._scene import OBSTACLE_KINDS, AttachedObject, Obstacle, Scene


@dataclass(frozen=True, eq=False)
class Scenario:
    """A loaded planning problem.

    `start`, `goal` and every entry of `configurations` are (dof,) arrays in radians (revolute) and
    metres (prismatic). `expected` records what the author designed (`start_valid`, `goal_valid`,
    `solvable`), for tests and reports. `speed_scale` (0, 1] scales the velocity and acceleration
    limits of this motion's trajectory (a retreat carrying fruit moves slower). `padding_m` is the
    clearance every planner keeps: its checker grows the obstacles by it, while re-validation checks
    the exact geometry at a finer resolution. `truth`: where `scene` is what a camera perceived
    (`harvestbench.perception.perceive`), the true scene, in which a benchmark trial re-checks the
    returned path; `truth_solvable` whether a planner solved the problem in it; `seen_points` (N, 3)
    [m, world] the camera's returns that `scene` holds as boxes (for pictures).
    """

    name: str
    path: Path | None
    robot: Robot
    scene: Scene
    start: np.ndarray
    goal: np.ndarray
    attached: AttachedObject | None = None
    resolution: MotionResolution = field(default_factory=MotionResolution)
    configurations: dict[str, np.ndarray] = field(default_factory=dict)
    expected: dict[str, Any] = field(default_factory=dict)
    description: str = ""
    assumptions: dict[str, str] = field(default_factory=dict)
    speed_scale: float = 1.0
    padding_m: float = 0.0
    truth: Scene | None = None
    truth_solvable: bool | None = None
    seen_points: np.ndarray | None = None

    def context(self, backend: str = DEFAULT_BACKEND, *, with_attached: bool = True) -> PlanningContext:
        """A new `PlanningContext` of this problem: its robot, scene, carried object (unless told not
        to), resolution, padding and speed scale, on `backend` ('fcl' or 'fast')."""
        return PlanningContext(self.robot, self.scene, self.attached if with_attached else None,
                               resolution=self.resolution, padding_m=self.padding_m, backend=backend,
                               speed_scale=self.speed_scale)

    def checker(self, backend: str = DEFAULT_BACKEND, *, with_attached: bool = True) -> CollisionChecker:
        """A fresh planning checker of this scenario: `context(backend, with_attached=...).planning`
        (obstacles grown by `padding_m`, motions at `resolution`); the same arguments as `context`."""
        return self.context(backend, with_attached=with_attached).planning

    def configuration(self, name: str) -> np.ndarray:
        """A named configuration: 'start', 'goal', 'home' or one listed under `configurations`."""
        named = {"start": self.start, "goal": self.goal, "home": self.robot.home, **self.configurations}
        if name not in named:
            raise KeyError(f"scenario '{self.name}' has no configuration '{name}' (known: {', '.join(named)})")
        return named[name]


#: configuration names a scenario's `configurations` may not take
RESERVED_CONFIGURATIONS = ("start", "goal", "home")


def resolve_scenario_path(name_or_path: str | Path) -> Path:
    """A scenario file path from a path or a shipped scenario's name ('paper_2dof' or 'paper_2dof.yaml')."""
    text = str(name_or_path)
    if len(text) > 4096:
        raise ScenarioError(f"{short(text)!r}: the scenario path is longer than 4096 characters")
    path = Path(name_or_path)
    if is_regular_file(path):
        return path
    for candidate in (scenarios_dir() / path.name, scenarios_dir() / f"{path.name}.yaml"):
        if len(path.parts) == 1 and is_regular_file(candidate):
            return candidate
    raise ScenarioError(f"{short(text, 300)}: scenario file does not exist (shipped scenarios are in {scenarios_dir()})")


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Load and validate a scenario file (a path, or the name of a shipped scenario)."""
    path = resolve_scenario_path(name_or_path)
    f = Fields(load_yaml_mapping(path, ScenarioError), path, "", ScenarioError)
    name = f.string("name", default=path.stem, max_chars=MAX_NAME_CHARS)
    description = f.string("description", default="")
    robot_ref = f.string("robot", max_chars=MAX_TEXT_CHARS)
    base = _base_pose(f)
    robot = _load_robot_for(robot_ref, path, base)
    if f.has("locked_joints"):
        lf = f.mapping("locked_joints")
        values = {key: lf.number(key, low=-MAX_COORDINATE_M, high=MAX_COORDINATE_M) for key in lf.keys()}
        lf.finish()
        try:
            robot = robot.with_locked_joints(values)
        except RobotModelError as exc:
            f.fail("locked_joints", str(exc))
    units = f.string("joint_units", default="rad", choices=("rad", "deg"))

    configurations: dict[str, np.ndarray] = {}
    if f.has("configurations"):
        cf = f.mapping("configurations")
        if len(cf.keys()) > 1000:
            f.fail("configurations", f"expected at most 1,000 named configurations, got {len(cf.keys()):,}")
        for key in cf.keys():
            if not isinstance(key, str) or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_-]{0,63}", key) \
                    or key in RESERVED_CONFIGURATIONS:
                cf.fail(cf.path(short(key, 60)), "expected a name of letters, digits, _ and - (not start, goal or "
                                                 f"home: those are the scenario's own), got {short(key)!r}")
            configurations[key] = _configuration(cf, key, robot, units, configurations)
        cf.finish()
    start = _configuration(f, "start", robot, units, configurations)
    goal = _configuration(f, "goal", robot, units, configurations)

    obstacles, first_of = [], {}  # first_of: each obstacle name -> the index of its entry in the file
    for i, item in enumerate(f.items("obstacles", default=[], max_items=MAX_OBSTACLES)):
        of = Fields(item, path, f"obstacles[{i}]", ScenarioError)
        obstacle_name = of.string("name", max_chars=MAX_NAME_CHARS)
        kind = of.string("kind", choices=OBSTACLE_KINDS)
        if of.peek("shape") == CLOUD_SHAPE:  # a point cloud: the boxes of its occupied voxels
            cloud = _cloud_fields(of, path)
            of.finish()
            try:
                made = cloud.obstacles(obstacle_name, kind)
            except InputError as exc:
                of.fail(of.path("voxel_m"), str(exc))
            if len(obstacles) + len(made) > MAX_OBSTACLES:
                of.fail(of.path("voxel_m"), f"its {len(made):,} boxes make {len(obstacles) + len(made):,} obstacles, "
                                            f"more than a scene's {MAX_OBSTACLES:,}: give a larger voxel_m")
        else:
            shape = _shape_fields(of)
            T = _pose_fields(of)
            of.finish()
            made = [Obstacle(obstacle_name, kind, shape, T)]
        for o in made:
            if o.name in first_of:
                f.fail(f"obstacles[{i}].name", f"expected unique obstacle names; '{short(o.name, 100)}' is used "
                                               f"twice (first by obstacles[{first_of[o.name]}])")
            first_of[o.name] = i
        obstacles += made

    attached = None
    if f.has("attached"):
        af = f.mapping("attached")
        attached_name = af.string("name", max_chars=MAX_NAME_CHARS)
        kind = af.string("kind", default="fruit", choices=OBSTACLE_KINDS)
        shape = _shape_fields(af)
        T = _pose_fields(af)
        touch = af.items("touch_links", default=[], max_items=1000)
        for j, link in enumerate(touch):
            if link not in robot.link_names:
                af.fail(af.path(f"touch_links[{j}]"),
                        f"expected a link of robot '{robot.name}' ({', '.join(robot.link_names)}); got {short(link)}")
        af.finish()
        attached = AttachedObject(attached_name, shape, T, kind, tuple(touch))

    resolution = MotionResolution()
    if f.has("resolution"):
        rf = f.mapping("resolution")
        resolution = MotionResolution(
            angle_rad=rf.number("angle_rad", default=resolution.angle_rad, low=MIN_ANGLE_STEP_RAD,
                                high=MAX_ANGLE_STEP_RAD, unit="rad"),
            distance_m=rf.number("distance_m", default=resolution.distance_m, low=MIN_DISTANCE_STEP_M,
                                 high=MAX_DISTANCE_STEP_M, unit="m"))
        rf.finish()

    expected: dict[str, Any] = {}
    if f.has("expected"):
        ef = f.mapping("expected")
        for key in ("start_valid", "goal_valid", "solvable", "straight_line_valid"):
            if ef.has(key):
                value = ef.raw(key)
                if not isinstance(value, bool):
                    ef.fail(ef.path(key), f"expected true or false, got {describe(value)}")
                expected[key] = value
        ef.finish()
    padding = f.number("padding_m", default=0.0, low=0.0, high=MAX_PADDING_M, unit="m")
    speed_scale = f.number("speed_scale", default=1.0, low=MIN_SPEED_SCALE, high=1.0)
    assumptions = f.texts("assumptions")
    f.finish()
    return Scenario(name=name, path=path, robot=robot, scene=Scene(obstacles), start=start, goal=goal,
                    attached=attached, resolution=resolution, configurations=configurations,
                    expected=expected, description=description, speed_scale=speed_scale, padding_m=padding,
                    assumptions=assumptions)


def _load_robot_for(ref: str, scenario_path: Path, base: np.ndarray | None) -> Robot:
    local = scenario_path.parent / ref
    try:
        exists = ref not in ("", ".") and len(ref) < 4096 and local.exists()
    except OSError:  # a name longer than the file system allows
        exists = False
    try:
        return load_robot(local.resolve() if exists else ref, base_pose=base)
    except RobotModelError as exc:
        raise ScenarioError(f"{scenario_path}: field 'robot': {exc}") from None


def _configuration(f: Fields, key: str, robot: Robot, units: str, named: dict[str, np.ndarray]) -> np.ndarray:
    value = f.raw(key)
    field_name = f.path(key)
    if isinstance(value, str):
        if value == "home":
            return robot.home.copy()
        if value in named:
            return named[value].copy()
        f.fail(field_name, f"expected a list of {robot.dof} joint values or a configuration name "
                           f"(home{''.join(', ' + n for n in named)}); got {short(value)!r}")
    q = f.check_vector(value, field_name, length=robot.dof)
    if units == "deg":
        revolute = np.array([t == "revolute" for t in robot.joint_types])
        q = np.where(revolute, np.radians(q), q)
    for i, joint in enumerate(robot.joint_names):
        if not (robot.lower[i] - JOINT_LIMIT_TOLERANCE <= q[i] <= robot.upper[i] + JOINT_LIMIT_TOLERANCE):
            unit = "m" if robot.joint_types[i] == "prismatic" else "rad"
            f.fail(f"{field_name}[{i}]", f"joint '{joint}' = {q[i]:.4f} {unit} is outside its limits "
                                         f"[{robot.lower[i]:.4f}, {robot.upper[i]:.4f}] {unit}")
    return q


#: an obstacle's `shape` that names a point cloud (`_cloud_fields`)
CLOUD_SHAPE = "point_cloud"
#: inline points of a scenario's cloud at most (larger clouds: a PLY file)
MAX_INLINE_POINTS = 10_000


def _cloud_fields(f: Fields, scenario_path: Path) -> "PointCloud":
    """A `PointCloud` obstacle: `file` (a PLY or PCD file, relative to the scenario's folder) or `points`
    (inline [x, y, z] lists, at most `MAX_INLINE_POINTS`), `point_radius_m`, `voxel_m`, and the pose
    (xyz, rpy) of the cloud's frame."""
    from .perception import PointCloud, read_cloud

    f.string("shape", choices=(CLOUD_SHAPE,))
    if f.has("file") == f.has("points"):
        f.fail(f.path("file"), "expected the cloud's points: a PLY file (file) or a list of [x, y, z] (points), "
                               "one of the two")
    if f.has("file"):
        cloud_file = scenario_path.parent / f.string("file", max_chars=4096)
        try:
            points = read_cloud(cloud_file)
        except InputError as exc:
            f.fail(f.path("file"), str(exc))
    else:
        items = f.items("points", max_items=MAX_INLINE_POINTS)
        points = np.array([f.check_vector(p, f.path(f"points[{k}]"), length=3, low=-MAX_COORDINATE_M,
                                          high=MAX_COORDINATE_M, unit="m") for k, p in enumerate(items)]).reshape(-1, 3)
    radius = f.number("point_radius_m", default=0.005, low=MIN_SIZE_M, high=1.0, unit="m")
    voxel = f.number("voxel_m", low=MIN_SIZE_M, high=10.0, unit="m") if f.has("voxel_m") else None
    T = _pose_fields(f)
    try:
        return PointCloud(points, radius, voxel, T)
    except InputError as exc:
        f.fail(f.path("points" if f.has("points") else "file"), str(exc))


def _shape_fields(f: Fields) -> Shape:
    kind = f.string("shape", choices=SHAPE_NAMES)
    size = dict(low=MIN_SIZE_M, high=MAX_SIZE_M, unit="m")
    if kind == "box":
        return Box(tuple(f.vector("size", length=3, **size)))
    if kind == "sphere":
        return Sphere(f.number("radius", **size))
    radius, length = f.number("radius", **size), f.number("length", **size)
    return Cylinder(radius, length) if kind == "cylinder" else Capsule(radius, length)


def _pose_fields(f: Fields) -> np.ndarray:
    xyz = f.vector("xyz", length=3, default=np.zeros(3), low=-MAX_COORDINATE_M, high=MAX_COORDINATE_M, unit="m")
    rpy = f.vector("rpy", length=3, default=np.zeros(3), low=-MAX_ANGLE_RAD, high=MAX_ANGLE_RAD, unit="rad")
    return pose(xyz, rpy)


def _base_pose(f: Fields) -> np.ndarray | None:
    if not f.has("base_pose"):
        return None
    bf = f.mapping("base_pose")
    T = _pose_fields(bf)
    bf.finish()
    return T
