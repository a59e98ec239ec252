"""The first kernels of the fast backend (before issue 15), kept outside the package as history:
`python docs/history/kernels_v1.py` measures the current kernels against them in one run
(`harvestbench.collision._kernels` is what the checker uses). Compiled when loaded, never cached
(numba's cache cannot reload a module loaded from a file path).

Shapes are boxes (exact oriented-box test, separating axes) and capsules (a capsule, or a sphere as
a capsule of zero length, exactly; a cylinder as the capsule of the same radius and axis, which
contains it: conservative near the rims of its flat ends). All lengths in metres.
"""

from __future__ import annotations

import numpy as np
from numba import njit

BOX, CAPSULE = 0, 1
REVOLUTE, PRISMATIC = 1, 2
_GOLDEN_STEPS = 40
_GOLDEN = 0.6180339887498949


@njit
def _mul44(a, b, out):
    for i in range(4):
        for j in range(4):
            s = 0.0
            for k in range(4):
                s += a[i, k] * b[k, j]
            out[i, j] = s


@njit
def _joint_motion(kind, axis, value, out):
    """The joint's own motion (4, 4): rotation about `axis` by `value` or translation along it."""
    for i in range(4):
        for j in range(4):
            out[i, j] = 1.0 if i == j else 0.0
    if kind == REVOLUTE:
        x, y, z = axis[0], axis[1], axis[2]
        c, s = np.cos(value), np.sin(value)
        t = 1.0 - c
        out[0, 0], out[0, 1], out[0, 2] = t * x * x + c, t * x * y - s * z, t * x * z + s * y
        out[1, 0], out[1, 1], out[1, 2] = t * x * y + s * z, t * y * y + c, t * y * z - s * x
        out[2, 0], out[2, 1], out[2, 2] = t * x * z - s * y, t * y * z + s * x, t * z * z + c
    elif kind == PRISMATIC:
        out[0, 3], out[1, 3], out[2, 3] = axis[0] * value, axis[1] * value, axis[2] * value


@njit
def forward_kinematics(q, parents, placements, kinds, axes, qidx, base, out):
    """World poses (njoints, 4, 4) of the joint frames; index 0 is the URDF root at `base`."""
    local = np.empty((4, 4))
    motion = np.empty((4, 4))
    out[0] = base
    for j in range(1, parents.shape[0]):
        _joint_motion(kinds[j], axes[j], q[qidx[j]], motion)
        _mul44(placements[j], motion, local)
        _mul44(out[parents[j]], local, out[j])


@njit
def _point_box_distance(p, T, h):
    d2 = 0.0
    for i in range(3):
        v = (p[0] - T[0, 3]) * T[0, i] + (p[1] - T[1, 3]) * T[1, i] + (p[2] - T[2, 3]) * T[2, i]
        e = abs(v) - h[i]
        if e > 0.0:
            d2 += e * e
    return np.sqrt(d2)


@njit
def _segment_box_distance(a, b, T, h):
    """Distance from segment a-b to an oriented box (convex in the segment parameter: golden section)."""
    p = np.empty(3)
    lo, hi = 0.0, 1.0
    x1 = hi - _GOLDEN * (hi - lo)
    x2 = lo + _GOLDEN * (hi - lo)
    for i in range(3):
        p[i] = a[i] + x1 * (b[i] - a[i])
    f1 = _point_box_distance(p, T, h)
    for i in range(3):
        p[i] = a[i] + x2 * (b[i] - a[i])
    f2 = _point_box_distance(p, T, h)
    for _ in range(_GOLDEN_STEPS):
        if f1 <= 0.0 or f2 <= 0.0:
            return 0.0
        if f1 < f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - _GOLDEN * (hi - lo)
            for i in range(3):
                p[i] = a[i] + x1 * (b[i] - a[i])
            f1 = _point_box_distance(p, T, h)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + _GOLDEN * (hi - lo)
            for i in range(3):
                p[i] = a[i] + x2 * (b[i] - a[i])
            f2 = _point_box_distance(p, T, h)
    da = _point_box_distance(a, T, h)
    db = _point_box_distance(b, T, h)
    return min(min(f1, f2), min(da, db))


@njit
def _segment_segment_distance(p1, q1, p2, q2):
    """Closest distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9)."""
    d1 = q1 - p1
    d2 = q2 - p2
    r = p1 - p2
    a = d1 @ d1
    e = d2 @ d2
    f = d2 @ r
    eps = 1e-15
    if a <= eps and e <= eps:
        return np.sqrt(r @ r)
    if a <= eps:
        s, t = 0.0, min(max(f / e, 0.0), 1.0)
    else:
        c = d1 @ r
        if e <= eps:
            t, s = 0.0, min(max(-c / a, 0.0), 1.0)
        else:
            b = d1 @ d2
            denom = a * e - b * b
            s = min(max((b * f - c * e) / denom, 0.0), 1.0) if denom > eps else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                t, s = 0.0, min(max(-c / a, 0.0), 1.0)
            elif t > 1.0:
                t, s = 1.0, min(max((b - c) / a, 0.0), 1.0)
    c1 = p1 + d1 * s
    c2 = p2 + d2 * t
    w = c1 - c2
    return np.sqrt(w @ w)


@njit
def _boxes_overlap(TA, ha, TB, hb):
    """Separating-axis test of two oriented boxes (15 axes), exact up to 1e-12."""
    R = np.empty((3, 3))
    AR = np.empty((3, 3))
    t = np.empty(3)
    for i in range(3):
        for j in range(3):
            R[i, j] = TA[0, i] * TB[0, j] + TA[1, i] * TB[1, j] + TA[2, i] * TB[2, j]
            AR[i, j] = abs(R[i, j]) + 1e-12
    for i in range(3):
        t[i] = ((TB[0, 3] - TA[0, 3]) * TA[0, i] + (TB[1, 3] - TA[1, 3]) * TA[1, i]
                + (TB[2, 3] - TA[2, 3]) * TA[2, i])
    for i in range(3):
        if abs(t[i]) > ha[i] + hb[0] * AR[i, 0] + hb[1] * AR[i, 1] + hb[2] * AR[i, 2]:
            return False
    for j in range(3):
        if abs(t[0] * R[0, j] + t[1] * R[1, j] + t[2] * R[2, j]) > \
                ha[0] * AR[0, j] + ha[1] * AR[1, j] + ha[2] * AR[2, j] + hb[j]:
            return False
    for i in range(3):
        i1, i2 = (i + 1) % 3, (i + 2) % 3
        for j in range(3):
            j1, j2 = (j + 1) % 3, (j + 2) % 3
            ra = ha[i1] * AR[i2, j] + ha[i2] * AR[i1, j]
            rb = hb[j1] * AR[i, j2] + hb[j2] * AR[i, j1]
            if abs(t[i2] * R[i1, j] - t[i1] * R[i2, j]) > ra + rb:
                return False
    return True


@njit
def _capsule_segment(T, half, a, b):
    for i in range(3):
        a[i] = T[i, 3] - T[i, 2] * half
        b[i] = T[i, 3] + T[i, 2] * half


@njit
def shapes_overlap(kind_a, dims_a, TA, kind_b, dims_b, TB):
    """Whether two shapes (BOX: half extents; CAPSULE: radius, half length) at poses TA, TB overlap."""
    if kind_a == BOX and kind_b == BOX:
        return _boxes_overlap(TA, dims_a, TB, dims_b)
    a1, b1, a2, b2 = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    if kind_a == CAPSULE and kind_b == CAPSULE:
        _capsule_segment(TA, dims_a[1], a1, b1)
        _capsule_segment(TB, dims_b[1], a2, b2)
        return _segment_segment_distance(a1, b1, a2, b2) <= dims_a[0] + dims_b[0]
    if kind_a == CAPSULE:
        cap_d, cap_T, box_d, box_T = dims_a, TA, dims_b, TB
    else:
        cap_d, cap_T, box_d, box_T = dims_b, TB, dims_a, TA
    _capsule_segment(cap_T, cap_d[1], a1, b1)
    # the golden-section search is within length * 0.618^40 of the true distance: never miss a contact
    tol = 2.0 * cap_d[1] * 4.4e-9 + 1e-12
    return _segment_box_distance(a1, b1, box_T, box_d) <= cap_d[0] + tol


@njit
def _aabb(kind, dims, T, lo, hi):
    for i in range(3):
        if kind == BOX:
            r = abs(T[i, 0]) * dims[0] + abs(T[i, 1]) * dims[1] + abs(T[i, 2]) * dims[2]
        else:
            r = abs(T[i, 2]) * dims[1] + dims[0]
        lo[i] = T[i, 3] - r
        hi[i] = T[i, 3] + r


@njit
def _config_valid(q, lower, upper, parents, placements, kinds, axes, qidx, base,
                  m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                  s_kind, s_dims, s_pose, s_lo, s_hi, pairs, joints, poses, m_lo, m_hi):
    for i in range(q.shape[0]):
        if q[i] < lower[i] or q[i] > upper[i]:
            return False
    forward_kinematics(q, parents, placements, kinds, axes, qidx, base, joints)
    tcp = np.empty((4, 4))
    _mul44(joints[tcp_joint], tcp_local, tcp)
    for m in range(m_kind.shape[0]):
        if m_joint[m] >= 0:
            _mul44(joints[m_joint[m]], m_local[m], poses[m])
        else:
            _mul44(tcp, m_local[m], poses[m])
        _aabb(m_kind[m], m_dims[m], poses[m], m_lo[m], m_hi[m])
    for m in range(m_kind.shape[0]):
        for s in range(s_kind.shape[0]):
            if (m_lo[m, 0] > s_hi[s, 0] or m_hi[m, 0] < s_lo[s, 0] or m_lo[m, 1] > s_hi[s, 1]
                    or m_hi[m, 1] < s_lo[s, 1] or m_lo[m, 2] > s_hi[s, 2] or m_hi[m, 2] < s_lo[s, 2]):
                continue
            if shapes_overlap(m_kind[m], m_dims[m], poses[m], s_kind[s], s_dims[s], s_pose[s]):
                return False
    for k in range(pairs.shape[0]):
        a, b = pairs[k, 0], pairs[k, 1]
        if (m_lo[a, 0] > m_hi[b, 0] or m_hi[a, 0] < m_lo[b, 0] or m_lo[a, 1] > m_hi[b, 1]
                or m_hi[a, 1] < m_lo[b, 1] or m_lo[a, 2] > m_hi[b, 2] or m_hi[a, 2] < m_lo[b, 2]):
            continue
        if shapes_overlap(m_kind[a], m_dims[a], poses[a], m_kind[b], m_dims[b], poses[b]):
            return False
    return True


@njit
def check_states(Q, stop_at_first, lower, upper, parents, placements, kinds, axes, qidx, base,
                 m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                 s_kind, s_dims, s_pose, s_lo, s_hi, pairs, out):
    """Validity of every row of Q (N, dof) into `out` (N,); returns how many rows were evaluated
    (with `stop_at_first`, evaluation ends at the first invalid row)."""
    joints = np.empty((parents.shape[0], 4, 4))
    poses = np.empty((m_kind.shape[0], 4, 4))
    m_lo = np.empty((m_kind.shape[0], 3))
    m_hi = np.empty((m_kind.shape[0], 3))
    for n in range(Q.shape[0]):
        out[n] = _config_valid(Q[n], lower, upper, parents, placements, kinds, axes, qidx, base,
                               m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                               s_kind, s_dims, s_pose, s_lo, s_hi, pairs, joints, poses, m_lo, m_hi)
        if stop_at_first and not out[n]:
            return n + 1
    return Q.shape[0]


def _v1_shape(shape, padding: float = 0.0) -> tuple[int, np.ndarray]:
    """(kind, dims) as the first kernels took them: a box, or a capsule (a sphere, and a cylinder as the
    capsule around it)."""
    from harvestbench._geometry import Box, Capsule, Cylinder, Sphere

    if isinstance(shape, Box):
        return BOX, np.asarray(shape.size, dtype=float) / 2 + padding
    if isinstance(shape, Sphere):
        return CAPSULE, np.array([shape.radius + padding, 0.0, 0.0])
    if isinstance(shape, Cylinder):
        return CAPSULE, np.array([shape.radius + padding, shape.length / 2 + padding, 0.0])
    if isinstance(shape, Capsule):
        return CAPSULE, np.array([shape.radius + padding, shape.length / 2, 0.0])
    raise TypeError(f"unsupported shape {shape!r}")


class FirstKernelWorld:
    """The first kernels' view of a checker's problem: `check(Q)` -> validity (N,), for comparisons."""

    def __init__(self, checker) -> None:
        from harvestbench._robot import JOINT_LIMIT_TOLERANCE
        from harvestbench.collision._fcl import moving_shapes

        robot, attached = checker.robot, checker.attached
        tree = robot.kinematic_tree()
        if robot.mimic_joints:
            raise ValueError(f"robot '{robot.name}': the first kernels (kept as history) do "
                             "not follow mimic joints")
        _, shapes, pairs = moving_shapes(robot, attached)
        m = [_v1_shape(s) for s in shapes]
        st = [_v1_shape(o.shape, checker.padding_m) for o in checker.scene]
        s_kind = np.array([k for k, _ in st], dtype=np.int64)
        s_dims = np.array([d for _, d in st], dtype=float).reshape(-1, 3)
        s_pose = np.ascontiguousarray(np.array([o.pose for o in checker.scene], dtype=float).reshape(-1, 4, 4))
        s_lo, s_hi = np.empty((len(st), 3)), np.empty((len(st), 3))
        for i in range(len(st)):
            _aabb(s_kind[i], s_dims[i], s_pose[i], s_lo[i], s_hi[i])
        self.args = (
            robot.lower - JOINT_LIMIT_TOLERANCE, robot.upper + JOINT_LIMIT_TOLERANCE, tree["parents"],
            tree["placements"], tree["kinds"], tree["axes"], tree["qidx"], np.ascontiguousarray(robot.base_pose),
            np.array([k for k, _ in m], dtype=np.int64), np.array([d for _, d in m], dtype=float).reshape(-1, 3),
            np.array(list(tree["geom_joint"]) + ([-1] if attached is not None else []), dtype=np.int64),
            np.ascontiguousarray(np.array(list(tree["geom_placement"]) + ([attached.pose] if attached else []),
                                          dtype=float).reshape(-1, 4, 4)),
            tree["tcp_joint"], tree["tcp_placement"], s_kind, s_dims, s_pose, s_lo, s_hi,
            np.array(pairs, dtype=np.int64).reshape(-1, 2))
        self.check(robot.home[None])

    def check(self, Q: np.ndarray) -> np.ndarray:
        """Validity (N,) of the rows of Q (N, dof) by the first kernels."""
        Q = np.ascontiguousarray(Q, dtype=float)
        out = np.zeros(len(Q), dtype=np.bool_)
        check_states(Q, False, *self.args, out)
        return out


def main() -> None:
    """Print batched throughput [states/s] of the current fast kernels and of these first ones on the
    throughput scenarios (the same seeded uniform configurations, medians of 5 batches, one thread)."""
    import os
    import platform
    import time

    from harvestbench import load_scenario
    from harvestbench.benchmark._speed import THROUGHPUT_SCENARIOS
    from harvestbench.collision._throughput import measure_throughput

    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}; "
          "20,000 seeded uniform configurations, medians of 5 batches")
    print("| scenario | obstacles | fast kernels [states/s] | first kernels [states/s] | fast / first |")
    print("|---|---|---|---|---|")
    for name in THROUGHPUT_SCENARIOS:
        s = load_scenario(name)
        fast = measure_throughput(s.checker(backend="fast"), samples=20_000, seed=0, repeats=5)["states_per_s_batch"]
        Q = s.robot.random_configurations(20_000, np.random.default_rng(0))
        world, times = FirstKernelWorld(s.checker(backend="fcl")), []
        for _ in range(5):
            t0 = time.perf_counter()
            world.check(Q)
            times.append(time.perf_counter() - t0)
        first = len(Q) / float(np.median(times))
        print(f"| {name} | {len(s.scene)} | {fast:,.0f} | {first:,.0f} | {fast / first:.1f}x |")


if __name__ == "__main__":
    main()
