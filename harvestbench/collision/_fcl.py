"""python-fcl backend: robot geometry, attached object and obstacles as fcl collision objects.

Transforms are set in place on reused objects; robot-vs-world uses two broadphase managers and stops
at the first contact; self-collision pairs are pre-filtered by their bounding spheres.
"""

from __future__ import annotations

import fcl
import numpy as np

from .._geometry import Box, Capsule, Cylinder, Mesh, Shape, Sphere, inflate, shape_extent
from .._robot import Robot
from .._scene import AttachedObject, Scene
from ._contact import Contact


def fcl_geometry(shape: Shape) -> "fcl.CollisionGeometry":
    """A fresh python-fcl geometry for a primitive shape."""
    if isinstance(shape, Box):
        return fcl.Box(*shape.size)
    if isinstance(shape, Sphere):
        return fcl.Sphere(shape.radius)
    if isinstance(shape, Cylinder):
        return fcl.Cylinder(shape.radius, shape.length)
    if isinstance(shape, Capsule):
        return fcl.Capsule(shape.radius, shape.length)
    if isinstance(shape, Mesh):  # its triangles in a bounding-volume hierarchy
        model = fcl.BVHModel()
        model.beginModel(len(shape.vertices), len(shape.triangles))
        model.addSubModel(np.ascontiguousarray(shape.vertices), np.ascontiguousarray(shape.triangles, dtype=np.int32))
        model.endModel()
        return model
    raise TypeError(f"unsupported shape {shape!r}")


def _stop_at_first_contact(o1, o2, cdata) -> bool:
    if fcl.collide(o1, o2, cdata.request, cdata.result):
        cdata.done = True
    return cdata.done


def moving_shapes(robot: Robot, attached: AttachedObject | None) -> tuple[list[str], list[Shape], list[tuple[int, int]]]:
    """Names, shapes and checked pairs of the moving objects: the robot's geometries, then the attached
    object (checked against every link except its `touch_links`)."""
    names = [g.link for g in robot.geometries]
    shapes = [g.shape for g in robot.geometries]
    pairs = [tuple(int(v) for v in p) for p in robot.self_collision_pairs]
    if attached is not None:
        a = len(shapes)
        names.append(attached.name)
        shapes.append(attached.shape)
        pairs += [(i, a) for i, g in enumerate(robot.geometries) if g.link not in attached.touch_links]
    return names, shapes, pairs


class FclWorld:
    """The robot's moving objects and the scene's static ones, posed by `set_poses`.

    Moving objects are the robot's geometries in order, then the attached object (if any).
    Obstacles are grown by `padding_m` on every side.
    """

    def __init__(self, robot: Robot, scene: Scene, attached: AttachedObject | None, padding_m: float = 0.0):
        self.names, shapes, pairs = moving_shapes(robot, attached)
        self.kinds = ["self"] * len(robot.geometries) + (["attached"] if attached is not None else [])
        self.pairs = np.array(pairs, dtype=int).reshape(-1, 2)
        self._pair_i, self._pair_j = self.pairs[:, 0], self.pairs[:, 1]
        radius = np.array([np.linalg.norm(shape_extent(s)) for s in shapes])
        self._pair_reach2 = (radius[self._pair_i] + radius[self._pair_j]) ** 2
        self.moving = [fcl.CollisionObject(fcl_geometry(s), fcl.Transform()) for s in shapes]
        self._pair_objects = [(self.moving[i], self.moving[j]) for i, j in pairs]
        self.obstacle_names = [o.name for o in scene]
        self.static = [fcl.CollisionObject(fcl_geometry(inflate(o.shape, padding_m)),
                                           fcl.Transform(o.pose[:3, :3], o.pose[:3, 3])) for o in scene]
        self._moving_manager = fcl.DynamicAABBTreeCollisionManager()
        self._moving_manager.registerObjects(self.moving)
        self._moving_manager.setup()
        self._static_manager = fcl.DynamicAABBTreeCollisionManager()
        if self.static:
            self._static_manager.registerObjects(self.static)
        self._static_manager.setup()
        self._request = fcl.CollisionRequest()
        self._centres = np.zeros((len(self.moving), 3))

    def set_poses(self, poses: np.ndarray) -> None:
        """Place the moving objects: `poses` (M, 4, 4), robot geometries then the attached object."""
        for obj, T in zip(self.moving, poses):
            obj.setRotation(T[:3, :3])
            obj.setTranslation(T[:3, 3])
        self._moving_manager.update()
        self._centres = poses[:, :3, 3]

    def _candidate_pairs(self) -> np.ndarray:
        """Indices into `pairs` of the pairs whose bounding spheres overlap."""
        if not len(self.pairs):
            return ()
        d = self._centres[self._pair_i] - self._centres[self._pair_j]
        return np.flatnonzero(np.einsum("ij,ij->i", d, d) <= self._pair_reach2).tolist()

    def in_collision(self) -> bool:
        """True when any moving object touches an obstacle or a non-excluded pair touches itself."""
        if self.static:
            cdata = fcl.CollisionData(self._request)
            self._moving_manager.collide(self._static_manager, cdata, _stop_at_first_contact)
            if cdata.result.is_collision:
                return True
        objects = self._pair_objects
        for k in self._candidate_pairs():
            if fcl.collide(objects[k][0], objects[k][1], self._request):
                return True
        return False

    def contacts(self) -> list[Contact]:
        """Every (moving, obstacle) and self pair in contact, by link / object / obstacle name."""
        found: list[Contact] = []
        seen: set[tuple[str, str]] = set()

        def add(a: str, b: str, kind: str) -> None:
            if (a, b) not in seen:
                seen.add((a, b))
                found.append(Contact(a, b, kind))

        for m, obj in enumerate(self.moving):
            for name, obstacle in zip(self.obstacle_names, self.static):
                if fcl.collide(obj, obstacle, self._request):
                    add(self.names[m], name, "attached" if self.kinds[m] == "attached" else "obstacle")
        for i, j in self.pairs:
            if fcl.collide(self.moving[i], self.moving[j], self._request):
                add(self.names[i], self.names[j], "attached" if self.kinds[j] == "attached" else "self")
        return found

    def clearance(self) -> tuple[float, str, str]:
        """(distance in metres, moving name, obstacle name) of the closest moving-obstacle pair; 0 in contact."""
        best = (float("inf"), "", "")
        request = fcl.DistanceRequest()
        for m, obj in enumerate(self.moving):
            for name, obstacle in zip(self.obstacle_names, self.static):
                if fcl.collide(obj, obstacle, self._request):
                    return 0.0, self.names[m], name
                d = fcl.distance(obj, obstacle, request, fcl.DistanceResult())
                if d < best[0]:
                    best = (float(d), self.names[m], name)
        return best
