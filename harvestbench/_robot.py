"""Robot models: a URDF (kinematics, limits, primitive collision geometry) plus a `config.yaml`.

Forward kinematics comes from pinocchio. Joint values are radians for revolute joints and metres
for prismatic ones; velocity limits are rad/s or m/s, acceleration limits rad/s^2 or m/s^2.
"""

from __future__ import annotations

import logging
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from ._fields import Fields, load_yaml_mapping, read_text, real_array, short
from ._errors import InputError, RobotModelError
from ._geometry import Box, Capsule, Cylinder, Mesh, Shape, Sphere, checked_pose
from ._limits import (MAX_ACCELERATION, MAX_DOF, MAX_GEOMETRIES, MAX_NAME_CHARS, MAX_PRISMATIC_LIMIT_M,
                      MAX_REVOLUTE_LIMIT_RAD, MAX_SIZE_M, MAX_VELOCITY, MIN_ACCELERATION, MIN_SIZE_M, MIN_VELOCITY,
                      require)
from ._resources import ERD_PREFIX, cmeel_share_dirs, erd_robot, erd_robots, resolve_package_url, robots_dir
from ._robot_spheres import (SphereModel, check_sphere_links, parse_urdf, read_sphere_model, urdf_link_poses,
                             urdf_numbers as _urdf_numbers)

log = logging.getLogger(__name__)

#: the URDF joint types that move: a continuous joint is planned as a revolute one over `CONTINUOUS_RANGE_RAD`
MOVING_JOINT_TYPES = ("revolute", "continuous", "prismatic")
#: the range a continuous joint is planned over [rad] (one turn: every orientation, without wrapping)
CONTINUOUS_RANGE_RAD = (-math.pi, math.pi)
#: A joint value this far [rad | m] outside its limit still counts as within it (rounding).
JOINT_LIMIT_TOLERANCE = 1e-9


@dataclass(frozen=True)
class LinkGeometry:
    """One primitive collision shape of a robot link.

    `name` is unique in the robot (pinocchio's geometry name, e.g. 'upper_arm' or 'panda_link1_0');
    `link` is the URDF link it belongs to.
    """

    name: str
    link: str
    shape: Shape


@dataclass(frozen=True)
class VisualGeometry:
    """One visual shape of a robot link (what a viewer draws; never checked): `rgba` its URDF colour
    (0..1 each; meshes whose colour lives in the mesh file come out light grey)."""

    name: str
    link: str
    shape: Shape
    rgba: tuple[float, float, float, float]


class Robot:
    """A serial robot: limits, forward kinematics and its collision geometry.

    Built by `load_robot`. Attributes (all arrays have shape (dof,) unless stated):

    - `name`, `dof`, `joint_names`, `joint_types` ('revolute' | 'prismatic')
    - `lower`, `upper`: position limits [rad | m]; `velocity` [rad/s | m/s]; `acceleration` [rad/s^2 | m/s^2]
    - `home`: the home configuration; `tcp_frame`: name of the tool-centre-point frame
    - `base_pose`: (4, 4) placement of the URDF root in the world
    - `geometries`: tuple of `LinkGeometry`; `self_collision_pairs`: (P, 2) int array of geometry
      indices checked against each other (adjacent links and `allowed_collisions` excluded)
    - `assumptions`: the config's notes on which values are assumed
    """

    def __init__(self, *, name: str, model: "pin.Model", geom_model: "pin.GeometryModel",
                 tcp_frame: str, home: np.ndarray, acceleration: np.ndarray,
                 allowed_links: set[frozenset[str]], base_pose: np.ndarray | None,
                 source: str, description: str = "", assumptions: dict[str, str] | None = None,
                 sphere_fit: tuple[float, int] | None = None, mimic_joints: dict[str, MimicJoint] | None = None):
        self.name = name
        self.description = description
        self.source = source
        #: values of the joints the config locks (fixed, not planned) and the caller's replacements
        self.locked_joints: dict[str, float] = {}
        self.locked_overrides: dict[str, float] = {}
        self.assumptions = dict(assumptions or {})
        #: the fast backend's spheres for mesh links: (bulge out of the mesh [m], most spheres per mesh);
        #: None: the defaults of `collision._spheres.fit_spheres`
        self.sphere_fit: tuple[float, int] | None = sphere_fit
        #: the fast backend's spheres per link (config `collision_spheres`); None: fitted to the meshes
        self.sphere_model: SphereModel | None = None
        self._model = model
        self._data = model.createData()
        self._geom_model = geom_model
        self.dof = int(model.nq)
        #: the moving joints that follow another (URDF <mimic>), by name: no coordinate of their own
        self.mimic_joints: dict[str, MimicJoint] = dict(mimic_joints or {})
        #: the URDF's continuous joints among `joint_names`, planned as revolute over `CONTINUOUS_RANGE_RAD`
        self.continuous_joints: tuple[str, ...] = ()
        self.joint_names = configuration_joint_names(model)
        self.joint_types = tuple(_joint_type(model, model.getJointId(n), source) for n in self.joint_names)
        self.lower = np.array(model.lowerPositionLimit, dtype=float)
        self.upper = np.array(model.upperPositionLimit, dtype=float)
        self.velocity = np.array(model.velocityLimit, dtype=float)
        self.acceleration = np.asarray(acceleration, dtype=float)
        self.home = np.asarray(home, dtype=float)
        self._lower_tol, self._upper_tol = self.lower - JOINT_LIMIT_TOLERANCE, self.upper + JOINT_LIMIT_TOLERANCE
        self.base_pose = np.eye(4) if base_pose is None else checked_pose(base_pose, f"robot {name}: base_pose").copy()
        self._base_is_identity = bool(np.array_equal(self.base_pose, np.eye(4)))
        if not model.existFrame(tcp_frame):
            raise RobotModelError(f"{source}: field 'tcp_frame': no frame named '{tcp_frame}' in the URDF")
        self.tcp_frame = tcp_frame
        self._tcp_id = model.getFrameId(tcp_frame)
        tcp = model.frames[self._tcp_id]
        self._tcp_joint = int(tcp.parentJoint)
        self._tcp_placement = np.array(tcp.placement.homogeneous)
        self._check_limits()

        self.geometries = tuple(
            LinkGeometry(g.name, model.frames[g.parentFrame].name, _shape_of(g, model.frames[g.parentFrame].name, source))
            for g in geom_model.geometryObjects)
        self._geom_joint = np.array([g.parentJoint for g in geom_model.geometryObjects], dtype=int)
        self._geom_placement = np.array([g.placement.homogeneous for g in geom_model.geometryObjects])
        #: pairs of links allowed to touch (the SRDF's disabled pairs and the config's allowed_collisions)
        self.allowed_link_pairs: frozenset[frozenset[str]] = frozenset(allowed_links)
        self.self_collision_pairs = self._self_collision_pairs()
        self.link_names = tuple(f.name for f in model.frames if f.type == pin.FrameType.BODY)
        #: where `visual_geometries` reads from: the URDF and the locked joint values (set by the loader)
        self._visual_source: tuple[Path, dict[str, float]] | None = None
        self._visuals: tuple[tuple[VisualGeometry, ...], np.ndarray, np.ndarray] | None = None

    # ----------------------------------------------------------------- set-up checks
    def _check_limits(self) -> None:
        for i, name in enumerate(self.joint_names):
            lo, hi, v = self.lower[i], self.upper[i], self.velocity[i]
            bound, unit = ((MAX_PRISMATIC_LIMIT_M, "m") if self.joint_types[i] == "prismatic"
                           else (MAX_REVOLUTE_LIMIT_RAD, "rad"))
            if not (np.isfinite(lo) and np.isfinite(hi) and -bound <= lo < hi <= bound):
                raise RobotModelError(f"{self.source}: joint '{name}': expected finite position limits "
                                      f"lower < upper within +-{bound:g} {unit}, got [{lo:g}, {hi:g}]")
            if not (np.isfinite(v) and MIN_VELOCITY <= v <= MAX_VELOCITY):
                raise RobotModelError(f"{self.source}: joint '{name}': expected a velocity limit in [{MIN_VELOCITY:g}, "
                                      f"{MAX_VELOCITY:g}], got {v:g}")
            if not (np.isfinite(self.acceleration[i]) and MIN_ACCELERATION <= self.acceleration[i] <= MAX_ACCELERATION):
                raise RobotModelError(f"{self.source}: joint '{name}': expected an acceleration limit in "
                                      f"[{MIN_ACCELERATION:g}, {MAX_ACCELERATION:g}], got {self.acceleration[i]:g}")
        if self.home.shape != (self.dof,):
            raise RobotModelError(f"{self.source}: field 'home': expected {self.dof} values, got {self.home.size}")
        if not self.within_limits(self.home):
            raise RobotModelError(f"{self.source}: field 'home': {self.home.tolist()} is outside the joint limits")

    def _self_collision_pairs(self) -> np.ndarray:
        pairs = [(i, j) for i in range(len(self.geometries)) for j in range(i + 1, len(self.geometries))
                 if self.pair_is_checked(int(self._geom_joint[i]), self.geometries[i].link,
                                         int(self._geom_joint[j]), self.geometries[j].link)]
        return np.array(pairs, dtype=int).reshape(-1, 2)

    def pair_is_checked(self, joint_a: int, link_a: str, joint_b: int, link_b: str) -> bool:
        """Whether shapes of link_a (on pinocchio joint joint_a) and link_b are checked against each other:
        not on the same body or adjacent bodies, and not an `allowed_link_pairs` pair."""
        parents = self._model.parents
        if joint_a == joint_b or parents[joint_a] == joint_b or parents[joint_b] == joint_a:
            return False  # same body or adjacent bodies
        return frozenset((link_a, link_b)) not in self.allowed_link_pairs

    # ----------------------------------------------------------------- kinematics
    def within_limits(self, q: np.ndarray, tol: float = JOINT_LIMIT_TOLERANCE) -> bool:
        """True when every joint of `q` (dof,) lies inside its position limits (with `tol`)."""
        q = q if isinstance(q, np.ndarray) and q.dtype == np.float64 else real_array(q, "configuration", InputError)
        if tol == JOINT_LIMIT_TOLERANCE:
            return bool((q >= self._lower_tol).all() and (q <= self._upper_tol).all())
        return bool((q >= self.lower - tol).all() and (q <= self.upper + tol).all())

    def _fk(self, q: np.ndarray) -> None:
        q = real_array(q, f"robot '{self.name}': configuration", InputError)
        if q.shape != (self.dof,):
            raise InputError(f"robot '{self.name}': expected a configuration of shape ({self.dof},), got {q.shape}")
        pin.forwardKinematics(self._model, self._data, q)

    def joint_poses(self, q: np.ndarray) -> np.ndarray:
        """World poses (njoints, 4, 4) of the pinocchio joint frames (index 0: the URDF root)."""
        self._fk(q)
        poses = np.array([M.homogeneous for M in self._data.oMi.tolist()])
        return poses if self._base_is_identity else self.base_pose @ poses

    def geometry_poses(self, q: np.ndarray) -> np.ndarray:
        """World poses (G, 4, 4) of every collision geometry at configuration `q` (dof,)."""
        return self.joint_poses(q)[self._geom_joint] @ self._geom_placement

    def collision_poses(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World poses of every collision geometry (G, 4, 4) and of the tool-centre point (4, 4), one FK pass."""
        joints = self.joint_poses(q)
        return joints[self._geom_joint] @ self._geom_placement, joints[self._tcp_joint] @ self._tcp_placement

    def frame_pose(self, q: np.ndarray, frame: str) -> np.ndarray:
        """World pose (4, 4) of a named URDF frame (link or joint) at `q`."""
        if not self._model.existFrame(frame):
            raise InputError(f"robot '{self.name}': no frame named '{frame}'")
        self._fk(q)
        fid = self._model.getFrameId(frame)
        return self.base_pose @ pin.updateFramePlacement(self._model, self._data, fid).homogeneous

    def tcp_pose(self, q: np.ndarray) -> np.ndarray:
        """World pose (4, 4) of the tool-centre point at `q`."""
        self._fk(q)
        return self.base_pose @ pin.updateFramePlacement(self._model, self._data, self._tcp_id).homogeneous

    def tcp_jacobian(self, q: np.ndarray) -> np.ndarray:
        """Jacobian (6, dof) of the tool-centre point in its own frame (rows: linear, then angular velocity)."""
        q = real_array(q, f"robot '{self.name}': configuration", InputError)
        self._fk(q)
        return pin.computeFrameJacobian(self._model, self._data, q, self._tcp_id, pin.LOCAL)

    def visual_geometries(self) -> tuple[VisualGeometry, ...]:
        """The URDF's visual shapes (empty where it has none or they cannot be read), loaded on first
        use: meshes can take a second or more. Posed by `visual_poses`."""
        if self._visuals is None:
            where = self._visual_source
            key = None if where is None else (str(where[0]), tuple(sorted(where[1].items())))
            if key not in _VISUALS:  # the same robot at other base poses (a row's stops) shares them
                _VISUALS[key] = _load_visuals(where, self._model, self.source)
            self._visuals = _VISUALS[key]
        return self._visuals[0]

    def visual_poses(self, q: np.ndarray) -> np.ndarray:
        """World poses (V, 4, 4) of the `visual_geometries` at configuration `q` (dof,)."""
        visuals = self.visual_geometries()
        _, joints, placements = self._visuals
        return self.joint_poses(q)[joints] @ placements if len(visuals) else np.zeros((0, 4, 4))

    def link_poses(self, q: np.ndarray) -> dict[str, np.ndarray]:
        """World pose (4, 4) of every URDF link at `q`, by link name."""
        self._fk(q)
        pin.updateFramePlacements(self._model, self._data)
        return {f.name: self.base_pose @ self._data.oMf[i].homogeneous
                for i, f in enumerate(self._model.frames) if f.type == pin.FrameType.BODY}

    @property
    def tool_links(self) -> tuple[str, ...]:
        """Links rigidly attached to the tool-centre point (the gripper), sorted."""
        return tuple(sorted({g.link for g, j in zip(self.geometries, self._geom_joint) if j == self._tcp_joint}))

    def link_frame(self, link: str) -> tuple[int, np.ndarray]:
        """(pinocchio joint index, (4, 4) placement in that joint's frame) of a URDF link."""
        fid = self._model.getFrameId(link, pin.FrameType.BODY)
        if fid >= len(self._model.frames):
            raise InputError(f"robot '{self.name}': no link named '{link}'")
        frame = self._model.frames[fid]
        return int(frame.parentJoint), np.array(frame.placement.homogeneous)

    def kinematic_tree(self) -> dict[str, np.ndarray]:
        """The chain as plain arrays (for compiled kinematics).

        parents (J,), placements (J, 4, 4) of each joint in its parent, kinds (J,) 0 root / 1 revolute /
        2 prismatic, axes (J, 3) unit axes, qidx (J,) configuration index, q_scale and q_offset (J,): joint
        j moves by q_offset[j] + q_scale[j] * q[qidx[j]] (1 and 0 but for mimic joints); geom_joint (G,), geom_placement
        (G, 4, 4); tcp_joint, tcp_placement (4, 4). Index 0 is the URDF root.
        """
        m = self._model
        n = m.njoints
        kinds, axes, qidx = np.zeros(n, dtype=np.int64), np.zeros((n, 3)), np.zeros(n, dtype=np.int64)
        q_scale, q_offset = np.ones(n), np.zeros(n)
        for j in range(1, n):
            joint = m.joints[j]
            qidx[j] = joint.idx_q
            mimic = self.mimic_joints.get(m.names[j])
            if mimic is not None:  # it moves by offset + multiplier x the followed joint's value
                kinds[j] = 2 if mimic.kind == "prismatic" else 1
                axes[j] = mimic.axis
                q_scale[j], q_offset[j] = mimic.multiplier, mimic.offset
                continue
            kinds[j] = 2 if _joint_type(m, j, self.source) == "prismatic" else 1
            short = joint.shortname()
            if short[-1] in "XYZ" and "Unaligned" not in short:
                axes[j]["XYZ".index(short[-1])] = 1.0
            else:
                axes[j] = np.asarray(joint.extract().axis if hasattr(joint, "extract") else joint.axis, dtype=float)
        return {
            "parents": np.array([int(p) for p in m.parents], dtype=np.int64),
            "placements": np.array([M.homogeneous for M in m.jointPlacements.tolist()]),
            "kinds": kinds, "axes": axes, "qidx": qidx, "q_scale": q_scale, "q_offset": q_offset,
            "geom_joint": self._geom_joint.astype(np.int64), "geom_placement": self._geom_placement.copy(),
            "tcp_joint": self._tcp_joint, "tcp_placement": self._tcp_placement.copy(),
        }

    def joint_values(self, q: np.ndarray) -> dict[str, float]:
        """Every moving joint's value at configuration `q` (dof,) by name, the mimic joints' included."""
        values = dict(zip(self.joint_names, (float(v) for v in q)))
        for m in self.mimic_joints.values():
            values[m.name] = m.offset + m.multiplier * values[m.follows]
        return values

    def random_configurations(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """`n` configurations (n, dof) drawn uniformly inside the joint limits from `rng`."""
        return rng.uniform(self.lower, self.upper, size=(n, self.dof))

    def with_base_pose(self, base_pose: np.ndarray) -> "Robot":
        """The same robot with its URDF root placed at `base_pose` (4, 4) in the world."""
        return load_robot(self.source, base_pose=base_pose, locked_joints=self.locked_overrides)

    def with_locked_joints(self, values: dict[str, float]) -> "Robot":
        """The same robot with other values for joints its config locks (e.g. the finger opening)."""
        return load_robot(self.source, base_pose=self.base_pose, locked_joints={**self.locked_overrides, **values})

    def __reduce__(self):  # worker processes rebuild the model from its files
        return (load_robot, (self.source, self.base_pose, self.locked_overrides))

    def __repr__(self) -> str:
        return f"Robot('{self.name}', dof={self.dof}, geometries={len(self.geometries)})"


#: visual shapes read so far, by (URDF, locked joint values)
_VISUALS: dict = {}


def _load_visuals(where: tuple[Path, dict[str, float]] | None, model: "pin.Model", source: str):
    """(visual geometries, their parent joints (V,), their placements (V, 4, 4)) of the URDF, reduced
    like the collision model where joints are locked; nothing where the URDF has no visual shape or
    they cannot be read (a warning names the reason)."""
    empty = ((), np.zeros(0, dtype=int), np.zeros((0, 4, 4)))
    if where is None:
        return empty
    urdf, locked = where
    try:
        full, xml = build_model(urdf, bool(mimic_joints(urdf, locked)))
        visual = build_geometry(full, urdf, xml, pin.GeometryType.VISUAL)
        if locked:
            _, visual = lock_joints(full, visual, locked)
        shapes = []
        for g in visual.geometryObjects:
            link = model.frames[g.parentFrame].name
            rgba = tuple(float(c) for c in g.meshColor) if g.overrideMaterial else (0.9, 0.9, 0.9, 1.0)
            shapes.append(VisualGeometry(g.name, link, _shape_of(g, link, source), rgba))  # type: ignore[arg-type]
    except Exception as exc:  # a viewer draws the collision geometry instead
        log.warning("%s: the visual shapes of %s cannot be read (%s); only the collision geometry is shown",
                    source, urdf.name, exc)
        return empty
    return (tuple(shapes), np.array([g.parentJoint for g in visual.geometryObjects], dtype=int),
            np.array([g.placement.homogeneous for g in visual.geometryObjects]).reshape(-1, 4, 4))


def lock_joints(model: "pin.Model", geometry: "pin.GeometryModel",
                locked: dict[str, float]) -> tuple["pin.Model", "pin.GeometryModel"]:
    """The model and geometry with the `locked` joints fixed at their values (each a joint of the
    model). A locked mimic joint (in a model built with mimic joints) has no coordinate: its joint's
    value, locked too (`mimic_locks`), places it."""
    q_ref = pin.neutral(model)
    ids = []
    for joint, value in locked.items():
        jid = model.getJointId(joint)
        if model.nqs[jid] == 1:
            q_ref[model.idx_qs[jid]] = value
        ids.append(jid)
    return pin.buildReducedModel(model, geometry, ids, q_ref)


def configuration_joint_names(model: "pin.Model") -> tuple[str, ...]:
    """The names of the joints with a coordinate of their own (mimic joints have none), in the order of
    the configuration."""
    own = [j for j in range(1, model.njoints) if model.joints[j].nq > 0]
    return tuple(model.names[j] for j in sorted(own, key=lambda j: model.joints[j].idx_q))


def _joint_type(model: "pin.Model", j: int, source: str) -> str:
    joint = model.joints[j]
    kind = joint.shortname()
    name = model.names[j]
    if joint.nq != 1 or joint.nv != 1:
        raise RobotModelError(f"{source}: joint '{name}' ({kind}) is not supported: only revolute and "
                              "prismatic joints with limits (one coordinate each); give continuous joints limits")
    if "Prismatic" in kind or kind.startswith("JointModelP"):
        return "prismatic"
    if "Revolute" in kind or kind.startswith("JointModelR"):
        return "revolute"
    raise RobotModelError(f"{source}: joint '{name}' ({kind}) is not supported: only revolute and prismatic")


def _shape_of(geometry_object: Any, link: str, source: str) -> Shape:
    g = geometry_object.geometry
    kind = type(g).__name__
    try:
        if kind == "Box":
            return Box(tuple(float(2 * h) for h in g.halfSide))
        if kind == "Sphere":
            return Sphere(float(g.radius))
        if kind == "Cylinder":
            return Cylinder(float(g.radius), float(2 * g.halfLength))
        if kind == "Capsule":
            return Capsule(float(g.radius), float(2 * g.halfLength))
        if kind.startswith("BVHModel"):  # a mesh, loaded (and scaled) by pinocchio's mesh loader
            triangles = [[int(t[k]) for k in range(3)] for t in (g.tri_indices(i) for i in range(g.num_tris))]
            return Mesh(np.array(g.vertices()), np.array(triangles), str(geometry_object.meshPath))
    except InputError as exc:
        raise RobotModelError(f"{source}: collision geometry '{geometry_object.name}' of link '{link}': {exc}") from None
    raise RobotModelError(f"{source}: collision geometry '{geometry_object.name}' is a {kind}; only box, "
                          "cylinder, capsule and sphere primitives and triangle meshes are supported")


#: URDF geometry attributes that hold lengths [m] and how many numbers each holds
_URDF_LENGTHS = {"box": (("size", 3),), "cylinder": (("radius", 1), ("length", 1)), "sphere": (("radius", 1),),
                 "capsule": (("radius", 1), ("length", 1))}


def continuous_joints(urdf: Path) -> tuple[str, ...]:
    """The names of the URDF's continuous joints, in file order."""
    return tuple(j.get("name", "") for j in parse_urdf(urdf).findall("joint") if j.get("type") == "continuous")


def model_xml(urdf: Path) -> str | None:
    """The URDF as the model builder reads it where it has continuous joints, else None (the file as it
    is): each continuous joint a revolute one over `CONTINUOUS_RANGE_RAD` (pinocchio would give it two
    coordinates, cos and sin), its velocity and effort limits kept; relative mesh file names made
    absolute (the text is read without its folder)."""
    root = parse_urdf(urdf)
    joints = [j for j in root.findall("joint") if j.get("type") == "continuous"]
    if not joints:
        return None
    for joint in joints:
        joint.set("type", "revolute")
        limit = joint.find("limit")
        if limit is None:
            limit = ET.SubElement(joint, "limit", {"effort": "0", "velocity": "0"})
        limit.set("lower", repr(CONTINUOUS_RANGE_RAD[0]))
        limit.set("upper", repr(CONTINUOUS_RANGE_RAD[1]))
    for mesh in root.iter("mesh"):
        name = mesh.get("filename", "")
        if name and "://" not in name and not Path(name).is_absolute():
            mesh.set("filename", str((urdf.parent / name).resolve()))
    return ET.tostring(root, encoding="unicode")


def build_model(urdf: Path, mimic: bool) -> tuple["pin.Model", str | None]:
    """pinocchio's model of `urdf` (mimic joints as pinocchio's where `mimic`) and the text it was read
    from (`model_xml`; None: the file itself)."""
    xml = model_xml(urdf)
    if xml is None:
        return pin.buildModelFromUrdf(str(urdf), mimic=mimic), None
    return pin.buildModelFromXML(xml, mimic=mimic), xml


def build_geometry(model: "pin.Model", urdf: Path, xml: str | None,
                   kind: "pin.GeometryType") -> "pin.GeometryModel":
    """The collision or visual geometry of `urdf` on `model` (read from `xml` where `build_model` gave one)."""
    if xml is None:
        return pin.buildGeomFromUrdf(model, str(urdf), kind, package_dirs=package_dirs(urdf))
    return pin.buildGeomFromUrdfString(model, xml, kind, package_dirs=package_dirs(urdf))


def check_urdf(urdf: Path, locked: set[str] = frozenset()) -> int:
    """Refuse what the model builder would misread, crash on or drop silently, naming the element;
    returns the number of primitive collision shapes the file declares.

    The file must be UTF-8 XML of at most `MAX_FILE_BYTES`; joints must be revolute, continuous,
    prismatic or fixed (floating and planar joints have no single bounded coordinate; a continuous
    joint is read as a revolute one over `CONTINUOUS_RANGE_RAD`, `model_xml`), a moving joint that
    mimics another follows it (`mimic_joints`; locked with it where that is locked, `mimic_locks`; a
    fixed joint's <mimic>, as in MotionBenchMaker's Panda, is ignored), each
    movable joint needs a unit axis, at least one must move; primitive collision shapes need all their
    numbers, sizes in [MIN_SIZE_M, MAX_SIZE_M], finite origins; at most `MAX_GEOMETRIES` shapes.
    `locked` : the names of the joints the robot's config locks.
    """
    root = parse_urdf(urdf)
    movable = 0
    for joint in root.findall("joint"):  # the robot's own joints (not those of <transmission> elements)
        name, kind = short(joint.get("name", "?"), MAX_NAME_CHARS), joint.get("type", "?")
        where = f"{urdf}: joint '{name}'"
        if kind in ("floating", "planar"):
            raise RobotModelError(f"{where} is {kind}: not supported (only revolute, continuous, prismatic and fixed "
                                  "joints: a floating or planar joint has no single bounded coordinate)")
        if kind not in MOVING_JOINT_TYPES + ("fixed",):
            raise RobotModelError(f"{where} has type '{short(kind, 40)}'; expected revolute, continuous, prismatic "
                                  "or fixed")
        mimic = joint.find("mimic")
        if mimic is not None and kind != "fixed":
            _check_mimic(root, joint, where, locked)
        origin = joint.find("origin")
        if origin is not None:
            for attribute in ("xyz", "rpy"):
                _urdf_numbers(f"{where}: <origin {attribute}>", origin.get(attribute, "0 0 0"), 3)
        if kind != "fixed":
            axis_element = joint.find("axis")
            axis = _urdf_numbers(f"{where}: <axis xyz>", axis_element.get("xyz", "1 0 0") if axis_element is not None
                                 else "1 0 0", 3)
            length = float(np.linalg.norm(axis)) if np.max(np.abs(axis)) <= 2.0 else np.inf
            if abs(length - 1.0) > 1e-3:
                raise RobotModelError(f"{where}: <axis xyz> must be a unit vector, got {short(axis.tolist())} "
                                      f"(length {length:g})")
            movable += joint.get("name") not in locked
    if movable == 0:
        raise RobotModelError(f"{urdf}: the robot has no movable joint (revolute or prismatic)")
    if movable > MAX_DOF:
        raise RobotModelError(f"{urdf}: {movable} movable joints; at most {MAX_DOF} are supported")
    shapes = 0
    for link in root.findall("link"):
        link_name = short(link.get("name", "?"), MAX_NAME_CHARS)
        for collision in link.findall("collision"):
            where = f"{urdf}: collision geometry of link '{link_name}'"
            origin = collision.find("origin")
            if origin is not None:
                for attribute in ("xyz", "rpy"):
                    _urdf_numbers(f"{where}: <origin {attribute}>", origin.get(attribute, "0 0 0"), 3)
            geometry = collision.find("geometry")
            shape = None if geometry is None or len(geometry) != 1 else geometry[0]
            if shape is None:
                raise RobotModelError(f"{where}: expected one shape in <geometry>")
            if shape.tag == "mesh":
                _check_mesh_element(shape, urdf, where)
            for attribute, count in _URDF_LENGTHS.get(shape.tag, ()):
                values = _urdf_numbers(f"{where}: <{shape.tag} {attribute}>", shape.get(attribute, ""), count)
                for v in values:
                    if not MIN_SIZE_M <= v <= MAX_SIZE_M:
                        raise RobotModelError(f"{where}: <{shape.tag} {attribute}> must be at least {MIN_SIZE_M:g} m "
                                              f"and at most {MAX_SIZE_M:g} m, got {v:g}")
            shapes += 1
    if shapes > MAX_GEOMETRIES:
        raise RobotModelError(f"{urdf}: {shapes} collision shapes; at most {MAX_GEOMETRIES} are supported")
    return shapes


def mesh_file(filename: str, urdf: Path) -> Path | None:
    """The file of a URDF `<mesh filename>`: a `package://` URL of an installed cmeel package, a
    `file://` URL, an absolute path or one relative to the URDF's folder; None when none exists."""
    if filename.startswith("package://"):
        return resolve_package_url(filename)
    path = Path(filename[len("file://"):] if filename.startswith("file://") else filename)
    path = path if path.is_absolute() else urdf.parent / path
    return path if path.is_file() else None


def _check_mesh_element(shape: Any, urdf: Path, where: str) -> None:
    """A `<mesh>` needs a file that exists and a positive `scale` (three numbers) if it has one."""
    filename = shape.get("filename", "")
    if not filename or mesh_file(filename, urdf) is None:
        raise RobotModelError(f"{where}: <mesh filename> {short(filename, 200)!r} is not a file (package:// URLs "
                              "resolve inside installed packages, other paths relative to the URDF)")
    if shape.get("scale") is not None:
        scale = _urdf_numbers(f"{where}: <mesh scale>", shape.get("scale"), 3)
        if np.any(scale <= 0) or np.any(scale > 1e3):
            raise RobotModelError(f"{where}: <mesh scale> must be three positive numbers of at most 1000, got "
                                  f"{scale.tolist()}")


def package_dirs(urdf: Path) -> list[str]:
    """Folders in which pinocchio looks up a URDF's `package://` mesh URLs: the `share` folders of
    the installed cmeel packages, and the URDF's own folder and its parents."""
    roots = [str(p) for p in cmeel_share_dirs()]
    return roots + [str(p) for p in [urdf.parent, *urdf.parent.parents][:4]]


# --------------------------------------------------------------------------- loading
def _resolve_file(value: str, folder: Path, config: Path, field: str) -> Path:
    if value.startswith("package://"):
        path = resolve_package_url(value)
        if path is None:
            raise RobotModelError(f"{config}: field '{field}': '{value}' is not in any installed package "
                                  "(is example-robot-data installed?)")
        return path
    path = (folder / value).resolve()
    if not path.is_file():
        raise RobotModelError(f"{config}: field '{field}': file '{path}' does not exist")
    return path


def _srdf_disabled_pairs(path: Path) -> set[frozenset[str]]:
    try:
        root = ET.fromstring(read_text(path, RobotModelError, "SRDF"))
    except ET.ParseError as exc:
        raise RobotModelError(f"{path}: not valid SRDF XML ({exc})") from None
    return {frozenset((e.get("link1"), e.get("link2"))) for e in root.iter("disable_collisions")}


def _per_joint(fields: Fields, key: str, joint_names: tuple[str, ...], default: np.ndarray | None) -> np.ndarray:
    """A per-joint table (mapping joint -> value, every joint named) or the default."""
    if not fields.has(key):
        if default is None:
            fields.fail(fields.path(key), "missing (required)")
        return default
    table = fields.mapping(key)
    values = np.array([table.number(name, positive=True, high=MAX_ACCELERATION) for name in joint_names])
    table.finish()
    return values


def _is_file(path: Path) -> bool:
    try:
        return path.is_file()
    except OSError:
        return False


def _is_dir(path: Path) -> bool:
    try:
        return path.is_dir()
    except OSError:  # e.g. a name longer than the file system allows
        return False


def _locate_config(name_or_path: str | Path) -> tuple[Path | None, Path | None]:
    """(config.yaml, urdf) for a robot name, a folder, a config file, a bare URDF file or a
    `package://` URL of one."""
    if len(str(name_or_path)) > 4096:
        raise RobotModelError(f"robot {short(str(name_or_path))!r}: the path is longer than 4096 characters")
    if isinstance(name_or_path, str) and name_or_path.startswith("package://"):
        found = resolve_package_url(name_or_path)  # (a Path would fold its '//' into '/')
        if found is None:
            shares = ", ".join(map(str, cmeel_share_dirs())) or "no share folder"
            raise RobotModelError(f"{short(name_or_path, 300)}: not a file of any installed package (the installed "
                                  f"packages' files are under {shares})")
        name_or_path = found
    path = Path(name_or_path)
    if path.suffix.lower() == ".urdf":
        if not _is_file(path):
            raise RobotModelError(f"{short(str(path), 300)}: URDF file does not exist")
        return None, path
    if path.suffix.lower() in (".yaml", ".yml"):
        if not _is_file(path):
            raise RobotModelError(f"{short(str(path), 300)}: robot config file does not exist")
        return path, None
    explicit = isinstance(name_or_path, Path) or "/" in str(name_or_path) or str(name_or_path).startswith(".")
    shipped = robots_dir() / str(name_or_path)
    folder = path if explicit or not _is_dir(shipped) else shipped  # a bare name is a shipped robot first
    if not _is_dir(folder):
        known = sorted(p.name for p in robots_dir().iterdir() if (p / "config.yaml").is_file()) \
            if robots_dir().is_dir() else []
        raise RobotModelError(f"unknown robot '{short(str(name_or_path), 300)}': not a folder, URDF or config file, and not one of "
                              f"the shipped robots ({', '.join(known) or 'none found in ' + str(robots_dir())})")
    if (folder / "config.yaml").is_file():
        return folder / "config.yaml", None
    urdfs = sorted(folder.glob("*.urdf"))
    if len(urdfs) != 1:
        raise RobotModelError(f"{folder}: expected a config.yaml or exactly one URDF file, found {len(urdfs)} URDFs")
    return None, urdfs[0]


def load_robot(name_or_path: str | Path, base_pose: np.ndarray | None = None,
               locked_joints: dict[str, float] | None = None) -> Robot:
    """Load a robot by shipped name ('rv_e2_slide', 'rv_e2', 'planar_2r', 'panda'), folder, config or URDF.

    A folder holds a URDF and an optional `config.yaml` (fields: name, description, urdf, srdf,
    tcp_frame, home, acceleration, locked_joints, allowed_collisions, assumptions). Without a
    config the tool-centre point is the last link, home is the middle of the limits and each joint's
    acceleration limit is twice its velocity limit per second (an assumption recorded in
    `robot.assumptions`).

    Parameters
    ----------
    name_or_path : shipped robot name or a path.
    base_pose : (4, 4) placement of the URDF root in the world; identity when None.
    locked_joints : values [rad / m] for joints the config locks (e.g. the Panda's finger opening),
        replacing the config's; a joint the config does not lock is an error.
    """
    robot = _load_robot(name_or_path, base_pose, dict(locked_joints or {}))
    robot.locked_overrides = dict(locked_joints or {})
    return robot


def _erd_robot(name: str, base_pose: np.ndarray | None, overrides: dict[str, float]) -> Robot:
    """example-robot-data's robot `name` (after `erd:`): its URDF, with its SRDF's disabled collision
    pairs where it has one; the TCP, home and accelerations as for a bare URDF."""
    found = erd_robot(name)
    if found is None:
        known = sorted(n for n in erd_robots() if "/" not in n)
        raise RobotModelError(f"robot '{ERD_PREFIX}{short(name, 100)}': example-robot-data has no robot of that name "
                              f"({'its robots: ' + ', '.join(known) if known else 'is example-robot-data installed?'})")
    if overrides:
        raise RobotModelError(f"robot '{ERD_PREFIX}{name}': locked_joints {sorted(overrides)}: a robot without a "
                              "config locks no joint (write a config.yaml that names the URDF, see the README)")
    urdf, srdf = found
    allowed = _srdf_disabled_pairs(srdf) if srdf is not None else set()
    robot = _build(urdf, None, {}, allowed, name=urdf.stem, base_pose=base_pose, source=str(urdf))
    robot.assumptions.setdefault("source", f"example-robot-data's {urdf.name}" + (
        f" with {srdf.name}'s disabled collision pairs" if srdf is not None else " (no SRDF)"))
    return robot


def _load_robot(name_or_path: str | Path, base_pose: np.ndarray | None, overrides: dict[str, float]) -> Robot:
    if isinstance(name_or_path, str) and name_or_path.startswith(ERD_PREFIX):
        return _erd_robot(name_or_path[len(ERD_PREFIX):], base_pose, overrides)
    config_path, urdf_path = _locate_config(name_or_path)
    if config_path is None:
        if overrides:
            raise RobotModelError(f"{urdf_path}: locked_joints {sorted(overrides)}: a URDF without a config locks "
                                  "no joint")
        return _build(urdf_path, None, {}, set(), name=urdf_path.stem, base_pose=base_pose, source=str(urdf_path))
    f = Fields(load_yaml_mapping(config_path, RobotModelError), config_path, "", RobotModelError)
    folder = config_path.parent
    name = f.string("name", default=folder.name, max_chars=MAX_NAME_CHARS)
    urdf = _resolve_file(f.string("urdf"), folder, config_path, "urdf")
    allowed: set[frozenset[str]] = set()
    if f.has("srdf"):
        allowed |= _srdf_disabled_pairs(_resolve_file(f.string("srdf"), folder, config_path, "srdf"))
    for i, pair in enumerate(f.items("allowed_collisions", default=[], max_items=10_000)):
        if not (isinstance(pair, list) and len(pair) == 2 and all(isinstance(p, str) for p in pair)):
            f.fail(f"allowed_collisions[{i}]", f"expected a pair of link names, got {short(pair)}")
        allowed.add(frozenset(pair))
    locked: dict[str, float] = {}
    if f.has("locked_joints"):
        lf = f.mapping("locked_joints")
        for key in lf.keys():
            locked[key] = lf.number(key, low=-MAX_PRISMATIC_LIMIT_M, high=MAX_PRISMATIC_LIMIT_M)
        lf.finish()
    for joint, value in overrides.items():
        if joint not in locked:
            raise RobotModelError(f"{config_path}: locked_joints: '{short(joint, 80)}' is not a joint this robot locks "
                                  f"(it locks {', '.join(sorted(locked)) or 'none'})")
        locked[joint] = float(require(f"{config_path}: locked_joints.{joint}", value, error=RobotModelError))
    locked = mimic_locks(urdf, locked)
    robot = _build(urdf, f, locked, allowed, name=name, base_pose=base_pose, source=str(config_path))
    robot.locked_joints = dict(locked)
    return robot


def _build(urdf: Path, config: Fields | None, locked: dict[str, float], allowed: set[frozenset[str]], *,
           name: str, base_pose: np.ndarray | None, source: str) -> Robot:
    """Build the model from `urdf`, then read the config fields that need it (and reject the rest)."""
    declared = check_urdf(urdf, set(locked))
    mimics = mimic_joints(urdf, locked)
    try:
        model, xml = build_model(urdf, bool(mimics))
        geom_model = build_geometry(model, urdf, xml, pin.GeometryType.COLLISION)
    except Exception as exc:  # pinocchio raises plain RuntimeError/ValueError with its own text
        raise RobotModelError(f"{urdf}: cannot build the model ({exc})") from None
    if geom_model.ngeoms != declared:  # the builder skips what it cannot parse, with only a print
        raise RobotModelError(f"{urdf}: {declared} collision elements declared but {geom_model.ngeoms} could be "
                              "read; check each <collision> element's shape and origin")
    for joint, value in locked.items():
        if model.existJointName(joint) and model.nqs[model.getJointId(joint)] == 1:  # (a mimic joint: its joint's)
            jid = model.getJointId(joint)
            lo, hi = model.lowerPositionLimit[model.idx_qs[jid]], model.upperPositionLimit[model.idx_qs[jid]]
            if not lo - JOINT_LIMIT_TOLERANCE <= value <= hi + JOINT_LIMIT_TOLERANCE:
                raise RobotModelError(f"{source}: field 'locked_joints.{joint}': {value:g} is outside the joint's "
                                      f"limits [{lo:g}, {hi:g}]")
    if locked:
        for joint in locked:
            if not model.existJointName(joint):
                raise RobotModelError(f"{source}: field 'locked_joints.{joint}': no joint of that name in {urdf.name}")
        model, geom_model = lock_joints(model, geom_model, locked)
    if model.nq == 0:
        raise RobotModelError(f"{source}: the robot has no movable joint left (every joint is fixed or locked)")
    ignored = _follow_mimic_limits(model, mimics)
    joint_names = configuration_joint_names(model)
    f = config if config is not None else Fields({}, source, "", RobotModelError)
    description = f.string("description", default="")
    tcp_frame = f.string("tcp_frame", default=model.frames[len(model.frames) - 1].name, max_chars=MAX_NAME_CHARS)
    assumptions = f.texts("assumptions")
    if ignored:
        assumptions.setdefault("mimic limits", "the position limits of these mimic joints are not enforced: "
                               + "; ".join(ignored))
    turning = [n for n in continuous_joints(urdf) if n in joint_names]
    if turning:
        low, high = CONTINUOUS_RANGE_RAD
        assumptions.setdefault("continuous joints", f"{', '.join(turning)}: planned as revolute joints over "
                               f"[{low:.4f}, {high:.4f}] rad (one turn, no wrapping)")
    fast = []
    for n in joint_names:  # a URDF's placeholder (Baxter's head: 10,000 rad/s): no joint moves so fast
        v = model.idx_vs[model.getJointId(n)]
        if model.velocityLimit[v] > MAX_VELOCITY:
            fast.append((n, float(model.velocityLimit[v])))
            model.velocityLimit[v] = MAX_VELOCITY
    if fast:
        assumptions.setdefault("velocity", "URDF velocity limits above {:g} taken as {:g}: {}".format(
            MAX_VELOCITY, MAX_VELOCITY, ", ".join(f"{n} ({v:g})" for n, v in fast)))
    if f.has("acceleration"):
        acceleration = _per_joint(f, "acceleration", joint_names, None)
    else:
        acceleration = 2.0 * np.array(model.velocityLimit, dtype=float)
        assumptions.setdefault("acceleration", "not given: twice the velocity limit per second")
    if f.has("home"):
        home_q = f.vector("home", length=model.nq)
    else:
        home_q = (np.array(model.lowerPositionLimit) + np.array(model.upperPositionLimit)) / 2.0
    spheres_file = None
    if f.has("collision_spheres"):  # the fast backend's sphere model (spherized URDF or cuRobo YAML)
        spheres_file = _resolve_file(f.string("collision_spheres", max_chars=4096), Path(source).parent, Path(source),
                                     "collision_spheres")
    sphere_fit = None
    if f.has("sphere_fit"):  # the fast backend's spheres for mesh links (collision/_spheres.py)
        sf = f.mapping("sphere_fit")
        sphere_fit = (sf.number("excess_m", low=1e-4, high=0.1, unit="m"), sf.integer("max_per_mesh", low=1, high=10_000))
        sf.finish()
    f.finish()
    robot = Robot(name=name, model=model, geom_model=geom_model, tcp_frame=tcp_frame, home=home_q,
                  acceleration=acceleration, allowed_links=allowed, base_pose=base_pose,
                  source=source, description=description, assumptions=assumptions, sphere_fit=sphere_fit,
                  mimic_joints=mimics)
    robot._visual_source = (urdf, dict(locked))
    robot.continuous_joints = tuple(turning)
    if spheres_file is not None:
        robot.sphere_model = _sphere_model(robot, spheres_file, locked, source)
    return robot


def _sphere_model(robot: Robot, path: Path, locked: dict[str, float], source: str) -> SphereModel:
    """The robot's sphere model from `path`, its links checked against the robot's (and, for a
    spherized URDF, its kinematics too)."""
    model = read_sphere_model(path)
    if path.suffix.lower() != ".urdf":
        check_sphere_links(model, robot.link_poses(robot.home), None, source)
        return model
    base_inverse = np.linalg.inv(robot.base_pose)
    # its kinematics against the robot's at home and at a second posture where every joint moves
    for q in (robot.home, robot.lower + 0.37 * (robot.upper - robot.lower)):
        reference = urdf_link_poses(path, {**locked, **robot.joint_values(q)})
        poses = {name: base_inverse @ T for name, T in robot.link_poses(q).items()}
        check_sphere_links(model, poses, reference, source)
    return model


@dataclass(frozen=True)
class MimicJoint:
    """A moving URDF joint that follows another (`<mimic>`): its value is multiplier x the followed
    joint's value + offset [rad | m]; it has no coordinate of its own in the configuration."""
    name: str
    follows: str
    multiplier: float
    offset: float
    kind: str  # 'revolute' | 'prismatic'
    axis: tuple[float, float, float]  # unit, in its joint frame
    lower: float
    upper: float
    velocity: float


def _check_mimic(root, joint, where: str, locked: set[str]) -> None:
    """Refuse a moving <mimic> joint the kinematics cannot follow, naming it."""
    mimic = joint.find("mimic")
    followed = mimic.get("joint")
    master = next((j for j in root.findall("joint") if j.get("name") == followed), None)
    if master is None or master.get("type") not in MOVING_JOINT_TYPES:
        raise RobotModelError(f"{where} mimics joint '{short(followed or '?', 60)}', which is "
                              f"{'not a joint of the URDF' if master is None else 'not a moving joint'}: a mimic "
                              "joint must follow a revolute, continuous or prismatic joint")
    if followed in locked:
        return  # `mimic_locks` locks it with the joint it follows
    if joint.get("name") in locked:
        raise RobotModelError(f"{where} is locked but mimics joint '{short(followed, 60)}', which moves: lock "
                              "the joint it mimics instead (it is then locked with it)")
    if master.find("mimic") is not None:
        raise RobotModelError(f"{where} mimics joint '{short(followed, 60)}', itself a mimic joint: follow the "
                              "joint that one follows (multipliers and offsets composed)")
    _mimic_factors(mimic, where)


def _mimic_factors(mimic: ET.Element, where: str) -> tuple[float, float]:
    """(multiplier, offset) of a <mimic> element (1 and 0 where not given), or a `RobotModelError`."""
    return tuple(float(_urdf_numbers(f"{where} <mimic {attribute}>", mimic.get(attribute, default), 1)[0])
                 for attribute, default in (("multiplier", "1"), ("offset", "0")))


def mimic_joints(urdf: Path, locked: dict[str, float]) -> dict[str, MimicJoint]:
    """The URDF's moving mimic joints that follow a joint the robot moves (not one in `locked`), by name
    (`check_urdf` has refused the ones that cannot be followed)."""
    out = {}
    for joint in parse_urdf(urdf).findall("joint"):
        mimic, name = joint.find("mimic"), joint.get("name", "")
        moving = joint.get("type") in MOVING_JOINT_TYPES
        if mimic is None or not moving or name in locked or mimic.get("joint") in locked:
            continue
        where = f"{urdf}: joint '{short(name, 80)}'"
        axis_element = joint.find("axis")
        axis = np.array(_urdf_numbers(f"{where} <axis xyz>", "1 0 0" if axis_element is None
                                      else axis_element.get("xyz", "1 0 0"), 3), dtype=float)
        limit = joint.find("limit")
        given = {a: (limit.get(a) if limit is not None else None) for a in ("lower", "upper", "velocity")}
        bounds = [default if given[a] is None else float(_urdf_numbers(f"{where} <limit {a}>", given[a], 1)[0])
                  for a, default in (("lower", -math.inf), ("upper", math.inf), ("velocity", math.inf))]
        multiplier, offset = _mimic_factors(mimic, where)
        kind = "revolute" if joint.get("type") == "continuous" else joint.get("type")
        out[name] = MimicJoint(name, mimic.get("joint"), multiplier, offset, kind,
                               tuple(float(v) for v in axis / np.linalg.norm(axis)), *bounds)
    return out


def _follow_mimic_limits(model: "pin.Model", mimics: dict[str, MimicJoint]) -> list[str]:
    """Narrow each followed joint's position and velocity limits so that its mimic joints stay within
    theirs (a mimic joint has no coordinate of its own). Where a mimic joint's limits leave its joint
    no value (URDFs do this: PR2's gripper), they are ignored, as MoveIt ignores a mimic joint's
    bounds; returns a note for each."""
    notes = []
    for m in mimics.values():
        jid = model.getJointId(m.follows)
        k, v = model.idx_qs[jid], model.idx_vs[jid]
        lo, hi = model.lowerPositionLimit[k], model.upperPositionLimit[k]
        if m.multiplier != 0.0:
            a, b = sorted(((m.lower - m.offset) / m.multiplier, (m.upper - m.offset) / m.multiplier))
            lo, hi = max(lo, a), min(hi, b)
            model.velocityLimit[v] = min(model.velocityLimit[v], m.velocity / abs(m.multiplier))
        elif not m.lower <= m.offset <= m.upper:
            lo, hi = 1.0, 0.0
        if lo < hi:
            model.lowerPositionLimit[k], model.upperPositionLimit[k] = lo, hi
        else:
            notes.append(f"{m.name} (x {m.multiplier:g} + {m.offset:g} of {m.follows}; its limits [{m.lower:g}, "
                         f"{m.upper:g}] leave {m.follows} no value)")
    return notes


def mimic_locks(urdf: Path, locked: dict[str, float]) -> dict[str, float]:
    """`locked` with every moving joint that mimics a locked joint locked too, at multiplier x value +
    offset (URDF <mimic>: a gripper's second finger follows the first)."""
    root = parse_urdf(urdf)
    out = dict(locked)
    changed = True
    while changed:  # a chain of mimics, in any order in the file
        changed = False
        for joint in root.findall("joint"):
            mimic, name = joint.find("mimic"), joint.get("name", "")
            if mimic is None or joint.get("type") == "fixed" or name in out or mimic.get("joint") not in out:
                continue
            multiplier, offset = _mimic_factors(mimic, f"{urdf}: joint '{short(name, 80)}'")
            out[name] = multiplier * out[mimic.get("joint")] + offset
            changed = True
    return out
