"""MoveIt planning scenes and motion plan requests (the files MotionBenchMaker writes) <-> scenarios.

Read: a `moveit_msgs/PlanningScene` YAML (`world.collision_objects[*]`: `id`, `header.frame_id`,
an optional object `pose`, `primitives` of type box / sphere / cylinder / cone, numeric (1-4) or by
name, with `primitive_poses`; MoveIt's dimensions: box `[x, y, z]`, sphere `[radius]`, cylinder and
cone `[height, radius]`) and a `moveit_msgs/MotionPlanRequest` YAML (`start_state.joint_state` names
and positions, `goal_constraints[0].joint_constraints`, `group_name`). Joints are matched by name.
Every departure from the files is said, per problem: a joint of the request the robot does not
have is ignored and noted; a robot joint the request does not give, a value outside the limits, a
pose goal, mesh or plane geometry, an attached object or an unknown frame refuse the problem with
the reason; a cone becomes the cylinder around it (conservative) and is noted. An octomap
(`world.octomap`, sensed occupancy: an OctoMap OcTree, binary or full) is imported as obstacles, its
finest voxels as a point cloud's boxes and its coarser leaves one box each (`perception._octomap`),
and noted. Vectors may be mappings ({x, y, z}) or lists ([x, y, z], as robowflex writes them for
MotionBenchMaker); an all-zero quaternion is the identity, as in MoveIt.

Message fields that harvestbench does not use are ignored (MoveIt's messages carry many).

Write (`export_moveit`): a scenario's obstacles as collision objects in the `world` frame
(capsules as a cylinder with a sphere on each end, the exact union, which the reader merges back),
its kind as the object `type` (`db: harvestbench`), the robot's base pose as the virtual joint of
`robot_state.multi_dof_joint_state`, and start and goal as a joint state (with the locked joints'
values, e.g. the finger opening) and joint constraints. On reading, the start state's values of
joints the robot locks set them for the problem (noted).
"""

from __future__ import annotations

import math
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ._errors import HarvestBenchError, ScenarioError
from ._fields import Fields, load_yaml_mapping, short
from ._geometry import Box, Capsule, Cylinder, Shape, Sphere, checked_pose
from ._limits import MAX_COORDINATE_M, MAX_OBSTACLES, MAX_SIZE_M, MIN_SIZE_M
from ._robot import JOINT_LIMIT_TOLERANCE, Robot
from ._scenario import Scenario
from ._scene import OBSTACLE_KINDS, Obstacle, Scene

PRIMITIVES = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}
WORLD_FRAMES = ("", "world", "/world", "map")
VIRTUAL_JOINT = "virtual_joint"
KIND_DB = "harvestbench"
#: the fields of a moveit_msgs/CollisionObject (any other is refused: a misspelt `primitives` would drop
#: an obstacle); meshes, planes and subframes are refused or ignored as the reader says
OBJECT_FIELDS = frozenset({"id", "header", "type", "pose", "primitives", "primitive_poses", "meshes", "mesh_poses",
                           "planes", "plane_poses", "subframe_names", "subframe_poses", "operation"})
#: the fields of a moveit_msgs/PlanningScene, of its world, and of a MotionPlanRequest
SCENE_FIELDS = frozenset({"name", "robot_state", "robot_model_name", "fixed_frame_transforms", "allowed_collision_matrix",
                          "link_padding", "link_scale", "object_colors", "world", "is_diff"})
WORLD_FIELDS = frozenset({"collision_objects", "octomap"})
#: the fields of an octomap_msgs/OctomapWithPose and of its Octomap
OCTOMAP_FIELDS = frozenset({"header", "origin", "octomap"})
OCTREE_FIELDS = frozenset({"header", "binary", "id", "resolution", "data"})
REQUEST_FIELDS = frozenset({"workspace_parameters", "start_state", "goal_constraints", "path_constraints",
                            "trajectory_constraints", "reference_trajectories", "pipeline_id", "planner_id", "group_name",
                            "num_planning_attempts", "allowed_planning_time", "max_velocity_scaling_factor",
                            "max_acceleration_scaling_factor", "cartesian_speed_limited_link", "max_cartesian_speed"})


def _known_fields(f: Fields, data: Any, known: frozenset, what: str) -> None:
    """Refuse a field of `data` that is not one of the message's (a misspelt key would drop its content)."""
    unknown = sorted(str(k) for k in data if k not in known) if isinstance(data, dict) else []
    if unknown:
        f.fail(f.path(unknown[0]), f"not a field of a MoveIt {what} (misspelt?); its fields are {', '.join(sorted(known))}")
#: joint goals are exported with this tolerance either side [rad / m]
GOAL_TOLERANCE = 1e-6


class MoveItImportError(ScenarioError):
    """A MoveIt scene or request that does not make a harvestbench problem (the message says why)."""


@dataclass
class MoveItProblem:
    """One imported problem: the scenario (None when refused), what was noted, and why it was refused."""

    name: str
    scenario: Scenario | None
    notes: list[str] = field(default_factory=list)
    refused: str = ""


# --------------------------------------------------------------------------- rotations
def quaternion_matrix(x: float, y: float, z: float, w: float) -> np.ndarray:
    """Rotation (3, 3) of a quaternion (any non-zero norm: it is normalised)."""
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if not math.isfinite(n) or n < 1e-9:
        raise ValueError("expected a non-zero quaternion")
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def matrix_quaternion(R: np.ndarray) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation matrix (Shepperd's method: the largest pivot)."""
    t = np.trace(R)
    if t > max(R[0, 0], R[1, 1], R[2, 2]):
        s = 2.0 * math.sqrt(1.0 + t)
        return (float((R[2, 1] - R[1, 2]) / s), float((R[0, 2] - R[2, 0]) / s), float((R[1, 0] - R[0, 1]) / s),
                float(s / 4))
    i = int(np.argmax(np.diag(R)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * math.sqrt(max(0.0, 1.0 + R[i, i] - R[j, j] - R[k, k]))
    q = [0.0, 0.0, 0.0, 0.0]
    q[i], q[j], q[k], q[3] = s / 4, (R[j, i] + R[i, j]) / s, (R[k, i] + R[i, k]) / s, (R[k, j] - R[j, k]) / s
    return float(q[0]), float(q[1]), float(q[2]), float(q[3])


def matrix_rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation, accurate near pitch +-pi/2."""
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:  # gimbal lock: roll and yaw share one axis
        return 0.0, pitch, math.atan2(-R[0, 1], R[1, 1])
    return math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])


# --------------------------------------------------------------------------- reading
def _numbers(f: Fields, key: str, names: str, defaults: tuple[float, ...], low: float, high: float) -> list[float]:
    """A message's vector field as numbers: a mapping {x, y, z(, w)} (MoveIt's own YAML) or a list of
    them (as robowflex, which MotionBenchMaker uses, writes it)."""
    raw = f.raw(key)
    if isinstance(raw, (list, tuple)):
        if len(raw) != len(names):
            f.fail(f.path(key), f"expected {len(names)} numbers ({', '.join(names)}), got {len(raw)}")
        return [f.check_number(v, f.path(f"{key}[{i}]"), low=low, high=high) for i, v in enumerate(raw)]
    mf = Fields(raw, f.source, f.path(key), f.error)
    values = [mf.number(a, default=d, low=low, high=high) for a, d in zip(names, defaults)]
    mf.finish()
    return values


def _rotation(q: list[float]) -> np.ndarray:
    """The rotation of a quaternion (x, y, z, w); all zeros (an unset message) is the identity, as MoveIt has it."""
    if not any(q):
        return np.eye(3)
    return quaternion_matrix(*q)


def _pose(f: Fields, key: str) -> np.ndarray:
    """A geometry_msgs/Pose field (position, orientation) as (4, 4); missing: identity."""
    if not f.has(key):
        return np.eye(4)
    pf = f.mapping(key)
    T = np.eye(4)
    if pf.has("position"):
        T[:3, 3] = _numbers(pf, "position", "xyz", (0.0, 0.0, 0.0), -MAX_COORDINATE_M, MAX_COORDINATE_M)
    if pf.has("orientation"):
        q = _numbers(pf, "orientation", "xyzw", (0.0, 0.0, 0.0, 1.0), -1e3, 1e3)
        try:
            T[:3, :3] = _rotation(q)
        except ValueError as exc:
            pf.fail(pf.path("orientation"), str(exc))
    pf.finish()
    return T


def _primitive(pf: Fields, notes: list[str], what: str) -> Shape:
    raw = pf.raw("type")
    kind = PRIMITIVES.get(raw) if isinstance(raw, int) and not isinstance(raw, bool) else (
        raw.lower() if isinstance(raw, str) and raw.lower() in PRIMITIVES.values() else None)
    if kind is None:
        pf.fail(pf.path("type"), f"expected a primitive type 1-4 or box / sphere / cylinder / cone, got {short(raw)!r}")
    dims = pf.vector("dimensions", low=MIN_SIZE_M, high=MAX_SIZE_M, unit="m")
    need = {"box": 3, "sphere": 1, "cylinder": 2, "cone": 2}[kind]
    if len(dims) != need:
        pf.fail(pf.path("dimensions"), f"a {kind} has {need} dimensions, got {len(dims)}")
    pf.finish()
    if kind == "box":
        return Box(tuple(float(v) for v in dims[:3]))
    if kind == "sphere":
        return Sphere(float(dims[0]))
    if kind == "cone":
        notes.append(f"{what}: a cone, imported as the cylinder around it (height {dims[0]:g} m, radius {dims[1]:g} m)")
    return Cylinder(float(dims[1]), float(dims[0]))


def _merge_capsule(shapes: list[Shape], poses: list[np.ndarray]) -> tuple[list[Shape], list[np.ndarray]]:
    """A cylinder with a sphere of its radius on each end centre (the exact union of a capsule, as
    `export_moveit` writes one) as that capsule; anything else as it is."""
    if len(shapes) != 3 or not isinstance(shapes[0], Cylinder) or not all(isinstance(s, Sphere) for s in shapes[1:]):
        return shapes, poses
    cyl, T = shapes[0], poses[0]
    ends = [T[:3, 3] + side * cyl.length / 2 * T[:3, 2] for side in (1.0, -1.0)]
    for sphere, P, end in zip(shapes[1:], poses[1:], ends):
        if abs(sphere.radius - cyl.radius) > 1e-12 or np.linalg.norm(P[:3, 3] - end) > 1e-9:
            return shapes, poses
    return [Capsule(cyl.radius, cyl.length)], [T]


def read_planning_scene(path: str | Path, robot: Robot) -> tuple[list[Obstacle], np.ndarray | None, list[str]]:
    """(obstacles in the world frame, the robot's base pose from the virtual joint or None, notes) of
    a MoveIt PlanningScene YAML; objects in the robot's root frame stand at that base pose (the
    robot's own where the scene gives none). Refusals raise `MoveItImportError` naming the file and field."""
    path = Path(path)
    data = load_yaml_mapping(path, MoveItImportError)
    f = Fields(data, path, "", MoveItImportError)
    _known_fields(f, data, SCENE_FIELDS, "PlanningScene")
    notes: list[str] = []
    base = None
    if f.has("robot_state"):
        rs = f.mapping("robot_state")
        if rs.items("attached_collision_objects", default=[]):
            rs.fail(rs.path("attached_collision_objects"), "attached collision objects are not imported")
        if rs.has("multi_dof_joint_state"):
            md = rs.mapping("multi_dof_joint_state")
            names = md.items("joint_names", default=[])
            transforms = md.items("transforms", default=[])
            for k, name in enumerate(names):
                if name == VIRTUAL_JOINT and k < len(transforms):
                    tf = Fields(transforms[k], path, md.path(f"transforms[{k}]"), MoveItImportError)
                    base = _transform(tf)
    root_frames = WORLD_FRAMES + (robot.link_names[0],)
    obstacles: list[Obstacle] = []
    world = f.mapping("world") if f.has("world") else None
    if world is not None:
        _known_fields(world, data["world"], WORLD_FIELDS, "PlanningSceneWorld")
    if world is not None and world.has("octomap"):
        obstacles += _octomap(world, data["world"]["octomap"], robot, base, root_frames, notes)
    for i, item in enumerate(world.items("collision_objects", default=[], max_items=MAX_OBSTACLES) if world else []):
        of = Fields(item, path, f"world.collision_objects[{i}]", MoveItImportError)
        _known_fields(of, item, OBJECT_FIELDS, "CollisionObject")
        name = of.string("id")
        if of.items("subframe_names", default=[]):
            notes.append(f"world.collision_objects[{i}] '{name}': subframes ignored (named frames, no geometry)")
        frame = ""
        if of.has("header"):
            frame = str(of.mapping("header").raw("frame_id", ""))
        if frame not in root_frames:
            of.fail(of.path("header.frame_id"), f"expected the world frame or the robot's root "
                                               f"'{robot.link_names[0]}', got {short(frame)!r}")
        kind = "other"
        if of.has("type"):
            tf = of.mapping("type")
            key, db = tf.raw("key", ""), tf.raw("db", "")
            if db == KIND_DB and key in OBSTACLE_KINDS:
                kind = key
        for unsupported in ("meshes", "planes"):
            if of.items(unsupported, default=[]):
                of.fail(of.path(unsupported), f"{unsupported} are not imported (primitives only)")
        operation = of.raw("operation", 0)
        if operation not in (0, b"\x00", "\x00", "ADD", "add"):
            of.fail(of.path("operation"), f"only ADD (0) objects are imported, got {short(operation)!r}")
        origin = _pose(of, "pose")
        if frame == robot.link_names[0] and frame not in WORLD_FRAMES:  # the root stands at the scene's base
            origin = (robot.base_pose if base is None else base) @ origin
        prims = of.items("primitives", default=[])
        prim_poses = of.items("primitive_poses", default=[])
        if len(prims) != len(prim_poses):
            of.fail(of.path("primitive_poses"), f"expected one pose per primitive ({len(prims)}), got {len(prim_poses)}")
        shapes = [_primitive(Fields(p, path, of.path(f"primitives[{j}]"), MoveItImportError), notes, f"{name}[{j}]")
                  for j, p in enumerate(prims)]
        poses = []
        for j, p in enumerate(prim_poses):
            holder = Fields({"pose": p}, path, of.path(f"primitive_poses[{j}]"), MoveItImportError)
            poses.append(origin @ _pose(holder, "pose"))
        if not shapes:
            notes.append(f"world.collision_objects[{i}] '{name}': no primitives, nothing imported")
        shapes, poses = _merge_capsule(shapes, poses)
        for j, (shape, T) in enumerate(zip(shapes, poses)):
            obstacle_name = name if len(shapes) == 1 else f"{name}/{j}"
            obstacles.append(Obstacle(obstacle_name, kind, shape, checked_pose(T, obstacle_name)))
    counts = Counter(o.name for o in obstacles)
    for n, count in counts.items():
        if count > 1:
            raise MoveItImportError(f"{path}: collision object id '{n}' is used {count} times")
    return obstacles, base, notes


def _octomap(world: Fields, raw: Any, robot: Robot, base: np.ndarray | None, root_frames: tuple[str, ...],
             notes: list[str]) -> list[Obstacle]:
    """The obstacles of the scene's `world.octomap` (an octomap_msgs/OctomapWithPose) in the world frame."""
    from .perception._octomap import octomap_obstacles

    of = world.mapping("octomap")
    _known_fields(of, raw, OCTOMAP_FIELDS, "OctomapWithPose")
    header = of.mapping("header") if of.has("header") else None
    tree = of.mapping("octomap") if of.has("octomap") else None
    if tree is not None:
        _known_fields(tree, raw.get("octomap"), OCTREE_FIELDS, "Octomap")
    data = tree.items("data", default=[]) if tree is not None else []
    if not data:  # an empty octomap, in whatever frame: nothing sensed
        return []
    frame = str(header.raw("frame_id", "")) if header is not None else ""
    if frame not in root_frames:
        of.fail(of.path("header.frame_id"), f"expected the world frame or the robot's root '{robot.link_names[0]}', "
                                            f"got {short(frame)!r}")
    origin = _pose(of, "origin")
    if frame == robot.link_names[0] and frame not in WORLD_FRAMES:
        origin = (robot.base_pose if base is None else base) @ origin
    binary = tree.raw("binary", False)
    if not isinstance(binary, bool):
        tree.fail(tree.path("binary"), f"expected true or false, got {short(binary)!r}")
    tree_id = tree.string("id", "OcTree")
    if not binary and tree_id != "OcTree":
        tree.fail(tree.path("id"), f"a full (binary: false) tree is read as an OcTree, got {short(tree_id)!r} (write it "
                                   "binary: its occupancy alone)")
    resolution = tree.number("resolution", low=MIN_SIZE_M, high=10.0, unit="m")
    if not all(isinstance(v, int) and not isinstance(v, bool) and -128 <= v <= 255 for v in data):
        tree.fail(tree.path("data"), "expected a list of bytes (integers in [-128, 255])")
    values = np.asarray(data, dtype=np.int64)
    try:
        obstacles = octomap_obstacles((values & 0xFF).astype(np.uint8).tobytes(), binary, resolution,
                                      checked_pose(origin, "octomap"), name="octomap")
    except HarvestBenchError as exc:
        tree.fail(tree.path("data"), str(exc))
    notes.append(f"world.octomap: {len(values):,} bytes of {'binary ' if binary else ''}{tree_id} at {resolution:g} m "
                 f"imported as {len(obstacles):,} boxes (its occupied voxels)")
    return obstacles


def _transform(tf: Fields) -> np.ndarray:
    """A geometry_msgs/Transform (translation, rotation) as (4, 4)."""
    T = np.eye(4)
    if tf.has("translation"):
        T[:3, 3] = _numbers(tf, "translation", "xyz", (0.0, 0.0, 0.0), -MAX_COORDINATE_M, MAX_COORDINATE_M)
    if tf.has("rotation"):
        try:
            T[:3, :3] = _rotation(_numbers(tf, "rotation", "xyzw", (0.0, 0.0, 0.0, 1.0), -1e3, 1e3))
        except ValueError as exc:
            tf.fail(tf.path("rotation"), str(exc))
    return T


def read_request(path: str | Path, robot: Robot) -> tuple[np.ndarray, np.ndarray, str, list[str], dict[str, float]]:
    """(start, goal, group name, notes, values of the joints the robot locks) of a MoveIt
    MotionPlanRequest YAML with a joint goal (locked joints, such as the Panda's fingers, keep the
    start state's value for the whole problem)."""
    path = Path(path)
    data = load_yaml_mapping(path, MoveItImportError)
    f = Fields(data, path, "", MoveItImportError)
    _known_fields(f, data, REQUEST_FIELDS, "MotionPlanRequest")
    for constrained in ("path_constraints", "trajectory_constraints"):
        value = data.get(constrained)
        if isinstance(value, dict) and any(value.get(k) for k in value if k != "name"):
            f.fail(constrained, "constraints along the path are not imported (the problem would be another)")
    notes: list[str] = []
    group = str(f.raw("group_name", ""))
    js = f.mapping("start_state").mapping("joint_state")
    names, positions = js.items("name"), js.items("position")
    if len(names) != len(positions):
        js.fail(js.path("position"), f"expected one position per name ({len(names)}), got {len(positions)}")
    start_values = {}
    for k, (n, v) in enumerate(zip(names, positions)):
        if str(n) in start_values:
            js.fail(js.path(f"name[{k}]"), f"joint '{short(str(n))}' is named twice")
        start_values[str(n)] = js.check_number(v, js.path(f"position[{k}]"))
    goals = f.items("goal_constraints")
    if not goals:
        f.fail("goal_constraints", "expected a goal constraint")
    if len(goals) > 1:
        notes.append(f"{len(goals)} goal constraints: the first is the goal")
    gf = Fields(goals[0], path, "goal_constraints[0]", MoveItImportError)
    for other in ("position_constraints", "orientation_constraints", "visibility_constraints"):
        if gf.items(other, default=[]):
            gf.fail(gf.path(other), "only joint-space goals are imported (this goal is a pose)")
    goal_values = {}
    for k, item in enumerate(gf.items("joint_constraints")):
        jf = Fields(item, path, gf.path(f"joint_constraints[{k}]"), MoveItImportError)
        joint = jf.string("joint_name")
        if joint in goal_values:
            jf.fail(jf.path("joint_name"), f"joint '{short(joint)}' has a second constraint")
        goal_values[joint] = jf.check_number(jf.raw("position"), jf.path("position"))
    locked = {n: v for n, v in start_values.items() if n in robot.locked_joints}
    start = _joint_vector({n: v for n, v in start_values.items() if n not in locked}, robot, path,
                          "start_state.joint_state", notes)
    goal = _joint_vector({n: v for n, v in goal_values.items() if n not in robot.locked_joints}, robot, path,
                         "goal_constraints[0].joint_constraints", notes)
    return start, goal, group, notes, locked


def _joint_vector(values: dict[str, float], robot: Robot, path: Path, where: str, notes: list[str]) -> np.ndarray:
    extra = [n for n in values if n not in robot.joint_names]
    if extra:
        notes.append(f"{where}: ignored {', '.join(extra)} (not joints of robot '{robot.name}')")
    q = np.empty(robot.dof)
    for i, joint in enumerate(robot.joint_names):
        if joint not in values:
            raise MoveItImportError(f"{path}: field '{where}': no value for joint '{joint}' of robot '{robot.name}'")
        q[i] = values[joint]
        if joint in robot.continuous_joints and np.isfinite(q[i]) and not -math.pi <= q[i] <= math.pi:
            turned = math.remainder(q[i], 2 * math.pi)  # the same orientation within the one turn planned
            notes.append(f"{where}: continuous joint '{joint}' = {q[i]:.4f} taken as {turned:.4f} (the same angle)")
            q[i] = turned
        if not (robot.lower[i] - JOINT_LIMIT_TOLERANCE <= q[i] <= robot.upper[i] + JOINT_LIMIT_TOLERANCE):
            raise MoveItImportError(f"{path}: field '{where}': joint '{joint}' = {q[i]:.4f} is outside its limits "
                                    f"[{robot.lower[i]:.4f}, {robot.upper[i]:.4f}]")
    return q


def import_moveit(scene_path: str | Path, request_path: str | Path, robot: Robot, name: str | None = None,
                  padding_m: float = 0.0) -> MoveItProblem:
    """One MoveIt scene and request as a `MoveItProblem` (its scenario, or the reason it was refused)."""
    name = name or Path(scene_path).stem
    try:
        obstacles, base, notes = read_planning_scene(scene_path, robot)
        if base is not None and not np.allclose(base, robot.base_pose, atol=1e-12):
            robot = robot.with_base_pose(base)
        start, goal, group, request_notes, locked = read_request(request_path, robot)
        changed = {n: v for n, v in locked.items() if abs(v - robot.locked_joints[n]) > 1e-12}
        if changed:  # the obstacles do not depend on the locked joints
            robot = robot.with_locked_joints(changed)
            request_notes.append("locked joints set from the start state: "
                                 + ", ".join(f"{n} = {v:g}" for n, v in sorted(changed.items())))
    except HarvestBenchError as exc:
        return MoveItProblem(name, None, refused=str(exc))
    scenario = Scenario(name=name, path=None, robot=robot, scene=Scene(obstacles), start=start, goal=goal,
                        padding_m=padding_m, description=f"MoveIt import of {Path(scene_path).name} and "
                                                         f"{Path(request_path).name} (group '{group}')")
    return MoveItProblem(name, scenario, notes + request_notes)


def moveit_folder(folder: str | Path, robot: Robot, padding_m: float = 0.0,
                  count: int | None = None) -> list[MoveItProblem]:
    """Every sceneNNNN.yaml / requestNNNN.yaml pair of a MotionBenchMaker folder, in order (the first
    `count` numbers where given); a scene without its request (or the reverse) is refused by name."""
    folder = Path(folder)
    if not folder.is_dir():
        raise MoveItImportError(f"{folder}: not a folder of MoveIt scenes and requests")
    numbers = sorted({m.group(2) for p in folder.iterdir() if (m := re.fullmatch(r"(scene|request)(\d+)\.yaml", p.name))})
    if count is not None:
        numbers = numbers[:count]
    problems = []
    for number in numbers:
        scene, request = folder / f"scene{number}.yaml", folder / f"request{number}.yaml"
        if not (scene.is_file() and request.is_file()):
            missing = scene if not scene.is_file() else request
            problems.append(MoveItProblem(f"{folder.name}-{number}", None, refused=f"{missing}: missing"))
            continue
        problems.append(import_moveit(scene, request, robot, f"{folder.name}-{number}", padding_m))
    if not problems:
        raise MoveItImportError(f"{folder}: no sceneNNNN.yaml / requestNNNN.yaml files")
    return problems


# --------------------------------------------------------------------------- writing
def _pose_msg(T: np.ndarray) -> dict[str, Any]:
    x, y, z, w = matrix_quaternion(T[:3, :3])
    return {"position": {"x": float(T[0, 3]), "y": float(T[1, 3]), "z": float(T[2, 3])},
            "orientation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)}}


def _primitives(shape: Shape, T: np.ndarray) -> list[tuple[dict[str, Any], np.ndarray]]:
    if isinstance(shape, Box):
        return [({"type": 1, "dimensions": [float(v) for v in shape.size]}, T)]
    if isinstance(shape, Sphere):
        return [({"type": 2, "dimensions": [float(shape.radius)]}, T)]
    if isinstance(shape, Cylinder):
        return [({"type": 3, "dimensions": [float(shape.length), float(shape.radius)]}, T)]
    ends = []
    for side in (1.0, -1.0):
        E = T.copy()
        E[:3, 3] = T[:3, 3] + side * shape.length / 2 * T[:3, 2]
        ends.append(({"type": 2, "dimensions": [float(shape.radius)]}, E))
    return [({"type": 3, "dimensions": [float(shape.length), float(shape.radius)]}, T)] + ends


def export_moveit(scenario: Scenario) -> tuple[dict[str, Any], dict[str, Any]]:
    """(PlanningScene, MotionPlanRequest) mappings of a scenario (see the module docstring); a carried
    object is not exported (MoveIt would need its link): an `HarvestBenchError` says so."""
    if scenario.attached is not None:
        raise HarvestBenchError(f"scenario '{scenario.name}': its carried object '{scenario.attached.name}' cannot be "
                                "exported (export it without: `export-moveit --no-attached`)")
    robot = scenario.robot
    objects = []
    for o in scenario.scene:
        prims = _primitives(o.shape, o.pose)
        objects.append({"id": o.name, "header": {"frame_id": "world"}, "type": {"key": o.kind, "db": KIND_DB},
                        "pose": _pose_msg(np.eye(4)), "primitives": [p for p, _ in prims],
                        "primitive_poses": [_pose_msg(T) for _, T in prims], "operation": 0})
    base = robot.base_pose
    x, y, z, w = matrix_quaternion(base[:3, :3])
    scene = {"name": scenario.name, "robot_model_name": robot.name, "is_diff": False,
             "robot_state": {"multi_dof_joint_state": {
                 "header": {"frame_id": "world"}, "joint_names": [VIRTUAL_JOINT],
                 "transforms": [{"translation": {"x": float(base[0, 3]), "y": float(base[1, 3]), "z": float(base[2, 3])},
                                 "rotation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)}}]}},
             "world": {"collision_objects": objects}}
    request = {"group_name": robot.name, "num_planning_attempts": 1, "allowed_planning_time": 10.0,
               "start_state": {"joint_state": {"name": list(robot.joint_names) + sorted(robot.locked_joints),
                                               "position": [float(v) for v in scenario.start]
                                               + [float(robot.locked_joints[n]) for n in sorted(robot.locked_joints)]}},
               "goal_constraints": [{"joint_constraints": [
                   {"joint_name": n, "position": float(v), "tolerance_above": GOAL_TOLERANCE,
                    "tolerance_below": GOAL_TOLERANCE, "weight": 1.0}
                   for n, v in zip(robot.joint_names, scenario.goal)]}]}
    return scene, request


def write_moveit(scenario: Scenario, out_dir: str | Path, number: int = 1) -> tuple[Path, Path]:
    """Write `export_moveit(scenario)` as sceneNNNN.yaml and requestNNNN.yaml into `out_dir`."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    scene, request = export_moveit(scenario)
    paths = out / f"scene{number:04d}.yaml", out / f"request{number:04d}.yaml"
    for p, data in zip(paths, (scene, request)):
        p.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return paths


def scenario_mapping(scenario: Scenario, robot_ref: str) -> dict[str, Any]:
    """A scenario as the mapping that `load_scenario` reads (robot by `robot_ref`)."""
    def placed(T: np.ndarray) -> dict[str, Any]:
        return {"xyz": [float(v) for v in T[:3, 3]], "rpy": [float(v) for v in matrix_rpy(T[:3, :3])]}

    def shape_fields(shape: Shape) -> dict[str, Any]:
        if isinstance(shape, Box):
            return {"shape": "box", "size": [float(v) for v in shape.size]}
        if isinstance(shape, Sphere):
            return {"shape": "sphere", "radius": float(shape.radius)}
        kind = "cylinder" if isinstance(shape, Cylinder) else "capsule"
        return {"shape": kind, "radius": float(shape.radius), "length": float(shape.length)}

    data: dict[str, Any] = {"name": scenario.name, "description": scenario.description, "robot": robot_ref}
    if not np.allclose(scenario.robot.base_pose, np.eye(4), atol=0):
        data["base_pose"] = placed(scenario.robot.base_pose)
    if scenario.robot.locked_overrides:
        data["locked_joints"] = {n: float(v) for n, v in sorted(scenario.robot.locked_overrides.items())}
    data["start"] = [float(v) for v in scenario.start]
    data["goal"] = [float(v) for v in scenario.goal]
    data["padding_m"] = float(scenario.padding_m)
    data["resolution"] = {"angle_rad": scenario.resolution.angle_rad, "distance_m": scenario.resolution.distance_m}
    data["obstacles"] = [{"name": o.name, "kind": o.kind, **shape_fields(o.shape), **placed(o.pose)}
                         for o in scenario.scene]
    return data


def save_scenario(scenario: Scenario, path: str | Path, robot_ref: str) -> Path:
    """Write a scenario file that `load_scenario` reads back (the robot named by `robot_ref`)."""
    path = Path(path)
    path.write_text(yaml.safe_dump(scenario_mapping(scenario, robot_ref), sort_keys=False), encoding="utf-8")
    return path


def describe_problems(problems: list[MoveItProblem]) -> str:
    """A Markdown table of an import: each problem, imported or refused, and its notes."""
    lines = ["| problem | imported | obstacles | notes or reason |", "|---|---|---|---|"]
    for p in problems:
        text = p.refused if p.scenario is None else "; ".join(p.notes)
        lines.append(f"| {p.name} | {'yes' if p.scenario is not None else 'no'} | "
                     f"{len(p.scenario.scene) if p.scenario is not None else '-'} | {text.replace('|', '/')} |")
    return "\n".join(lines)
