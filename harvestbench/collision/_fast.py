"""The fast backend: many configurations per call, compiled kinematics and exact primitive tests.

Same validity as the python-fcl reference (limits, robot and carried object against obstacles, the
same self-collision pairs, the same padding), evaluated by the numba kernels in `_kernels`: boxes,
spheres, capsules and cylinders exactly (see `_kernels`), so the two backends agree on every
configuration up to floating-point rounding; where a cylinder pair cannot be decided the fast
backend reports a contact (it never misses one). `harvestbench check-agreement` measures it.
"""

from __future__ import annotations

import numpy as np

from .._geometry import Box, Capsule, Cylinder, Shape, Sphere
from .._robot import JOINT_LIMIT_TOLERANCE, Robot
from .._scene import AttachedObject, Scene
from . import _kernels as K
from ._fcl import moving_shapes


def kernel_shape(shape: Shape, padding: float = 0.0) -> tuple[int, np.ndarray]:
    """(kind, dims) of a shape grown by `padding` as python-fcl grows it (`_geometry.inflate`): BOX
    half extents, SPHERE (radius), CAPSULE (radius, half length: its caps grow), CYLINDER (radius,
    half length: its flat ends move out by `padding`)."""
    if isinstance(shape, Box):
        return K.BOX, np.asarray(shape.size, dtype=float) / 2 + padding
    if isinstance(shape, Sphere):
        return K.SPHERE, np.array([shape.radius + padding, 0.0, 0.0])
    if isinstance(shape, Cylinder):
        return K.CYLINDER, np.array([shape.radius + padding, shape.length / 2 + padding, 0.0])
    if isinstance(shape, Capsule):
        return K.CAPSULE, np.array([shape.radius + padding, shape.length / 2, 0.0])
    raise TypeError(f"unsupported shape {shape!r}")


def _rigid(T: np.ndarray) -> np.ndarray:
    """The (..., 3, 4) rows [R | t] of (..., 4, 4) homogeneous transforms, contiguous."""
    return np.ascontiguousarray(np.asarray(T, dtype=float)[..., :3, :])


class FastWorld:
    """The arrays the kernels read, for one robot, scene, carried object and padding.

    `world` is the tuple every kernel takes last: the robot (limits, kinematic tree, moving shapes and
    their self-collision pairs) and the static shapes, sorted by the lower x of their boxes.
    """

    def __init__(self, robot: Robot, scene: Scene, attached: AttachedObject | None, padding_m: float = 0.0):
        tree = robot.kinematic_tree()
        _, shapes, pairs = moving_shapes(robot, attached)
        m = [kernel_shape(s) for s in shapes]
        m_kind = np.array([k for k, _ in m], dtype=np.int64)
        m_dims = np.array([d for _, d in m], dtype=float).reshape(-1, 3)
        m_joint = np.array(list(tree["geom_joint"]) + ([-1] if attached is not None else []), dtype=np.int64)
        m_local = _rigid(np.array(list(tree["geom_placement"]) + ([attached.pose] if attached is not None else []),
                                  dtype=float).reshape(-1, 4, 4))
        st = [kernel_shape(o.shape, padding_m) for o in scene]
        s_kind = np.array([k for k, _ in st], dtype=np.int64)
        s_dims = np.array([d for _, d in st], dtype=float).reshape(-1, 3)
        s_pose = _rigid(np.array([o.pose for o in scene], dtype=float).reshape(-1, 4, 4))
        s_lo, s_hi = np.empty((len(st), 3)), np.empty((len(st), 3))
        for i in range(len(st)):
            K.aabb_into(s_kind, s_dims, s_pose, i, s_lo, s_hi)
        order = np.argsort(s_lo[:, 0], kind="stable")  # the broadphase sweeps along x
        s_kind, s_dims, s_pose, s_lo, s_hi = (np.ascontiguousarray(a[order]) for a in (s_kind, s_dims, s_pose, s_lo, s_hi))
        s_width = float(np.max(s_hi[:, 0] - s_lo[:, 0])) if len(st) else 0.0
        self.world = (
            robot.lower - JOINT_LIMIT_TOLERANCE, robot.upper + JOINT_LIMIT_TOLERANCE,
            tree["parents"], _rigid(tree["placements"]), tree["kinds"], np.ascontiguousarray(tree["axes"]),
            tree["qidx"], _rigid(robot.base_pose[None]), m_kind, m_dims, m_joint, m_local, int(tree["tcp_joint"]),
            _rigid(tree["tcp_placement"][None]), s_kind, s_dims, s_pose, s_lo, s_hi, s_width,
            np.array(pairs, dtype=np.int64).reshape(-1, 2),
        )
        self.dof = robot.dof
        self._warm_up(robot.home)

    def _warm_up(self, q: np.ndarray) -> None:
        """Compile (first time) or load (numba's disk cache) every kernel now, not in a planning call."""
        self.check(q[None])
        self.motion(q, q, 1, False)
        self.motions_from(q, q[None], np.ones(1, dtype=np.int64), True)
        self.path(np.array([q, q]), np.ones(1, dtype=np.int64))

    def check(self, Q: np.ndarray, stop_at_first: bool = False) -> tuple[np.ndarray, int]:
        """(valid (N,) bool, rows evaluated) for configurations Q (N, dof)."""
        Q = np.ascontiguousarray(Q, dtype=float)
        out = np.zeros(len(Q), dtype=np.bool_)
        evaluated = K.check_states(Q, stop_at_first, out, *self.world)
        return out, int(evaluated)

    def motion(self, q1: np.ndarray, q2: np.ndarray, steps: int, skip_end: bool) -> tuple[bool, int]:
        """(valid, states evaluated) of the `steps`-step motion q1 -> q2 (end first, then bisection)."""
        valid, evaluated = K.check_motion(q1, q2, steps, skip_end, *self.world)
        return bool(valid), int(evaluated)

    def motions_from(self, q1: np.ndarray, targets: np.ndarray, steps: np.ndarray,
                     skip_end: bool) -> tuple[np.ndarray, np.ndarray]:
        """(valid (M,), states evaluated (M,)) of the motions q1 -> targets[i] of steps[i] steps."""
        valid = np.zeros(len(targets), dtype=np.bool_)
        evaluated = np.zeros(len(targets), dtype=np.int64)
        K.check_motions_from(q1, np.ascontiguousarray(targets, dtype=float), steps, skip_end, valid, evaluated,
                             *self.world)
        return valid, evaluated

    def path(self, path: np.ndarray, steps: np.ndarray) -> tuple[int, int]:
        """(-1 if valid, -2 for an invalid first state, else the first invalid segment; states evaluated)."""
        result, evaluated = K.check_path(np.ascontiguousarray(path, dtype=float), steps, *self.world)
        return int(result), int(evaluated)
