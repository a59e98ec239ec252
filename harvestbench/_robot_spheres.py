"""A robot's sphere model: the spheres per link that the fast backend checks in place of the meshes.

Two formats the field uses, read into one `SphereModel` (centres in each link's frame):

- a *spherized URDF* (VAMP's and MotionBenchMaker's convention): the robot's URDF with every collision
  element a `<sphere>` (`panda_spherized.urdf`); its kinematics must be the robot's own (checked:
  every link it names stands where the robot's link stands, at home and at a second posture);
- cuRobo's robot YAML: `collision_spheres: {link: [{center: [x, y, z], radius: r}, ...]}`, at the top
  level or under `robot_cfg.kinematics` (cuRobo marks unused spheres with a negative radius: skipped).

A robot's `config.yaml` names one with `collision_spheres: FILE`; without it, mesh links get spheres
fitted to their meshes (`collision._spheres.fit_spheres`, `sphere_fit`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._errors import RobotModelError
from ._fields import load_yaml_mapping, read_text, short
from ._limits import MAX_GEOMETRIES, MAX_SIZE_M, MIN_SIZE_M

#: how far [m] a link of a spherized URDF may stand from the robot's own link and still be the same
SAME_PLACE_M = 1e-6


@dataclass(frozen=True)
class SphereModel:
    """Spheres per link: `links[name] = (centres (k, 3) [m, link frame], radii (k,) [m])`, in file
    order; `source` the file they came from."""

    links: dict[str, tuple[np.ndarray, np.ndarray]]
    source: str

    @property
    def count(self) -> int:
        return sum(len(r) for _, r in self.links.values())


def urdf_numbers(where: str, text: str | None, count: int) -> np.ndarray:
    """The `count` finite numbers of a URDF attribute, or a `RobotModelError` naming it."""
    try:
        values = np.array([float(v) for v in str(text).split()])
    except ValueError:
        raise RobotModelError(f"{where}: expected {count} numbers, got {short(text)!r}") from None
    if len(values) != count or not np.all(np.isfinite(values)):
        raise RobotModelError(f"{where}: expected {count} finite numbers, got {short(text)!r}")
    return values


def _checked(link: str, centres: list, radii: list, where: str) -> tuple[np.ndarray, np.ndarray]:
    c, r = np.array(centres, dtype=float).reshape(-1, 3), np.array(radii, dtype=float)
    for k in range(len(r)):
        if not (np.all(np.isfinite(c[k])) and np.all(np.abs(c[k]) <= MAX_SIZE_M)):
            raise RobotModelError(f"{where}: link '{link}' sphere {k}: centre {c[k].tolist()} must be finite "
                                  f"and within {MAX_SIZE_M:g} m of the link's frame")
        if not (np.isfinite(r[k]) and MIN_SIZE_M <= r[k] <= MAX_SIZE_M):
            raise RobotModelError(f"{where}: link '{link}' sphere {k}: radius {r[k]:g} must be in "
                                  f"[{MIN_SIZE_M:g}, {MAX_SIZE_M:g}] m")
    return np.ascontiguousarray(c), np.ascontiguousarray(r)


def parse_urdf(path: Path, what: str = "URDF") -> ET.Element:
    """The <robot> element of a URDF file, or a `RobotModelError` naming the file and what is wrong."""
    text = read_text(path, RobotModelError, what)
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise RobotModelError(f"{path}: not valid URDF XML ({exc})") from None
    if root.tag != "robot":
        raise RobotModelError(f"{path}: not valid URDF (the top element is <{short(root.tag, 40)}>, not <robot>)")
    return root


def read_spherized_urdf(path: Path) -> SphereModel:
    """The spheres of a URDF whose collision elements are all spheres."""
    root = parse_urdf(path, "spherized URDF")
    links: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for link in root.findall("link"):
        name = link.get("name", "")
        centres, radii = [], []
        for k, collision in enumerate(link.findall("collision")):
            where = f"{path}: link '{short(name, 80)}' collision {k}"
            geometry = collision.find("geometry")
            shape = None if geometry is None or len(geometry) != 1 else geometry[0]
            if shape is None or shape.tag != "sphere":
                raise RobotModelError(f"{where}: expected a <sphere> (a spherized URDF has only spheres), got "
                                      f"<{short(getattr(shape, 'tag', 'nothing'), 40)}>")
            origin = collision.find("origin")
            xyz = urdf_numbers(f"{where}: <origin xyz>", origin.get("xyz", "0 0 0") if origin is not None else "0 0 0", 3)
            # (a sphere's orientation does not matter; its <origin rpy> is not read)
            centres.append(xyz)
            radii.append(urdf_numbers(f"{where}: <sphere radius>", shape.get("radius"), 1)[0])
        if radii:
            links[name] = _checked(name, centres, radii, str(path))
    model = SphereModel(links, str(path))
    _check_count(model)
    return model


def read_curobo_spheres(path: Path) -> SphereModel:
    """cuRobo's `collision_spheres` (top level or under robot_cfg.kinematics) of a robot YAML."""
    data = load_yaml_mapping(path, RobotModelError)
    table = data.get("collision_spheres")
    if table is None:
        table = ((data.get("robot_cfg") or {}).get("kinematics") or {}).get("collision_spheres") \
            if isinstance(data.get("robot_cfg"), dict) else None
    if not isinstance(table, dict):
        raise RobotModelError(f"{path}: field 'collision_spheres': expected a mapping link -> list of "
                              "{center: [x, y, z], radius: r} (cuRobo's robot YAML), at the top level or under "
                              "robot_cfg.kinematics")
    links = {}
    for name, items in table.items():
        if not isinstance(items, list):
            raise RobotModelError(f"{path}: field 'collision_spheres.{short(name, 80)}': expected a list of spheres, "
                                  f"got {type(items).__name__} (a file reference is not followed)")
        centres, radii = [], []
        for k, item in enumerate(items):
            where = f"{path}: field 'collision_spheres.{short(name, 80)}[{k}]'"
            if not (isinstance(item, dict) and set(item) == {"center", "radius"}):
                raise RobotModelError(f"{where}: expected {{center: [x, y, z], radius: r}}, got {short(item)}")
            radius = item["radius"]
            if not isinstance(radius, (int, float)) or isinstance(radius, bool):
                raise RobotModelError(f"{where}: radius: expected a number, got {short(radius)!r}")
            if radius < 0:
                continue  # cuRobo's placeholder for a sphere not in use
            centre = item["center"]
            if not (isinstance(centre, list) and len(centre) == 3
                    and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in centre)):
                raise RobotModelError(f"{where}: center: expected three numbers, got {short(centre)}")
            centres.append(centre)
            radii.append(float(radius))
        if radii:
            links[str(name)] = _checked(str(name), centres, radii, str(path))
    model = SphereModel(links, str(path))
    _check_count(model)
    return model


def _check_count(model: SphereModel) -> None:
    if model.count == 0:
        raise RobotModelError(f"{model.source}: no collision spheres")
    if model.count > MAX_GEOMETRIES:
        raise RobotModelError(f"{model.source}: {model.count} collision spheres; at most {MAX_GEOMETRIES} are supported")


def read_sphere_model(path: Path) -> SphereModel:
    """A sphere model from a spherized URDF (.urdf) or a cuRobo robot YAML (.yml / .yaml)."""
    if path.suffix.lower() == ".urdf":
        return read_spherized_urdf(path)
    if path.suffix.lower() in (".yml", ".yaml"):
        return read_curobo_spheres(path)
    raise RobotModelError(f"{path}: collision spheres: expected a spherized URDF (.urdf) or cuRobo's robot YAML "
                          "(.yml, .yaml)")


def check_sphere_links(model: SphereModel, link_poses: dict[str, np.ndarray], reference: dict[str, np.ndarray] | None,
                       config: str) -> None:
    """Refuse spheres on a link the robot does not have, and (where the spheres come with kinematics
    of their own, `reference`: link poses of the spherized URDF at the robot's home) links that stand
    elsewhere than the robot's own (at the posture both were given)."""
    for link in model.links:
        if link not in link_poses:
            raise RobotModelError(f"{config}: field 'collision_spheres': {model.source} has spheres on link "
                                  f"'{short(link, 80)}', which the robot does not have")
        if reference is not None:
            if link not in reference:
                raise RobotModelError(f"{config}: field 'collision_spheres': {model.source}: link '{short(link, 80)}' "
                                      "is not placed by the file's joints")
            gap = float(np.max(np.abs(reference[link] - link_poses[link])))
            if gap > SAME_PLACE_M:
                raise RobotModelError(f"{config}: field 'collision_spheres': {model.source}: link '{short(link, 80)}' "
                                      f"stands {gap:.3g} (m or rotation entry) away from the robot's own: the "
                                      "spheres were made for other kinematics")


def urdf_link_poses(path: Path, joint_values: dict[str, float]) -> dict[str, np.ndarray]:
    """World poses (4, 4) of every link of a URDF file at `joint_values` (rad / m by joint name; 0 where
    absent), its root at the identity (pinocchio's kinematics, as the robot's): for comparing a
    spherized URDF's kinematics with the robot's."""
    import pinocchio as pin

    try:
        model = pin.buildModelFromUrdf(str(path))
    except Exception as exc:  # pinocchio raises plain RuntimeError/ValueError with its own text
        raise RobotModelError(f"{path}: cannot build the model ({exc})") from None
    q = pin.neutral(model)
    for j in range(1, model.njoints):
        value = joint_values.get(model.names[j], 0.0)
        if model.nqs[j] == 1:
            q[model.idx_qs[j]] = value
        elif model.nqs[j] == 2 and model.nvs[j] == 1:  # a continuous joint: (cos, sin) of its angle
            q[model.idx_qs[j]:model.idx_qs[j] + 2] = np.cos(value), np.sin(value)
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    return {f.name: np.array(data.oMf[i].homogeneous) for i, f in enumerate(model.frames)
            if f.type == pin.FrameType.BODY}
