"""Compiled (numba) kernels of the fast backend: forward kinematics, broadphase and exact primitive tests.

Every verdict is exact for the primitive shapes (up to floating-point rounding, and on the side of
a contact where a test cannot decide):

- box / box: separating-axis test (15 axes);
- sphere and capsule among themselves: closest distance of their core points or segments;
- sphere or capsule / box: closest distance of the core segment to the box, in closed form (the
  squared distance is a convex piecewise quadratic in the segment parameter: the parameters where
  the segment crosses a face plane bracket its minimum to one piece, solved there);
- anything with a cylinder: GJK on the cores (cylinder, box, segment, point) with a certificate:
  a pair is called separate only when a support plane proves a gap larger than the summed radii;
  when GJK cannot decide within its iterations the pair counts as touching (never a miss);
- a mesh link: its fitted spheres (they hold the mesh's surface) first; where one touches, the
  convex hull of the mesh (its vertices as GJK's support, the same certificate) decides.

Poses are (3, 4) arrays [R | t] in metres, handed to the pair tests as 12-tuples. Shapes are centred
on their frame's origin; cylinders and capsules run along their local z axis. The hot loops allocate
nothing (only GJK, on the rare pairs that reach it, makes its simplex arrays).

What measured as fast in numba (`harvestbench speed`; see the README): stacks of poses indexed by
(stack, index) rather than views, one stack for every frame (a branch between two arrays tripled the
cost of the pose loop), plain values rather than arrays into the pair tests (an array argument costs
reference counting on every call), small pose helpers inlined.

Broadphase, two levels: the moving shapes form groups (a robot link's shapes, e.g. the spheres
fitted to its mesh, with the mesh's convex hull; the carried object), each with a bounding sphere. A uniform grid built once per
scene lists in each cell the statics whose box, grown by the largest group radius, overlaps the
cell; each group's box is tested against the boxes listed in the cell of its centre (one lookup)
and against the groups it is paired with; only a group whose box meets something has its shapes
placed, and their boxes that meet go to the exact test.
"""

from __future__ import annotations

import numpy as np
from numba import njit

BOX, SPHERE, CAPSULE, CYLINDER = 0, 1, 2, 3
#: a convex polytope given by its vertices (the hull of a mesh link): GJK's support only
HULL = 4
#: the vertices of no hull
_NO_VERTICES = np.empty((0, 3))
REVOLUTE, PRISMATIC = 1, 2
#: length of GJK's work array
WORK_SIZE = 28
#: GJK iterations before an undecided pair is called touching (converges in 3-8 on these shapes).
GJK_ITERATIONS = 40
#: GJK stops once its lower and upper distance bounds are this close [m].
GJK_TOLERANCE = 1e-9


# --------------------------------------------------------------------------- rigid transforms (3, 4)
# Stacks of (3, 4) transforms are read and written by (stack, index): taking a view of one transform
# costs a reference count in numba, which in these loops costs more than the arithmetic.
@njit(cache=True, inline="always")
def _compose(A, a, B, b, C, c):
    """C[c] = A[a] * B[b] for stacks (K, 3, 4) of rigid transforms (C[c] may not be A[a] or B[b])."""
    for i in range(3):
        a0, a1, a2 = A[a, i, 0], A[a, i, 1], A[a, i, 2]
        C[c, i, 0] = a0 * B[b, 0, 0] + a1 * B[b, 1, 0] + a2 * B[b, 2, 0]
        C[c, i, 1] = a0 * B[b, 0, 1] + a1 * B[b, 1, 1] + a2 * B[b, 2, 1]
        C[c, i, 2] = a0 * B[b, 0, 2] + a1 * B[b, 1, 2] + a2 * B[b, 2, 2]
        C[c, i, 3] = a0 * B[b, 0, 3] + a1 * B[b, 1, 3] + a2 * B[b, 2, 3] + A[a, i, 3]


@njit(cache=True, inline="always")
def _place(A, a, B, b, pure, C, c):
    """C[c] = A[a] * B[b] as `_compose`; when `pure` (B[b] only translates) the rotation is A[a]'s."""
    if not pure:
        _compose(A, a, B, b, C, c)
        return
    for i in range(3):
        a0, a1, a2 = A[a, i, 0], A[a, i, 1], A[a, i, 2]
        C[c, i, 0], C[c, i, 1], C[c, i, 2] = a0, a1, a2
        C[c, i, 3] = a0 * B[b, 0, 3] + a1 * B[b, 1, 3] + a2 * B[b, 2, 3] + A[a, i, 3]


@njit(cache=True, inline="always")
def _apply_joint(T, j, kind, axes, value):
    """T[j] = T[j] * (the joint's motion): a rotation about its unit axis by `value` [rad] or a
    translation along it by `value` [m]. Axes along x, y or z take the short way."""
    ax, ay, az = axes[j, 0], axes[j, 1], axes[j, 2]
    if kind == PRISMATIC:
        for i in range(3):
            T[j, i, 3] += value * (T[j, i, 0] * ax + T[j, i, 1] * ay + T[j, i, 2] * az)
        return
    c, s = np.cos(value), np.sin(value)
    if ax == 0.0 and ay == 0.0:  # about +-z: columns 0 and 1 turn
        s = s if az > 0.0 else -s
        for i in range(3):
            x, y = T[j, i, 0], T[j, i, 1]
            T[j, i, 0], T[j, i, 1] = c * x + s * y, c * y - s * x
        return
    if ay == 0.0 and az == 0.0:  # about +-x
        s = s if ax > 0.0 else -s
        for i in range(3):
            y, z = T[j, i, 1], T[j, i, 2]
            T[j, i, 1], T[j, i, 2] = c * y + s * z, c * z - s * y
        return
    if ax == 0.0 and az == 0.0:  # about +-y
        s = s if ay > 0.0 else -s
        for i in range(3):
            z, x = T[j, i, 2], T[j, i, 0]
            T[j, i, 2], T[j, i, 0] = c * z + s * x, c * x - s * z
        return
    t = 1.0 - c
    r00, r01, r02 = t * ax * ax + c, t * ax * ay - s * az, t * ax * az + s * ay
    r10, r11, r12 = t * ax * ay + s * az, t * ay * ay + c, t * ay * az - s * ax
    r20, r21, r22 = t * ax * az - s * ay, t * ay * az + s * ax, t * az * az + c
    for i in range(3):
        p0, p1, p2 = T[j, i, 0], T[j, i, 1], T[j, i, 2]
        T[j, i, 0] = p0 * r00 + p1 * r10 + p2 * r20
        T[j, i, 1] = p0 * r01 + p1 * r11 + p2 * r21
        T[j, i, 2] = p0 * r02 + p1 * r12 + p2 * r22


@njit(cache=True, inline="always")
def forward_kinematics(Q, n, parents, placements, placement_pure, kinds, axes, qidx, q_scale, q_offset, base, out):
    """World poses (njoints, 3, 4) of the joint frames at configuration Q[n] into `out`; index 0 is
    the URDF root at `base` (1, 3, 4); `placements` (njoints, 3, 4) place each joint in its parent,
    `placement_pure` (njoints,) marks those that only translate; joint j moves by q_offset[j] +
    q_scale[j] * Q[n, qidx[j]] (1 and 0 but for mimic joints)."""
    for i in range(3):
        for k in range(4):
            out[0, i, k] = base[0, i, k]
    for j in range(1, parents.shape[0]):
        _place(out, parents[j], placements, j, placement_pure[j], out, j)
        _apply_joint(out, j, kinds[j], axes, q_offset[j] + q_scale[j] * Q[n, qidx[j]])


# --------------------------------------------------------------------------- shape helpers
@njit(cache=True, inline="always")
def aabb_into(kinds, dims, T, m, lo, hi):
    """World axis-aligned box of shape m (kinds[m], dims[m]) at pose T[m] into lo[m], hi[m]."""
    kind = kinds[m]
    d0, d1, d2 = dims[m, 0], dims[m, 1], dims[m, 2]
    for i in range(3):
        if kind == BOX:
            r = abs(T[m, i, 0]) * d0 + abs(T[m, i, 1]) * d1 + abs(T[m, i, 2]) * d2
        elif kind == SPHERE:
            r = d0
        elif kind == CAPSULE:
            r = abs(T[m, i, 2]) * d1 + d0
        else:  # cylinder: the axis' extent plus the disc's extent perpendicular to it
            a = T[m, i, 2]
            r = abs(a) * d1 + d0 * np.sqrt(max(0.0, 1.0 - a * a))
        lo[m, i] = T[m, i, 3] - r
        hi[m, i] = T[m, i, 3] + r


@njit(cache=True)
def _point_segment_d2(px, py, pz, ax, ay, az, bx, by, bz):
    """Squared distance from point p to segment a-b."""
    dx, dy, dz = bx - ax, by - ay, bz - az
    wx, wy, wz = px - ax, py - ay, pz - az
    dd = dx * dx + dy * dy + dz * dz
    t = 0.0 if dd <= 0.0 else min(max((wx * dx + wy * dy + wz * dz) / dd, 0.0), 1.0)
    wx, wy, wz = wx - t * dx, wy - t * dy, wz - t * dz
    return wx * wx + wy * wy + wz * wz


@njit(cache=True)
def _segment_segment_d2(p1x, p1y, p1z, q1x, q1y, q1z, p2x, p2y, p2z, q2x, q2y, q2z):
    """Squared closest distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision
    Detection 5.1.9). Nearly parallel segments (sin^2 of their angle below 1e-10), where the closed
    form loses its precision, take the least endpoint-to-segment distance less the most that the
    distance can vary along the shorter segment at that angle: never more than the true distance."""
    d1x, d1y, d1z = q1x - p1x, q1y - p1y, q1z - p1z
    d2x, d2y, d2z = q2x - p2x, q2y - p2y, q2z - p2z
    rx, ry, rz = p1x - p2x, p1y - p2y, p1z - p2z
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    eps = 1e-30
    if a <= eps and e <= eps:
        s, t = 0.0, 0.0
    elif a <= eps:
        s, t = 0.0, min(max(f / e, 0.0), 1.0)
    else:
        c = d1x * rx + d1y * ry + d1z * rz
        if e <= eps:
            t, s = 0.0, min(max(-c / a, 0.0), 1.0)
        else:
            b = d1x * d2x + d1y * d2y + d1z * d2z
            denom = a * e - b * b
            if denom <= 1e-10 * a * e:  # (nearly) parallel
                d2 = min(_point_segment_d2(p1x, p1y, p1z, p2x, p2y, p2z, q2x, q2y, q2z),
                         _point_segment_d2(q1x, q1y, q1z, p2x, p2y, p2z, q2x, q2y, q2z),
                         _point_segment_d2(p2x, p2y, p2z, p1x, p1y, p1z, q1x, q1y, q1z),
                         _point_segment_d2(q2x, q2y, q2z, p1x, p1y, p1z, q1x, q1y, q1z))
                sine = np.sqrt(max(denom, 0.0) / (a * e)) + 1e-15
                d = np.sqrt(d2) - np.sqrt(min(a, e)) * sine * 2.0
                return d * d if d > 0.0 else 0.0
            s = min(max((b * f - c * e) / denom, 0.0), 1.0)
            t = (b * s + f) / e
            if t < 0.0:
                t, s = 0.0, min(max(-c / a, 0.0), 1.0)
            elif t > 1.0:
                t, s = 1.0, min(max((b - c) / a, 0.0), 1.0)
    wx = rx + d1x * s - d2x * t
    wy = ry + d1y * s - d2y * t
    wz = rz + d1z * s - d2z * t
    return wx * wx + wy * wy + wz * wz


@njit(cache=True)
def _box_excess_slope(t, px, py, pz, dx, dy, dz, hx, hy, hz):
    """Half the derivative at t of f(t) = sum_i max(0, |p_i + t d_i| - h_i)^2 (see `_segment_box_d2`)."""
    g = 0.0
    x, y, z = px + t * dx, py + t * dy, pz + t * dz
    if x > hx:
        g += (x - hx) * dx
    elif x < -hx:
        g += (x + hx) * dx
    if y > hy:
        g += (y - hy) * dy
    elif y < -hy:
        g += (y + hy) * dy
    if z > hz:
        g += (z - hz) * dz
    elif z < -hz:
        g += (z + hz) * dz
    return g


@njit(cache=True)
def _box_excess(t, px, py, pz, dx, dy, dz, hx, hy, hz):
    """f(t) = sum_i max(0, |p_i + t d_i| - h_i)^2: the squared distance of p + t d to the box."""
    ex = max(0.0, abs(px + t * dx) - hx)
    ey = max(0.0, abs(py + t * dy) - hy)
    ez = max(0.0, abs(pz + t * dz) - hz)
    return ex * ex + ey * ey + ez * ez


@njit(cache=True)
def _narrow_bracket(t, lo, hi, px, py, pz, dx, dy, dz, hx, hy, hz):
    """The bracket [lo, hi] of the minimum, narrowed by the breakpoint t when it lies inside."""
    if lo < t < hi:
        g = _box_excess_slope(t, px, py, pz, dx, dy, dz, hx, hy, hz)
        if g <= 0.0:
            lo = t
        if g >= 0.0:
            hi = t
    return lo, hi


@njit(cache=True)
def _segment_box_d2(p0x, p0y, p0z, p1x, p1y, p1z, hx, hy, hz):
    """Squared closest distance from segment p0-p1 (in the box's frame) to the box |x_i| <= h_i.

    f(t) = sum_i max(0, |p0_i + t d_i| - h_i)^2 is convex, and quadratic between the breakpoints where
    the segment crosses a face plane, so f' is continuous, non-decreasing and linear between them:
    the breakpoints bracket the root of f' to one piece, where it is found in closed form.
    """
    dx, dy, dz = p1x - p0x, p1y - p0y, p1z - p0z
    if _box_excess_slope(0.0, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz) >= 0.0:
        return _box_excess(0.0, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
    if _box_excess_slope(1.0, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz) <= 0.0:
        return _box_excess(1.0, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
    lo, hi = 0.0, 1.0
    if dx != 0.0:
        lo, hi = _narrow_bracket((-hx - p0x) / dx, lo, hi, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
        lo, hi = _narrow_bracket((hx - p0x) / dx, lo, hi, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
    if dy != 0.0:
        lo, hi = _narrow_bracket((-hy - p0y) / dy, lo, hi, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
        lo, hi = _narrow_bracket((hy - p0y) / dy, lo, hi, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
    if dz != 0.0:
        lo, hi = _narrow_bracket((-hz - p0z) / dz, lo, hi, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
        lo, hi = _narrow_bracket((hz - p0z) / dz, lo, hi, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
    g_lo = _box_excess_slope(lo, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
    g_hi = _box_excess_slope(hi, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)
    t = lo if g_hi <= g_lo else min(max(lo - g_lo * (hi - lo) / (g_hi - g_lo), lo), hi)
    return _box_excess(t, p0x, p0y, p0z, dx, dy, dz, hx, hy, hz)


@njit(cache=True)
def _boxes_overlap(A, ha, B, hb):
    """Separating-axis test (15 axes) of the box of half extents ha at pose A and the box hb at B,
    exact up to 1e-12."""
    R00 = A[0] * B[0] + A[4] * B[4] + A[8] * B[8]
    R01 = A[0] * B[1] + A[4] * B[5] + A[8] * B[9]
    R02 = A[0] * B[2] + A[4] * B[6] + A[8] * B[10]
    R10 = A[1] * B[0] + A[5] * B[4] + A[9] * B[8]
    R11 = A[1] * B[1] + A[5] * B[5] + A[9] * B[9]
    R12 = A[1] * B[2] + A[5] * B[6] + A[9] * B[10]
    R20 = A[2] * B[0] + A[6] * B[4] + A[10] * B[8]
    R21 = A[2] * B[1] + A[6] * B[5] + A[10] * B[9]
    R22 = A[2] * B[2] + A[6] * B[6] + A[10] * B[10]
    eps = 1e-12
    A00, A01, A02 = abs(R00) + eps, abs(R01) + eps, abs(R02) + eps
    A10, A11, A12 = abs(R10) + eps, abs(R11) + eps, abs(R12) + eps
    A20, A21, A22 = abs(R20) + eps, abs(R21) + eps, abs(R22) + eps
    dx, dy, dz = B[3] - A[3], B[7] - A[7], B[11] - A[11]
    t0 = dx * A[0] + dy * A[4] + dz * A[8]
    t1 = dx * A[1] + dy * A[5] + dz * A[9]
    t2 = dx * A[2] + dy * A[6] + dz * A[10]
    a0, a1, a2 = ha
    b0, b1, b2 = hb
    if abs(t0) > a0 + b0 * A00 + b1 * A01 + b2 * A02:
        return False
    if abs(t1) > a1 + b0 * A10 + b1 * A11 + b2 * A12:
        return False
    if abs(t2) > a2 + b0 * A20 + b1 * A21 + b2 * A22:
        return False
    if abs(t0 * R00 + t1 * R10 + t2 * R20) > a0 * A00 + a1 * A10 + a2 * A20 + b0:
        return False
    if abs(t0 * R01 + t1 * R11 + t2 * R21) > a0 * A01 + a1 * A11 + a2 * A21 + b1:
        return False
    if abs(t0 * R02 + t1 * R12 + t2 * R22) > a0 * A02 + a1 * A12 + a2 * A22 + b2:
        return False
    if abs(t2 * R10 - t1 * R20) > a1 * A20 + a2 * A10 + b1 * A02 + b2 * A01:
        return False
    if abs(t2 * R11 - t1 * R21) > a1 * A21 + a2 * A11 + b0 * A02 + b2 * A00:
        return False
    if abs(t2 * R12 - t1 * R22) > a1 * A22 + a2 * A12 + b0 * A01 + b1 * A00:
        return False
    if abs(t0 * R20 - t2 * R00) > a0 * A20 + a2 * A00 + b1 * A12 + b2 * A11:
        return False
    if abs(t0 * R21 - t2 * R01) > a0 * A21 + a2 * A01 + b0 * A12 + b2 * A10:
        return False
    if abs(t0 * R22 - t2 * R02) > a0 * A22 + a2 * A02 + b0 * A11 + b1 * A10:
        return False
    if abs(t1 * R00 - t0 * R10) > a0 * A10 + a1 * A00 + b1 * A22 + b2 * A21:
        return False
    if abs(t1 * R01 - t0 * R11) > a0 * A11 + a1 * A01 + b0 * A22 + b2 * A20:
        return False
    if abs(t1 * R02 - t0 * R12) > a0 * A12 + a1 * A02 + b0 * A21 + b1 * A20:
        return False
    return True


# --------------------------------------------------------------------------- GJK on the cores
@njit(cache=True)
def _core_support(kind, P, D, dx, dy, dz):
    """Support point (x, y, z) in world direction d of a shape's core (box; the point of a sphere; the
    segment of a capsule; the cylinder itself) of dims D at pose P."""
    l0 = dx * P[0] + dy * P[4] + dz * P[8]
    l1 = dx * P[1] + dy * P[5] + dz * P[9]
    l2 = dx * P[2] + dy * P[6] + dz * P[10]
    s0, s1, s2 = 0.0, 0.0, 0.0
    if kind == BOX:
        s0 = D[0] if l0 >= 0.0 else -D[0]
        s1 = D[1] if l1 >= 0.0 else -D[1]
        s2 = D[2] if l2 >= 0.0 else -D[2]
    elif kind == CAPSULE:
        s2 = D[1] if l2 >= 0.0 else -D[1]
    elif kind == CYLINDER:
        s2 = D[1] if l2 >= 0.0 else -D[1]
        n = np.sqrt(l0 * l0 + l1 * l1)
        if n > 1e-300:
            s0, s1 = D[0] * l0 / n, D[0] * l1 / n
    return (P[3] + P[0] * s0 + P[1] * s1 + P[2] * s2, P[7] + P[4] * s0 + P[5] * s1 + P[6] * s2,
            P[11] + P[8] * s0 + P[9] * s1 + P[10] * s2)


@njit(cache=True)
def _closest_on_simplex(W, k, v, lam, T3, vv, keep):
    """Closest point to the origin of the simplex W[:k] (k = 1..4) into v; reduces W (in place) to
    the smallest sub-simplex that holds it and returns its size, or 0 when the origin is inside a
    tetrahedron. `lam` (4,), `T3`, `keep` (3, 3) and `vv` (3,) are work arrays."""
    if k == 1:
        v[0], v[1], v[2] = W[0, 0], W[0, 1], W[0, 2]
        return 1
    if k == 2:
        ax, ay, az = W[0, 0], W[0, 1], W[0, 2]
        ex, ey, ez = W[1, 0] - ax, W[1, 1] - ay, W[1, 2] - az
        ee = ex * ex + ey * ey + ez * ez
        t = -(ax * ex + ay * ey + az * ez) / ee if ee > 0.0 else 0.0
        if t <= 0.0:
            v[0], v[1], v[2] = ax, ay, az
            return 1
        if t >= 1.0:
            W[0, 0], W[0, 1], W[0, 2] = W[1, 0], W[1, 1], W[1, 2]
            v[0], v[1], v[2] = W[0, 0], W[0, 1], W[0, 2]
            return 1
        v[0], v[1], v[2] = ax + t * ex, ay + t * ey, az + t * ez
        return 2
    if k == 3:
        return _closest_on_triangle(W, v)
    # tetrahedron: the origin inside (on the inner side of all four faces), or the closest face
    best, best_k = 1e300, -1
    faces = ((0, 1, 2, 3), (0, 1, 3, 2), (0, 2, 3, 1), (1, 2, 3, 0))
    inside = True
    for f in range(4):
        i0, i1, i2, io = faces[f]
        ux, uy, uz = W[i1, 0] - W[i0, 0], W[i1, 1] - W[i0, 1], W[i1, 2] - W[i0, 2]
        wx, wy, wz = W[i2, 0] - W[i0, 0], W[i2, 1] - W[i0, 1], W[i2, 2] - W[i0, 2]
        nx, ny, nz = uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx
        side_o = -(nx * W[i0, 0] + ny * W[i0, 1] + nz * W[i0, 2])
        side_p = nx * (W[io, 0] - W[i0, 0]) + ny * (W[io, 1] - W[i0, 1]) + nz * (W[io, 2] - W[i0, 2])
        if side_o * side_p < 0.0:  # the origin is beyond this face
            inside = False
            lam[f] = 1.0
        else:
            lam[f] = 0.0
    if inside:
        return 0
    for f in range(4):
        if lam[f] == 0.0:
            continue
        i0, i1, i2, _ = faces[f]
        for c in range(3):
            T3[0, c], T3[1, c], T3[2, c] = W[i0, c], W[i1, c], W[i2, c]
        m = _closest_on_triangle(T3, vv)
        d = vv[0] * vv[0] + vv[1] * vv[1] + vv[2] * vv[2]
        if d < best:
            best, best_k = d, m
            v[0], v[1], v[2] = vv[0], vv[1], vv[2]
            for r in range(m):
                keep[r, 0], keep[r, 1], keep[r, 2] = T3[r, 0], T3[r, 1], T3[r, 2]
    for r in range(best_k):
        W[r, 0], W[r, 1], W[r, 2] = keep[r, 0], keep[r, 1], keep[r, 2]
    return best_k


@njit(cache=True)
def _closest_on_triangle(W, v):
    """Closest point to the origin of triangle W[0..2] (Ericson 5.1.5, Voronoi regions) into v;
    reduces W to the active vertices and returns their number."""
    ax, ay, az = W[0, 0], W[0, 1], W[0, 2]
    abx, aby, abz = W[1, 0] - ax, W[1, 1] - ay, W[1, 2] - az
    acx, acy, acz = W[2, 0] - ax, W[2, 1] - ay, W[2, 2] - az
    apx, apy, apz = -ax, -ay, -az
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        v[0], v[1], v[2] = ax, ay, az
        return 1
    bx, by, bz = W[1, 0], W[1, 1], W[1, 2]
    bpx, bpy, bpz = -bx, -by, -bz
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:
        W[0, 0], W[0, 1], W[0, 2] = bx, by, bz
        v[0], v[1], v[2] = bx, by, bz
        return 1
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        t = d1 / (d1 - d3)
        v[0], v[1], v[2] = ax + t * abx, ay + t * aby, az + t * abz
        return 2  # edge a-b: W[0], W[1] as they are
    cx, cy, cz = W[2, 0], W[2, 1], W[2, 2]
    cpx, cpy, cpz = -cx, -cy, -cz
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0.0 and d5 <= d6:
        W[0, 0], W[0, 1], W[0, 2] = cx, cy, cz
        v[0], v[1], v[2] = cx, cy, cz
        return 1
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        t = d2 / (d2 - d6)
        W[1, 0], W[1, 1], W[1, 2] = cx, cy, cz  # edge a-c
        v[0], v[1], v[2] = ax + t * acx, ay + t * acy, az + t * acz
        return 2
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        t = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        W[0, 0], W[0, 1], W[0, 2] = bx, by, bz  # edge b-c
        W[1, 0], W[1, 1], W[1, 2] = cx, cy, cz
        v[0], v[1], v[2] = bx + t * (cx - bx), by + t * (cy - by), bz + t * (cz - bz)
        return 2
    denom = 1.0 / (va + vb + vc)
    s, t = vb * denom, vc * denom
    v[0], v[1], v[2] = ax + abx * s + acx * t, ay + aby * s + acy * t, az + abz * s + acz * t
    return 3


@njit(cache=True)
def _support(kind, P, D, V, v0, v1, dx, dy, dz):
    """`_core_support`, and for a HULL the vertex V[v0:v1] (in the frame of pose P) farthest along d."""
    if kind != HULL:
        return _core_support(kind, P, D, dx, dy, dz)
    l0 = dx * P[0] + dy * P[4] + dz * P[8]
    l1 = dx * P[1] + dy * P[5] + dz * P[9]
    l2 = dx * P[2] + dy * P[6] + dz * P[10]
    best, k = -np.inf, v0
    for i in range(v0, v1):
        h = l0 * V[i, 0] + l1 * V[i, 1] + l2 * V[i, 2]
        if h > best:
            best, k = h, i
    s0, s1, s2 = V[k, 0], V[k, 1], V[k, 2]
    return (P[3] + P[0] * s0 + P[1] * s1 + P[2] * s2, P[7] + P[4] * s0 + P[5] * s1 + P[6] * s2,
            P[11] + P[8] * s0 + P[9] * s1 + P[10] * s2)


@njit(cache=True)
def _gjk_touch(kind_a, Pa, Da, Va, a0, a1, kind_b, Pb, Db, Vb, b0, b1, reach):
    """Whether the cores of two shapes are within `reach` (their summed radii) of each other; a HULL
    is the polytope of the vertices Va[a0:a1] (Vb[b0:b1]) in the frame of its pose.

    GJK on the Minkowski difference A - B: a support plane whose offset exceeds `reach` proves a gap
    (separate); a simplex point within `reach` of the origin proves a contact. Undecided after
    `GJK_ITERATIONS` or converged without a proof of a gap: touching.
    """
    W = np.empty((4, 3))
    work = np.empty(WORK_SIZE)
    v, lam, point = work[0:3], work[3:7], work[7:10]
    T3 = work[10:19].reshape((3, 3))
    keep = work[19:28].reshape((3, 3))
    vx, vy, vz = Pa[3] - Pb[3], Pa[7] - Pb[7], Pa[11] - Pb[11]
    if vx * vx + vy * vy + vz * vz < 1e-24:
        vx = 1e-12
    k = 0
    reach2 = reach * reach
    for _ in range(GJK_ITERATIONS):
        ax, ay, az = _support(kind_a, Pa, Da, Va, a0, a1, -vx, -vy, -vz)
        bx, by, bz = _support(kind_b, Pb, Db, Vb, b0, b1, vx, vy, vz)
        wx, wy, wz = ax - bx, ay - by, az - bz
        vw = vx * wx + vy * wy + vz * wz
        vv = vx * vx + vy * vy + vz * vz
        if vw > 0.0 and vw * vw > reach2 * vv:
            return False  # every point of A - B is farther than `reach` along v: a certified gap
        if vv - vw <= GJK_TOLERANCE * GJK_TOLERANCE or vv - vw <= 1e-12 * vv:
            return True  # converged without a certified gap: within `reach` up to the tolerance
        W[k, 0], W[k, 1], W[k, 2] = wx, wy, wz
        k = _closest_on_simplex(W, k + 1, v, lam, T3, point, keep)
        if k == 0:
            return True  # the origin lies inside the difference: the cores overlap
        vx, vy, vz = v[0], v[1], v[2]
        if vx * vx + vy * vy + vz * vz <= reach2:
            return True
    return True


# --------------------------------------------------------------------------- the exact pair test
# Poses are passed as 12-tuples (r00, r01, r02, tx, r10, r11, r12, ty, r20, r21, r22, tz) and dims as
# 3-tuples: plain values, so the pair tests touch no array (and no reference count) in the hot loop.
@njit(cache=True)
def pose_of(T, i):
    """Pose i of a stack T (K, 3, 4) as a 12-tuple, row by row."""
    return (T[i, 0, 0], T[i, 0, 1], T[i, 0, 2], T[i, 0, 3], T[i, 1, 0], T[i, 1, 1], T[i, 1, 2], T[i, 1, 3],
            T[i, 2, 0], T[i, 2, 1], T[i, 2, 2], T[i, 2, 3])


@njit(cache=True)
def dims_of(D, i):
    """Dims i of D (K, 3) as a 3-tuple."""
    return (D[i, 0], D[i, 1], D[i, 2])


@njit(cache=True)
def _rounded_segment_box_touch(Ps, r, h, Pb, hb):
    """Whether the segment of half length h along the z axis of pose Ps, grown by radius r, touches the
    box of half extents hb at pose Pb."""
    dx, dy, dz = Ps[3] - Pb[3], Ps[7] - Pb[7], Ps[11] - Pb[11]  # the segment's centre and half axis
    cx = dx * Pb[0] + dy * Pb[4] + dz * Pb[8]                     # in the box's frame
    cy = dx * Pb[1] + dy * Pb[5] + dz * Pb[9]
    cz = dx * Pb[2] + dy * Pb[6] + dz * Pb[10]
    ux, uy, uz = Ps[2] * h, Ps[6] * h, Ps[10] * h
    ax = ux * Pb[0] + uy * Pb[4] + uz * Pb[8]
    ay = ux * Pb[1] + uy * Pb[5] + uz * Pb[9]
    az = ux * Pb[2] + uy * Pb[6] + uz * Pb[10]
    return _segment_box_d2(cx - ax, cy - ay, cz - az, cx + ax, cy + ay, cz + az, hb[0], hb[1], hb[2]) <= r * r


@njit(cache=True)
def _round_touch(kind_a, Pa, Da, ra, ha, kind_b, Pb, Db, rb, hb):
    """Whether two rounded cores touch: a BOX core (half extents D, radius 0) or a segment core of half
    length h along its local z (a point when h = 0) grown by radius r."""
    if kind_a == BOX and kind_b == BOX:
        return _boxes_overlap(Pa, Da, Pb, Db)
    if kind_b == BOX:
        return _rounded_segment_box_touch(Pa, ra, ha, Pb, Db)
    if kind_a == BOX:
        return _rounded_segment_box_touch(Pb, rb, hb, Pa, Da)
    d2 = _segment_segment_d2(Pa[3] - Pa[2] * ha, Pa[7] - Pa[6] * ha, Pa[11] - Pa[10] * ha,
                             Pa[3] + Pa[2] * ha, Pa[7] + Pa[6] * ha, Pa[11] + Pa[10] * ha,
                             Pb[3] - Pb[2] * hb, Pb[7] - Pb[6] * hb, Pb[11] - Pb[10] * hb,
                             Pb[3] + Pb[2] * hb, Pb[7] + Pb[6] * hb, Pb[11] + Pb[10] * hb)
    r = ra + rb
    return d2 <= r * r


@njit(cache=True)
def _rounding(kind, D, inner):
    """(radius, half length) of a shape of dims D as a rounded segment core: sphere (r, 0), capsule
    (r, h); a cylinder (r, h) as the capsule around it, or (`inner`) the largest capsule inside it;
    a box (0, 0) (its core is itself)."""
    if kind == BOX:
        return 0.0, 0.0
    if kind == SPHERE:
        return D[0], 0.0
    if kind == CAPSULE or not inner:
        return D[0], D[1]
    r = min(D[0], D[1])
    return r, D[1] - r


@njit(cache=True)
def shapes_touch(kind_a, Pa, Da, kind_b, Pb, Db):
    """Whether shape a (kind_a, dims Da, pose Pa) and shape b overlap. Poses are 12-tuples (`pose_of`),
    dims 3-tuples: BOX half extents; SPHERE (radius); CAPSULE and CYLINDER (radius, half length).

    A pair with a cylinder is first tried with each cylinder replaced by the capsule around it (no
    contact: separate) and by the largest capsule inside it (contact: touching), both in closed form;
    only a pair that lies between the two goes to GJK.
    """
    core_a = BOX if kind_a == BOX else CAPSULE
    core_b = BOX if kind_b == BOX else CAPSULE
    ra, ha = _rounding(kind_a, Da, False)
    rb, hb = _rounding(kind_b, Db, False)
    if not _round_touch(core_a, Pa, Da, ra, ha, core_b, Pb, Db, rb, hb):
        return False
    if kind_a != CYLINDER and kind_b != CYLINDER:
        return True  # the closed form was exact
    ra, ha = _rounding(kind_a, Da, True)
    rb, hb = _rounding(kind_b, Db, True)
    if _round_touch(core_a, Pa, Da, ra, ha, core_b, Pb, Db, rb, hb):
        return True
    reach = (0.0 if kind_a == BOX or kind_a == CYLINDER else Da[0]) + (0.0 if kind_b == BOX or kind_b == CYLINDER else Db[0])
    return _gjk_touch(kind_a, Pa, Da, _NO_VERTICES, 0, 0, kind_b, Pb, Db, _NO_VERTICES, 0, 0, reach)


# --------------------------------------------------------------------------- configurations
# --------------------------------------------------------------------------- the packed world
# The world travels as two flat arrays (floats F, integers I): handing numba a tuple of its 32 arrays
# costs about 4 microseconds a call, two arrays about 1, and OMPL calls once per state or motion.
#: the counts of `_fast.WORLD_SIZES` and `_fast.WORLD_FIELDS` (`_fast` checks them): I[:WORLD_SIZE_COUNT]
#: are the sizes, the next WORLD_FIELD_COUNT entries the fields' offsets
WORLD_SIZE_COUNT, WORLD_FIELD_COUNT = 9, 32


@njit(cache=True)
def unpack_world(F, I):
    """The world's arrays as views into F (float64) and I (int64), in the order and shapes of
    `_fast.WORLD_FIELDS` (the offsets are I's, written by `_fast.pack_world`; a test packs and unpacks
    every field): (lower, upper, parents, placements, placement_pure, kinds, axes, qidx, base, m_kind,
    m_dims, m_joint, m_local, m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, grid, grid_dims, cell_start,
    cell_items, pairs, group_start, g_joint, g_center, g_radius, g_hull, h_vertices, q_scale, q_offset).
    The moving shapes form groups (group g: shapes group_start[g] to group_start[g + 1] - 1, one robot
    geometry or the carried object) with a bounding sphere each (centre g_center in the frame of joint
    g_joint, radius g_radius), and `pairs` are pairs of groups. A mesh link's group also has the convex
    hull of its mesh, vertices h_vertices[g_hull[g]:g_hull[g + 1]] in the joint's frame (none for
    primitive groups). Joint j moves by q_offset[j] + q_scale[j] * q[qidx[j]] (a mimic joint follows
    the value it mimics)."""
    dof, J, M, S, P, C, E, G, H = I[0], I[1], I[2], I[3], I[4], I[5], I[6], I[7], I[8]
    o = I[WORLD_SIZE_COUNT:WORLD_SIZE_COUNT + WORLD_FIELD_COUNT]
    return (F[o[0]:o[0] + dof], F[o[1]:o[1] + dof], I[o[2]:o[2] + J], F[o[3]:o[3] + 12 * J].reshape((J, 3, 4)),
            I[o[4]:o[4] + J], I[o[5]:o[5] + J], F[o[6]:o[6] + 3 * J].reshape((J, 3)), I[o[7]:o[7] + J],
            F[o[8]:o[8] + 12].reshape((1, 3, 4)), I[o[9]:o[9] + M], F[o[10]:o[10] + 3 * M].reshape((M, 3)),
            I[o[11]:o[11] + M], F[o[12]:o[12] + 12 * M].reshape((M, 3, 4)), I[o[13]:o[13] + M], I[o[14]:o[14] + S],
            F[o[15]:o[15] + 3 * S].reshape((S, 3)), F[o[16]:o[16] + 12 * S].reshape((S, 3, 4)),
            F[o[17]:o[17] + 3 * S].reshape((S, 3)), F[o[18]:o[18] + 3 * S].reshape((S, 3)), F[o[19]:o[19] + 4],
            I[o[20]:o[20] + 3], I[o[21]:o[21] + C + 1], I[o[22]:o[22] + E], I[o[23]:o[23] + 2 * P].reshape((P, 2)),
            I[o[24]:o[24] + G + 1], I[o[25]:o[25] + G], F[o[26]:o[26] + 3 * G].reshape((G, 3)), F[o[27]:o[27] + G],
            I[o[28]:o[28] + G + 1], F[o[29]:o[29] + 3 * H].reshape((H, 3)), F[o[30]:o[30] + J], F[o[31]:o[31] + J])


@njit(cache=True)
def _validity(Q, stop_at_first, out, world):
    """Validity of every row of Q (N, dof) into out (N,); returns the rows evaluated (with
    `stop_at_first`, up to and with the first invalid one). The one loop over states: every entry
    point builds its states and calls this once (a call per state would cost more than the state).

    `world` (`unpack_world`): joint limits (dof,) lower and upper; the kinematic tree
    (parents, placements (J, 3, 4), placement_pure, kinds, axes, qidx, base (1, 3, 4)); the moving
    shapes (kinds, dims, joints, placements (M, 3, 4), pure); the static shapes (kinds, dims, poses,
    boxes lo and hi (S, 3)), their grid (`_fast.static_grid`: origin and cell size [m], cells per
    axis, each cell's statics as cell_start (C + 1,) into cell_items (E,)) and the checked
    self-collision pairs (P, 2).
    """
    return validity_into(Q, stop_at_first, out, world, work_arrays(world))


@njit(cache=True)
def work_arrays(world):
    """The work arrays of `validity_into` for `world`: joint frames (J, 3, 4), shape poses (M, 3, 4),
    shape boxes lo and hi (M, 3), group boxes lo and hi (G, 3), whether each group is placed (G,),
    two lists of shape indices (as long as the largest group)."""
    joints, shapes, group_start = world[2].shape[0], world[9].shape[0], world[24]
    groups = group_start.shape[0] - 1
    largest = 1
    for g in range(groups):
        largest = max(largest, group_start[g + 1] - group_start[g])
    return (np.empty((joints, 3, 4)), np.empty((shapes, 3, 4)), np.empty((shapes, 3)), np.empty((shapes, 3)),
            np.empty((groups, 3)), np.empty((groups, 3)), np.zeros(groups, dtype=np.bool_),
            np.empty(largest, dtype=np.int64), np.empty(largest, dtype=np.int64))


@njit(cache=True, inline="always")
def _members_meeting(group_start, g, other, m_lo, m_hi, g_lo, g_hi, out):
    """The shapes of group g whose boxes meet group `other`'s box, into out; returns how many."""
    count = 0
    for m in range(group_start[g], group_start[g + 1]):
        if (m_lo[m, 0] > g_hi[other, 0] or m_hi[m, 0] < g_lo[other, 0] or m_lo[m, 1] > g_hi[other, 1]
                or m_hi[m, 1] < g_lo[other, 1] or m_lo[m, 2] > g_hi[other, 2] or m_hi[m, 2] < g_lo[other, 2]):
            continue
        out[count] = m
        count += 1
    return count


@njit(cache=True, inline="always")
def _place_group(g, group_start, joints, m_joint, m_local, m_pure, m_kind, m_dims, poses, m_lo, m_hi):
    """The world poses and boxes of group g's shapes."""
    for m in range(group_start[g], group_start[g + 1]):
        _place(joints, m_joint[m], m_local, m, m_pure[m], poses, m)
        aabb_into(m_kind, m_dims, poses, m, m_lo, m_hi)


@njit(cache=True)
def _hull_touch(joints, j, V, v0, v1, kind, P, D):
    """Whether the convex hull of V[v0:v1] (in the frame of joint j) touches the shape kind (pose P,
    dims D): GJK against the shape's core within its radius."""
    reach = 0.0 if kind == BOX or kind == CYLINDER else D[0]
    return _gjk_touch(HULL, pose_of(joints, j), (0.0, 0.0, 0.0), V, v0, v1, kind, P, D, _NO_VERTICES, 0, 0, reach)


@njit(cache=True)
def _groups_touch(ga, a, gb, b, joints, g_joint, g_hull, V, m_kind, poses, m_dims):
    """Whether groups ga and gb touch, given that their shapes a and b do: exact for primitives; a mesh
    link's convex hull (vertices V[g_hull[g]:g_hull[g + 1]]) against the other group's hull or shape."""
    hull_a, hull_b = g_hull[ga + 1] > g_hull[ga], g_hull[gb + 1] > g_hull[gb]
    if hull_a and hull_b:
        return _gjk_touch(HULL, pose_of(joints, g_joint[ga]), (0.0, 0.0, 0.0), V, g_hull[ga], g_hull[ga + 1],
                          HULL, pose_of(joints, g_joint[gb]), (0.0, 0.0, 0.0), V, g_hull[gb], g_hull[gb + 1], 0.0)
    if hull_a:
        return _hull_touch(joints, g_joint[ga], V, g_hull[ga], g_hull[ga + 1], m_kind[b], pose_of(poses, b),
                           dims_of(m_dims, b))
    if hull_b:
        return _hull_touch(joints, g_joint[gb], V, g_hull[gb], g_hull[gb + 1], m_kind[a], pose_of(poses, a),
                           dims_of(m_dims, a))
    return True


@njit(cache=True, inline="always")
def _groups_valid(m_kind, m_dims, m_joint, m_local, m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, grid, grid_dims,
                  cell_start, cell_items, pairs, group_start, g_joint, g_center, g_radius, g_hull, h_vertices,
                  joints, poses, m_lo, m_hi, g_lo, g_hi, placed, near_a, near_b):
    """Whether a state whose joint frames are in `joints` is free, its links groups of shapes (mesh
    links as spheres): each group's bounding sphere as a box first, against the statics of its grid
    cell and the paired groups; only a group whose box meets something gets its shapes placed, and
    only their boxes that meet go to the exact test (a mesh link's convex hull decides where one of
    its spheres touches)."""
    per_cell = 1.0 / grid[3]
    n_groups = group_start.shape[0] - 1
    for g in range(n_groups):
        j, r = g_joint[g], g_radius[g]
        for i in range(3):
            c = (joints[j, i, 0] * g_center[g, 0] + joints[j, i, 1] * g_center[g, 1]
                 + joints[j, i, 2] * g_center[g, 2] + joints[j, i, 3])
            g_lo[g, i], g_hi[g, i] = c - r, c + r
        placed[g] = False
    for g in range(n_groups):
        fx = (0.5 * (g_lo[g, 0] + g_hi[g, 0]) - grid[0]) * per_cell
        fy = (0.5 * (g_lo[g, 1] + g_hi[g, 1]) - grid[1]) * per_cell
        fz = (0.5 * (g_lo[g, 2] + g_hi[g, 2]) - grid[2]) * per_cell
        if not (0.0 <= fx < grid_dims[0] and 0.0 <= fy < grid_dims[1] and 0.0 <= fz < grid_dims[2]):
            continue  # out of every static's reach
        cell = (int(fx) * grid_dims[1] + int(fy)) * grid_dims[2] + int(fz)
        for e in range(cell_start[cell], cell_start[cell + 1]):
            s = cell_items[e]
            if (g_lo[g, 0] > s_hi[s, 0] or g_hi[g, 0] < s_lo[s, 0] or g_lo[g, 1] > s_hi[s, 1]
                    or g_hi[g, 1] < s_lo[s, 1] or g_lo[g, 2] > s_hi[s, 2] or g_hi[g, 2] < s_lo[s, 2]):
                continue
            if not placed[g]:
                _place_group(g, group_start, joints, m_joint, m_local, m_pure, m_kind, m_dims, poses, m_lo, m_hi)
                placed[g] = True
            for m in range(group_start[g], group_start[g + 1]):
                if (m_lo[m, 0] > s_hi[s, 0] or m_hi[m, 0] < s_lo[s, 0] or m_lo[m, 1] > s_hi[s, 1]
                        or m_hi[m, 1] < s_lo[s, 1] or m_lo[m, 2] > s_hi[s, 2] or m_hi[m, 2] < s_lo[s, 2]):
                    continue
                if shapes_touch(m_kind[m], pose_of(poses, m), dims_of(m_dims, m), s_kind[s], pose_of(s_pose, s),
                                dims_of(s_dims, s)):
                    if g_hull[g + 1] <= g_hull[g] or _hull_touch(joints, g_joint[g], h_vertices, g_hull[g],
                                                                  g_hull[g + 1], s_kind[s], pose_of(s_pose, s),
                                                                  dims_of(s_dims, s)):
                        return False
                    break  # the link's hull is clear of this static: its other spheres need not be tried
    for k in range(pairs.shape[0]):
        ga, gb = pairs[k, 0], pairs[k, 1]
        if (g_lo[ga, 0] > g_hi[gb, 0] or g_hi[ga, 0] < g_lo[gb, 0] or g_lo[ga, 1] > g_hi[gb, 1]
                or g_hi[ga, 1] < g_lo[gb, 1] or g_lo[ga, 2] > g_hi[gb, 2] or g_hi[ga, 2] < g_lo[gb, 2]):
            continue
        for g in (ga, gb):
            if not placed[g]:
                _place_group(g, group_start, joints, m_joint, m_local, m_pure, m_kind, m_dims, poses, m_lo, m_hi)
                placed[g] = True
        # only the shapes of each group whose boxes meet the other group's box
        na = _members_meeting(group_start, ga, gb, m_lo, m_hi, g_lo, g_hi, near_a)
        nb = _members_meeting(group_start, gb, ga, m_lo, m_hi, g_lo, g_hi, near_b)
        decided = False
        for ka in range(na):
            if decided:
                break
            a = near_a[ka]
            for kb in range(nb):
                b = near_b[kb]
                if (m_lo[a, 0] > m_hi[b, 0] or m_hi[a, 0] < m_lo[b, 0] or m_lo[a, 1] > m_hi[b, 1]
                        or m_hi[a, 1] < m_lo[b, 1] or m_lo[a, 2] > m_hi[b, 2] or m_hi[a, 2] < m_lo[b, 2]):
                    continue
                if shapes_touch(m_kind[a], pose_of(poses, a), dims_of(m_dims, a), m_kind[b], pose_of(poses, b),
                                dims_of(m_dims, b)):
                    # two shapes touch; where a group is a mesh link, its convex hull decides the pair
                    if _groups_touch(ga, a, gb, b, joints, g_joint, g_hull, h_vertices, m_kind, poses, m_dims):
                        return False
                    decided = True  # this pair of groups is clear
                    break
    return True


@njit(cache=True)
def validity_into(Q, stop_at_first, out, world, work):
    """`_validity` with its work arrays (`work_arrays`) given: compiled planners that check many
    small batches allocate them once.

    Each state: its joint limits, forward kinematics; where every group is one shape, each shape's box
    against the statics listed in the grid cell of its centre and the checked pairs, then the exact
    tests (the flat loop: fastest for primitive robots; written out here, with its box tests, because
    as a function of its own, or with an overlap helper, it measured 5-60 % slower in numba 0.68: the
    array arguments of a call cost reference counting in every state, inlined or not); otherwise
    `_groups_valid`, the two-level loop."""
    (lower, upper, parents, placements, placement_pure, kinds, axes, qidx, base, m_kind, m_dims, m_joint, m_local,
     m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, grid, grid_dims, cell_start, cell_items, pairs, group_start,
     g_joint, g_center, g_radius, g_hull, h_vertices, q_scale, q_offset) = world
    joints, poses, m_lo, m_hi, g_lo, g_hi, placed, near_a, near_b = work
    dof, n_groups = Q.shape[1], group_start.shape[0] - 1
    gx, gy, gz, per_cell = grid[0], grid[1], grid[2], 1.0 / grid[3]
    nx, ny, nz = grid_dims[0], grid_dims[1], grid_dims[2]
    for n in range(Q.shape[0]):
        valid = True
        for i in range(dof):
            if not (lower[i] <= Q[n, i] <= upper[i]):  # NaN is outside too
                valid = False
                break
        if valid and n_groups == m_kind.shape[0]:  # one shape a group (primitive robots): the flat loop
            forward_kinematics(Q, n, parents, placements, placement_pure, kinds, axes, qidx, q_scale, q_offset, base,
                               joints)
            for m in range(m_kind.shape[0]):
                _place(joints, m_joint[m], m_local, m, m_pure[m], poses, m)
                aabb_into(m_kind, m_dims, poses, m, m_lo, m_hi)
            for m in range(m_kind.shape[0]):
                if not valid:
                    break
                fx = (0.5 * (m_lo[m, 0] + m_hi[m, 0]) - gx) * per_cell
                fy = (0.5 * (m_lo[m, 1] + m_hi[m, 1]) - gy) * per_cell
                fz = (0.5 * (m_lo[m, 2] + m_hi[m, 2]) - gz) * per_cell
                if not (0.0 <= fx < nx and 0.0 <= fy < ny and 0.0 <= fz < nz):
                    continue  # out of every static's reach
                cell = (int(fx) * ny + int(fy)) * nz + int(fz)
                for e in range(cell_start[cell], cell_start[cell + 1]):
                    s = cell_items[e]
                    if (m_lo[m, 0] > s_hi[s, 0] or m_hi[m, 0] < s_lo[s, 0] or m_lo[m, 1] > s_hi[s, 1]
                            or m_hi[m, 1] < s_lo[s, 1] or m_lo[m, 2] > s_hi[s, 2] or m_hi[m, 2] < s_lo[s, 2]):
                        continue
                    if shapes_touch(m_kind[m], pose_of(poses, m), dims_of(m_dims, m), s_kind[s], pose_of(s_pose, s),
                                    dims_of(s_dims, s)):
                        valid = False
                        break
            for k in range(pairs.shape[0]):
                if not valid:
                    break
                a, b = pairs[k, 0], pairs[k, 1]
                if (m_lo[a, 0] > m_hi[b, 0] or m_hi[a, 0] < m_lo[b, 0] or m_lo[a, 1] > m_hi[b, 1]
                        or m_hi[a, 1] < m_lo[b, 1] or m_lo[a, 2] > m_hi[b, 2] or m_hi[a, 2] < m_lo[b, 2]):
                    continue
                if shapes_touch(m_kind[a], pose_of(poses, a), dims_of(m_dims, a), m_kind[b], pose_of(poses, b),
                                dims_of(m_dims, b)):
                    valid = False
        elif valid:  # groups of shapes (mesh links as spheres): the two-level loop
            forward_kinematics(Q, n, parents, placements, placement_pure, kinds, axes, qidx, q_scale, q_offset, base,
                               joints)
            valid = _groups_valid(m_kind, m_dims, m_joint, m_local, m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, grid,
                                  grid_dims, cell_start, cell_items, pairs, group_start, g_joint, g_center, g_radius,
                                  g_hull, h_vertices, joints, poses, m_lo, m_hi, g_lo, g_hi, placed, near_a, near_b)
        out[n] = valid
        if stop_at_first and not valid:
            return n + 1
    return Q.shape[0]


@njit(cache=True)
def check_states(Q, stop_at_first, out, F, I):
    """Validity of every row of Q (N, dof) into `out` (N,) in the world (F, I); returns how many rows were
    evaluated (with `stop_at_first`, evaluation ends at the first invalid row)."""
    return _validity(Q, stop_at_first, out, unpack_world(F, I))


@njit(cache=True)
def check_state(q, F, I):
    """Whether the configuration q (dof,) is valid (one state evaluated)."""
    Q = q.reshape((1, q.shape[0]))
    out = np.empty(1, dtype=np.bool_)
    _validity(Q, True, out, unpack_world(F, I))
    return out[0]


@njit(cache=True)
def joint_frames(Q, F, I):
    """World poses (N, J, 3, 4) of the joint frames at every configuration of Q (N, dof)."""
    world = unpack_world(F, I)
    parents, placements, placement_pure, kinds, axes, qidx, base = world[2:9]
    q_scale, q_offset = world[30], world[31]
    out = np.empty((Q.shape[0], parents.shape[0], 3, 4))
    for n in range(Q.shape[0]):
        forward_kinematics(Q, n, parents, placements, placement_pure, kinds, axes, qidx, q_scale, q_offset, base,
                           out[n])
    return out


@njit(cache=True)
def bisection_order(n, skip_end, out):
    """The step indices 1..n of a motion in the order end, middle, quarters, ... into out; returns
    how many (n, or n - 1 without the end). A breadth-first split of [0, n], as the python-fcl path."""
    return bisection_order_into(n, skip_end, out, np.empty((2 * n + 2, 2), dtype=np.int64))


@njit(cache=True)
def motion_buffers(n, dof):
    """Work arrays for checking motions of up to n states of dof joints one at a time: states (n, dof),
    verdicts (n,), bisection order (n,) and its queue (2n + 2, 2)."""
    return (np.empty((n, dof)), np.empty(n, dtype=np.bool_), np.empty(n, dtype=np.int64),
            np.empty((2 * n + 2, 2), dtype=np.int64))


@njit(cache=True)
def motion_steps(a, b, step):
    """n = max(1, ceil(max_i |b_i - a_i| / step_i)): the steps of the straight motion a -> b at joint
    steps `step` (dof,), the one formula of every compiled motion check (1e-9 absorbs rounding)."""
    ratio = 0.0
    for i in range(a.shape[0]):
        ratio = max(ratio, abs(b[i] - a[i]) / step[i])
    return max(1, int(np.ceil(ratio - 1e-9)))


@njit(cache=True)
def motion_valid_into(a, b, step, skip_end, world, work, buffers, counts):
    """Whether the straight motion a -> b is valid, checked as the shared checker checks it (n =
    ceil(max_i |b_i - a_i| / step_i) steps, end first unless `skip_end`, then by bisection, to the
    first invalid state), for compiled planners: work (`work_arrays`) and buffers (`motion_buffers`,
    at least n states) are reused; counts[0] += states evaluated, counts[1] += 1."""
    Q, out, order, queue = buffers
    n = motion_steps(a, b, step)
    count = bisection_order_into(n, skip_end, order, queue)
    for c in range(count):
        t = order[c] / n
        for i in range(a.shape[0]):
            Q[c, i] = a[i] + t * (b[i] - a[i])
    evaluated = validity_into(Q[:count], True, out[:count], world, work) if count > 0 else 0
    counts[0] += evaluated
    counts[1] += 1
    return evaluated == 0 or out[evaluated - 1]


@njit(cache=True)
def bisection_order_into(n, skip_end, out, queue):
    """`bisection_order` with its work array `queue` (at least (2n + 2, 2) int64) given."""
    count = 0
    if not skip_end:
        out[count] = n
        count += 1
    head, tail = 0, 0
    queue[tail, 0], queue[tail, 1] = 0, n
    tail += 1
    while head < tail:
        lo, hi = queue[head, 0], queue[head, 1]
        head += 1
        if hi - lo < 2:
            continue
        mid = (lo + hi) // 2
        out[count] = mid
        count += 1
        queue[tail, 0], queue[tail, 1] = lo, mid
        queue[tail + 1, 0], queue[tail + 1, 1] = mid, hi
        tail += 2
    return count


@njit(cache=True)
def _motion_states(q1, q2, n, skip_end, out, row):
    """The states of the n-step motion q1 -> q2 in checking order (end first, then bisection; without
    the end when `skip_end`) into out[row:]; returns how many."""
    order = np.empty(n, dtype=np.int64)
    count = bisection_order(n, skip_end, order)
    for c in range(count):
        t = order[c] / n
        for i in range(q1.shape[0]):
            out[row + c, i] = q1[i] + t * (q2[i] - q1[i])
    return count


@njit(cache=True)
def check_motion(q1, q2, n, skip_end, F, I):
    """Whether the n-step straight motion q1 -> q2 is valid, checked end first and then by bisection
    (without its end when `skip_end`); returns (valid, states evaluated), stopping at the first
    invalid state."""
    Q = np.empty((n, q1.shape[0]))
    count = _motion_states(q1, q2, n, skip_end, Q, 0)
    out = np.empty(count, dtype=np.bool_)
    evaluated = _validity(Q[:count], True, out, unpack_world(F, I))
    return evaluated == 0 or out[evaluated - 1], evaluated


@njit(cache=True)
def check_motion_at(q1, q2, step, max_steps, skip_end, F, I):
    """The motion q1 -> q2 at the joint steps `step` (dof,), as the checker steps it: invalid at once
    (one state) with an end outside the joint limits; else n = max(1, ceil(max_i |q2_i - q1_i| /
    step_i)) steps, checked as `check_motion`. Returns (valid, states evaluated, n); with n above
    `max_steps` nothing is evaluated (the caller refuses the motion)."""
    lower, upper = F[0:q1.shape[0]], F[q1.shape[0]:2 * q1.shape[0]]
    for i in range(q1.shape[0]):
        if not (lower[i] <= q1[i] <= upper[i] and lower[i] <= q2[i] <= upper[i]):  # NaN is outside too
            return False, 1, 0
    n = motion_steps(q1, q2, step)
    if n > max_steps:
        return False, 0, n
    valid, evaluated = check_motion(q1, q2, n, skip_end, F, I)
    return valid, evaluated, n


@njit(cache=True)
def check_motions_from(q1, targets, steps, skip_end, valid, evaluated, F, I):
    """The motions q1 -> targets[i] (M, dof) of steps[i] steps, each as `check_motion` checks it, into
    valid (M,) and evaluated (M,) (the states each one evaluated up to its first invalid one)."""
    Q = np.empty((np.max(steps) if steps.shape[0] else 1, q1.shape[0]))
    out = np.empty(Q.shape[0], dtype=np.bool_)
    world = unpack_world(F, I)
    for i in range(targets.shape[0]):
        count = _motion_states(q1, targets[i], steps[i], skip_end, Q, 0)
        e = _validity(Q[:count], True, out[:count], world)
        valid[i] = e == 0 or out[e - 1]
        evaluated[i] = e


@njit(cache=True)
def check_path(path, steps, F, I):
    """Whether the path (N, dof) is valid: its first state, then each segment k (steps[k] steps, end
    first and by bisection) in order, all in one pass. Returns (-1 if valid, else the index of the
    first invalid segment, or -2 for an invalid first state; states evaluated)."""
    total = 1 + (np.sum(steps) if steps.shape[0] else 0)
    Q = np.empty((total, path.shape[1]))
    first = np.empty(path.shape[0], dtype=np.int64)  # the row where each segment's states begin
    Q[0, :] = path[0]
    row = 1
    for k in range(path.shape[0] - 1):
        first[k] = row
        row += _motion_states(path[k], path[k + 1], steps[k], False, Q, row)
    out = np.empty(row, dtype=np.bool_)
    evaluated = _validity(Q[:row], True, out, unpack_world(F, I))
    if out[evaluated - 1]:
        return -1, evaluated
    bad = evaluated - 1
    if bad == 0:
        return -2, evaluated
    k = 0
    while k + 1 < path.shape[0] - 1 and first[k + 1] <= bad:
        k += 1
    return k, evaluated
