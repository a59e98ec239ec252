"""The fast backend: many configurations per call, compiled kinematics and primitive tests.

Same validity as the python-fcl reference (limits, robot and carried object against obstacles, the
same self-collision pairs, the same padding), but evaluated by the numba kernels in
`_kernels`. Boxes and capsules/spheres are tested exactly; a cylinder is tested as the capsule of
the same radius and axis (which contains it), so near the rims of a cylinder's flat ends the fast
backend can report a contact that python-fcl does not: it never misses one (tested), and the share
of such false positives is measured by `harvestbench check-speed --compare`.
"""

from __future__ import annotations

import numpy as np

from .._geometry import Box, Capsule, Cylinder, Shape, Sphere
from .._robot import JOINT_LIMIT_TOLERANCE, Robot
from .._scene import AttachedObject, Scene
from . import _kernels as K
from ._fcl import moving_shapes


def kernel_shape(shape: Shape, padding: float = 0.0) -> tuple[int, np.ndarray]:
    """(kind, dims) of a shape grown by `padding`: BOX with half extents, or CAPSULE with (radius, half length)."""
    if isinstance(shape, Box):
        return K.BOX, np.asarray(shape.size, dtype=float) / 2 + padding
    if isinstance(shape, Sphere):
        return K.CAPSULE, np.array([shape.radius + padding, 0.0, 0.0])
    if isinstance(shape, Cylinder):  # the capsule around the (grown) cylinder
        return K.CAPSULE, np.array([shape.radius + padding, shape.length / 2 + padding, 0.0])
    if isinstance(shape, Capsule):
        return K.CAPSULE, np.array([shape.radius + padding, shape.length / 2, 0.0])
    raise TypeError(f"unsupported shape {shape!r}")


class FastWorld:
    """The arrays the kernels read, for one robot, scene, carried object and padding."""

    def __init__(self, robot: Robot, scene: Scene, attached: AttachedObject | None, padding_m: float = 0.0):
        tree = robot.kinematic_tree()
        _, shapes, pairs = moving_shapes(robot, attached)
        m = [kernel_shape(s) for s in shapes]
        self.m_kind = np.array([k for k, _ in m], dtype=np.int64)
        self.m_dims = np.array([d for _, d in m]).reshape(-1, 3)
        joints = list(tree["geom_joint"]) + ([-1] if attached is not None else [])
        self.m_joint = np.array(joints, dtype=np.int64)
        locals_ = list(tree["geom_placement"]) + ([attached.pose] if attached is not None else [])
        self.m_local = np.ascontiguousarray(np.array(locals_, dtype=float).reshape(-1, 4, 4))
        st = [kernel_shape(o.shape, padding_m) for o in scene]
        self.s_kind = np.array([k for k, _ in st], dtype=np.int64)
        self.s_dims = np.array([d for _, d in st]).reshape(-1, 3)
        self.s_pose = np.ascontiguousarray(np.array([o.pose for o in scene], dtype=float).reshape(-1, 4, 4))
        self.s_lo, self.s_hi = np.empty((len(st), 3)), np.empty((len(st), 3))
        for i in range(len(st)):
            K._aabb(self.s_kind[i], self.s_dims[i], self.s_pose[i], self.s_lo[i], self.s_hi[i])
        self.pairs = np.array(pairs, dtype=np.int64).reshape(-1, 2)
        self.lower = robot.lower - JOINT_LIMIT_TOLERANCE
        self.upper = robot.upper + JOINT_LIMIT_TOLERANCE
        self.tree = tree
        self.base = np.ascontiguousarray(robot.base_pose, dtype=float)
        self.check(robot.home[None])  # compile or load the kernels now, not inside the first planning call

    def check(self, Q: np.ndarray, stop_at_first: bool = False) -> tuple[np.ndarray, int]:
        """(valid (N,) bool, rows evaluated) for configurations Q (N, dof)."""
        Q = np.ascontiguousarray(Q, dtype=float)
        out = np.zeros(len(Q), dtype=np.bool_)
        t = self.tree
        evaluated = K.check_states(Q, stop_at_first, self.lower, self.upper, t["parents"], t["placements"],
                                   t["kinds"], t["axes"], t["qidx"], self.base, self.m_kind, self.m_dims,
                                   self.m_joint, self.m_local, t["tcp_joint"], t["tcp_placement"], self.s_kind,
                                   self.s_dims, self.s_pose, self.s_lo, self.s_hi, self.pairs, out)
        return out, int(evaluated)
