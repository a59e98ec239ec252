"""Compiled (numba) kernels of the fast backend: forward kinematics, broadphase and exact primitive tests.

Every verdict is exact for the primitive shapes (up to floating-point rounding, and on the side of
a contact where a test cannot decide):

- box / box: separating-axis test (15 axes);
- sphere and capsule among themselves: closest distance of their core points or segments;
- sphere or capsule / box: closest distance of the core segment to the box, in closed form (the
  squared distance is a convex piecewise quadratic in the segment parameter; it is minimised on each
  piece between the parameters where the segment crosses a face plane);
- anything with a cylinder: GJK on the cores (cylinder, box, segment, point) with a certificate:
  a pair is called separate only when a support plane proves a gap larger than the summed radii;
  when GJK cannot decide within its iterations the pair counts as touching (never a miss).

Poses are (3, 4) arrays [R | t] in metres. Shapes are centred on their frame's origin; cylinders and
capsules run along their local z axis. The hot loops allocate nothing: every work array is made once
per call of `check_states` / `check_motion`, not per shape pair.

Broadphase: each moving shape's world AABB against the static shapes sorted by the lower x of their
AABB (a sweep along x bounded by the widest static shape), then AABB overlap, then the exact test.
"""

from __future__ import annotations

import numpy as np
from numba import njit

BOX, SPHERE, CAPSULE, CYLINDER = 0, 1, 2, 3
REVOLUTE, PRISMATIC = 1, 2
#: length of the `work` array of the pair tests
WORK_SIZE = 40
#: GJK iterations before an undecided pair is called touching (converges in 3-8 on these shapes).
GJK_ITERATIONS = 40
#: GJK stops once its lower and upper distance bounds are this close [m].
GJK_TOLERANCE = 1e-9


# --------------------------------------------------------------------------- rigid transforms (3, 4)
# Stacks of (3, 4) transforms are read and written by (stack, index): taking a view of one transform
# costs a reference count in numba, which in these loops costs more than the arithmetic.
@njit(cache=True)
def _compose(A, a, B, b, C, c):
    """C[c] = A[a] * B[b] for stacks (K, 3, 4) of rigid transforms (C[c] may not be A[a] or B[b])."""
    for i in range(3):
        a0, a1, a2 = A[a, i, 0], A[a, i, 1], A[a, i, 2]
        C[c, i, 0] = a0 * B[b, 0, 0] + a1 * B[b, 1, 0] + a2 * B[b, 2, 0]
        C[c, i, 1] = a0 * B[b, 0, 1] + a1 * B[b, 1, 1] + a2 * B[b, 2, 1]
        C[c, i, 2] = a0 * B[b, 0, 2] + a1 * B[b, 1, 2] + a2 * B[b, 2, 2]
        C[c, i, 3] = a0 * B[b, 0, 3] + a1 * B[b, 1, 3] + a2 * B[b, 2, 3] + A[a, i, 3]


@njit(cache=True)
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


@njit(cache=True)
def forward_kinematics(Q, n, parents, placements, kinds, axes, qidx, base, out):
    """World poses (njoints, 3, 4) of the joint frames at configuration Q[n] into `out`; index 0 is
    the URDF root at `base` (1, 3, 4); `placements` (njoints, 3, 4) place each joint in its parent."""
    for i in range(3):
        for k in range(4):
            out[0, i, k] = base[0, i, k]
    for j in range(1, parents.shape[0]):
        _compose(out, parents[j], placements, j, out, j)
        _apply_joint(out, j, kinds[j], axes, Q[n, qidx[j]])


# --------------------------------------------------------------------------- shape helpers
@njit(cache=True)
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
def _segment_segment_d2(p1x, p1y, p1z, q1x, q1y, q1z, p2x, p2y, p2z, q2x, q2y, q2z):
    """Squared closest distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision
    Detection 5.1.9)."""
    d1x, d1y, d1z = q1x - p1x, q1y - p1y, q1z - p1z
    d2x, d2y, d2z = q2x - p2x, q2y - p2y, q2z - p2z
    rx, ry, rz = p1x - p2x, p1y - p2y, p1z - p2z
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    eps = 1e-15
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
            s = min(max((b * f - c * e) / denom, 0.0), 1.0) if denom > eps else 0.0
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
def _segment_box_d2(p0, p1, h, work):
    """Squared closest distance from segment p0-p1 (in the box's frame) to the box |x_i| <= h_i.

    f(t) = sum_i max(0, |p0_i + t d_i| - h_i)^2 is convex and quadratic between the parameters at
    which the segment crosses a face plane; each piece's minimum is found in closed form.
    `work` (8,) holds the sorted breakpoints.
    """
    n = 0
    work[n] = 0.0
    n += 1
    for i in range(3):
        d = p1[i] - p0[i]
        if d != 0.0:
            for side in (-1.0, 1.0):
                t = (side * h[i] - p0[i]) / d
                if 0.0 < t < 1.0:
                    work[n] = t
                    n += 1
    work[n] = 1.0
    n += 1
    for i in range(1, n):  # insertion sort of at most 8 values
        v = work[i]
        k = i - 1
        while k >= 0 and work[k] > v:
            work[k + 1] = work[k]
            k -= 1
        work[k + 1] = v
    best = 1e300
    for piece in range(n - 1):
        a, b = work[piece], work[piece + 1]
        m = 0.5 * (a + b)
        qa, qb, qc = 0.0, 0.0, 0.0  # f(t) = qa t^2 + qb t + qc on this piece
        for i in range(3):
            d = p1[i] - p0[i]
            x = p0[i] + m * d
            if x > h[i]:
                off = p0[i] - h[i]
            elif x < -h[i]:
                off = p0[i] + h[i]
            else:
                continue
            qa += d * d
            qb += 2.0 * d * off
            qc += off * off
        t = a if qa <= 0.0 else min(max(-qb / (2.0 * qa), a), b)
        value = (qa * t + qb) * t + qc
        if a == b:
            value = (qa * a + qb) * a + qc
        if value < best:
            best = value
            if best <= 0.0:
                return 0.0
    return max(best, 0.0)


@njit(cache=True)
def _to_local(T, px, py, pz, out):
    """The world point p in the frame of pose T, into out (3,)."""
    dx, dy, dz = px - T[0, 3], py - T[1, 3], pz - T[2, 3]
    out[0] = dx * T[0, 0] + dy * T[1, 0] + dz * T[2, 0]
    out[1] = dx * T[0, 1] + dy * T[1, 1] + dz * T[2, 1]
    out[2] = dx * T[0, 2] + dy * T[1, 2] + dz * T[2, 2]


@njit(cache=True)
def _boxes_overlap(TA, ha, TB, hb):
    """Separating-axis test of two oriented boxes (15 axes), exact up to 1e-12."""
    R00 = TA[0, 0] * TB[0, 0] + TA[1, 0] * TB[1, 0] + TA[2, 0] * TB[2, 0]
    R01 = TA[0, 0] * TB[0, 1] + TA[1, 0] * TB[1, 1] + TA[2, 0] * TB[2, 1]
    R02 = TA[0, 0] * TB[0, 2] + TA[1, 0] * TB[1, 2] + TA[2, 0] * TB[2, 2]
    R10 = TA[0, 1] * TB[0, 0] + TA[1, 1] * TB[1, 0] + TA[2, 1] * TB[2, 0]
    R11 = TA[0, 1] * TB[0, 1] + TA[1, 1] * TB[1, 1] + TA[2, 1] * TB[2, 1]
    R12 = TA[0, 1] * TB[0, 2] + TA[1, 1] * TB[1, 2] + TA[2, 1] * TB[2, 2]
    R20 = TA[0, 2] * TB[0, 0] + TA[1, 2] * TB[1, 0] + TA[2, 2] * TB[2, 0]
    R21 = TA[0, 2] * TB[0, 1] + TA[1, 2] * TB[1, 1] + TA[2, 2] * TB[2, 1]
    R22 = TA[0, 2] * TB[0, 2] + TA[1, 2] * TB[1, 2] + TA[2, 2] * TB[2, 2]
    eps = 1e-12
    A00, A01, A02 = abs(R00) + eps, abs(R01) + eps, abs(R02) + eps
    A10, A11, A12 = abs(R10) + eps, abs(R11) + eps, abs(R12) + eps
    A20, A21, A22 = abs(R20) + eps, abs(R21) + eps, abs(R22) + eps
    dx, dy, dz = TB[0, 3] - TA[0, 3], TB[1, 3] - TA[1, 3], TB[2, 3] - TA[2, 3]
    t0 = dx * TA[0, 0] + dy * TA[1, 0] + dz * TA[2, 0]
    t1 = dx * TA[0, 1] + dy * TA[1, 1] + dz * TA[2, 1]
    t2 = dx * TA[0, 2] + dy * TA[1, 2] + dz * TA[2, 2]
    a0, a1, a2, b0, b1, b2 = ha[0], ha[1], ha[2], hb[0], hb[1], hb[2]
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
def _core_support(kind, dims, T, dx, dy, dz, out):
    """Support point of a shape's core (box; the point of a sphere; the segment of a capsule; the
    cylinder itself) in world direction d, into out (3,)."""
    l0 = dx * T[0, 0] + dy * T[1, 0] + dz * T[2, 0]
    l1 = dx * T[0, 1] + dy * T[1, 1] + dz * T[2, 1]
    l2 = dx * T[0, 2] + dy * T[1, 2] + dz * T[2, 2]
    s0, s1, s2 = 0.0, 0.0, 0.0
    if kind == BOX:
        s0 = dims[0] if l0 >= 0.0 else -dims[0]
        s1 = dims[1] if l1 >= 0.0 else -dims[1]
        s2 = dims[2] if l2 >= 0.0 else -dims[2]
    elif kind == CAPSULE:
        s2 = dims[1] if l2 >= 0.0 else -dims[1]
    elif kind == CYLINDER:
        s2 = dims[1] if l2 >= 0.0 else -dims[1]
        n = np.sqrt(l0 * l0 + l1 * l1)
        if n > 1e-300:
            s0, s1 = dims[0] * l0 / n, dims[0] * l1 / n
    for i in range(3):
        out[i] = T[i, 3] + T[i, 0] * s0 + T[i, 1] * s1 + T[i, 2] * s2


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
def _gjk_touch(kind_a, dims_a, TA, kind_b, dims_b, TB, reach, W, work):
    """Whether the cores of two shapes are within `reach` (their summed radii) of each other.

    GJK on the Minkowski difference A - B: a support plane whose offset exceeds `reach` proves a gap
    (separate); a simplex point within `reach` of the origin proves a contact. Undecided after
    `GJK_ITERATIONS` or converged without a proof of a gap: touching. `W` (4, 3) and `work`
    (WORK_SIZE,) are work arrays.
    """
    sa, sb, v, lam, point = work[0:3], work[3:6], work[6:9], work[9:13], work[13:16]
    T3 = work[16:25].reshape((3, 3))
    keep = work[25:34].reshape((3, 3))
    vx, vy, vz = TA[0, 3] - TB[0, 3], TA[1, 3] - TB[1, 3], TA[2, 3] - TB[2, 3]
    if vx * vx + vy * vy + vz * vz < 1e-24:
        vx = 1e-12
    k = 0
    reach2 = reach * reach
    for _ in range(GJK_ITERATIONS):
        _core_support(kind_a, dims_a, TA, -vx, -vy, -vz, sa)
        _core_support(kind_b, dims_b, TB, vx, vy, vz, sb)
        wx, wy, wz = sa[0] - sb[0], sa[1] - sb[1], sa[2] - sb[2]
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
@njit(cache=True)
def _round_touch(kind_a, Da, a, Ta, ra, ha, kind_b, Db, b, Tb, rb, hb, work):
    """Whether two rounded cores touch: a BOX core (radius 0) or a segment core of half length h along
    its local z (a point when h = 0) grown by radius r; shape a is Da[a] / Ta[a], shape b likewise."""
    if kind_a == BOX and kind_b == BOX:
        return _boxes_overlap(Ta[a], Da[a], Tb[b], Db[b])
    if kind_a == BOX or kind_b == BOX:
        if kind_a == BOX:  # make a the segment, b the box
            Da, a, Ta, ra, ha, Db, b, Tb = Db, b, Tb, rb, hb, Da, a, Ta
        p0, p1, sorted_t = work[0:3], work[3:6], work[6:14]
        _to_local(Tb[b], Ta[a, 0, 3] - Ta[a, 0, 2] * ha, Ta[a, 1, 3] - Ta[a, 1, 2] * ha,
                  Ta[a, 2, 3] - Ta[a, 2, 2] * ha, p0)
        _to_local(Tb[b], Ta[a, 0, 3] + Ta[a, 0, 2] * ha, Ta[a, 1, 3] + Ta[a, 1, 2] * ha,
                  Ta[a, 2, 3] + Ta[a, 2, 2] * ha, p1)
        return _segment_box_d2(p0, p1, Db[b], sorted_t) <= ra * ra
    d2 = _segment_segment_d2(Ta[a, 0, 3] - Ta[a, 0, 2] * ha, Ta[a, 1, 3] - Ta[a, 1, 2] * ha,
                             Ta[a, 2, 3] - Ta[a, 2, 2] * ha, Ta[a, 0, 3] + Ta[a, 0, 2] * ha,
                             Ta[a, 1, 3] + Ta[a, 1, 2] * ha, Ta[a, 2, 3] + Ta[a, 2, 2] * ha,
                             Tb[b, 0, 3] - Tb[b, 0, 2] * hb, Tb[b, 1, 3] - Tb[b, 1, 2] * hb,
                             Tb[b, 2, 3] - Tb[b, 2, 2] * hb, Tb[b, 0, 3] + Tb[b, 0, 2] * hb,
                             Tb[b, 1, 3] + Tb[b, 1, 2] * hb, Tb[b, 2, 3] + Tb[b, 2, 2] * hb)
    r = ra + rb
    return d2 <= r * r


@njit(cache=True)
def _rounding(kind, D, i, inner):
    """(radius, half length) of shape i as a rounded segment core: sphere (r, 0), capsule (r, h); a
    cylinder (r, h) as the capsule around it, or (`inner`) the largest capsule inside it."""
    if kind == SPHERE:
        return D[i, 0], 0.0
    if kind == CAPSULE or not inner:
        return D[i, 0], D[i, 1]
    r = min(D[i, 0], D[i, 1])
    return r, D[i, 1] - r


@njit(cache=True)
def shapes_touch(kind_a, Da, a, Ta, kind_b, Db, b, Tb, work, W):
    """Whether shape a (kind_a, dims Da[a], pose Ta[a]) and shape b overlap. dims: BOX half extents;
    SPHERE (radius); CAPSULE and CYLINDER (radius, half length). `work` (WORK_SIZE,) and `W` (4, 3)
    are work arrays.

    A pair with a cylinder is first tried with each cylinder replaced by the capsule around it (no
    contact: separate) and by the largest capsule inside it (contact: touching), both in closed form;
    only a pair that lies between the two goes to GJK.
    """
    ra = rb = ha = hb = 0.0
    if kind_a != BOX:
        ra, ha = _rounding(kind_a, Da, a, False)
    if kind_b != BOX:
        rb, hb = _rounding(kind_b, Db, b, False)
    core_a = BOX if kind_a == BOX else CAPSULE
    core_b = BOX if kind_b == BOX else CAPSULE
    if not _round_touch(core_a, Da, a, Ta, ra, ha, core_b, Db, b, Tb, rb, hb, work):
        return False
    if kind_a != CYLINDER and kind_b != CYLINDER:
        return True  # the closed form was exact
    if kind_a == CYLINDER:
        ra, ha = _rounding(kind_a, Da, a, True)
    if kind_b == CYLINDER:
        rb, hb = _rounding(kind_b, Db, b, True)
    if _round_touch(core_a, Da, a, Ta, ra, ha, core_b, Db, b, Tb, rb, hb, work):
        return True
    reach = (0.0 if kind_a in (BOX, CYLINDER) else Da[a, 0]) + (0.0 if kind_b in (BOX, CYLINDER) else Db[b, 0])
    return _gjk_touch(kind_a, Da[a], Ta[a], kind_b, Db[b], Tb[b], reach, W, work)


# --------------------------------------------------------------------------- configurations
@njit(cache=True)
def _validity(Q, stop_at_first, out, lower, upper, parents, placements, kinds, axes, qidx, base,
              m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
              s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs):
    """Validity of every row of Q (N, dof) into out (N,); returns the rows evaluated (with
    `stop_at_first`, up to and with the first invalid one). The one loop over states: every entry
    point builds its states and calls this once (a call per state would cost more than the state)."""
    joints = np.empty((parents.shape[0], 3, 4))
    poses = np.empty((m_kind.shape[0], 3, 4))
    m_lo = np.empty((m_kind.shape[0], 3))
    m_hi = np.empty((m_kind.shape[0], 3))
    tcp = np.empty((1, 3, 4))
    work, W = np.empty(WORK_SIZE), np.empty((4, 3))
    n_static, dof = s_kind.shape[0], Q.shape[1]
    for n in range(Q.shape[0]):
        valid = True
        for i in range(dof):
            if Q[n, i] < lower[i] or Q[n, i] > upper[i]:
                valid = False
                break
        if valid:
            # forward kinematics of the joint frames, then the shapes' poses and boxes
            forward_kinematics(Q, n, parents, placements, kinds, axes, qidx, base, joints)
            _compose(joints, tcp_joint, tcp_local, 0, tcp, 0)
            for m in range(m_kind.shape[0]):
                if m_joint[m] >= 0:
                    _compose(joints, m_joint[m], m_local, m, poses, m)
                else:
                    _compose(tcp, 0, m_local, m, poses, m)
                aabb_into(m_kind, m_dims, poses, m, m_lo, m_hi)
            # each shape against the statics in its window along x (statics sorted by lower x)
            for m in range(m_kind.shape[0]):
                if not valid:
                    break
                x_lo, x_hi = m_lo[m, 0], m_hi[m, 0]
                y_lo, y_hi, z_lo, z_hi = m_lo[m, 1], m_hi[m, 1], m_lo[m, 2], m_hi[m, 2]
                lo_i, hi_i = 0, n_static
                while lo_i < hi_i:  # the first static whose lower x >= x_lo - the widest static
                    mid = (lo_i + hi_i) // 2
                    if s_lo[mid, 0] < x_lo - s_width:
                        lo_i = mid + 1
                    else:
                        hi_i = mid
                for s in range(lo_i, n_static):
                    if s_lo[s, 0] > x_hi:
                        break
                    if (s_hi[s, 0] < x_lo or y_lo > s_hi[s, 1] or y_hi < s_lo[s, 1] or z_lo > s_hi[s, 2]
                            or z_hi < s_lo[s, 2]):
                        continue
                    if shapes_touch(m_kind[m], m_dims, m, poses, s_kind[s], s_dims, s, s_pose, work, W):
                        valid = False
                        break
            # the self-collision pairs
            if valid:
                for k in range(pairs.shape[0]):
                    a, b = pairs[k, 0], pairs[k, 1]
                    if (m_lo[a, 0] > m_hi[b, 0] or m_hi[a, 0] < m_lo[b, 0] or m_lo[a, 1] > m_hi[b, 1]
                            or m_hi[a, 1] < m_lo[b, 1] or m_lo[a, 2] > m_hi[b, 2] or m_hi[a, 2] < m_lo[b, 2]):
                        continue
                    if shapes_touch(m_kind[a], m_dims, a, poses, m_kind[b], m_dims, b, poses, work, W):
                        valid = False
                        break
        out[n] = valid
        if stop_at_first and not valid:
            return n + 1
    return Q.shape[0]


@njit(cache=True)
def check_states(Q, stop_at_first, out, lower, upper, parents, placements, kinds, axes, qidx, base,
                 m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                 s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs):
    """Validity of every row of Q (N, dof) into `out` (N,); returns how many rows were evaluated
    (with `stop_at_first`, evaluation ends at the first invalid row)."""
    return _validity(Q, stop_at_first, out, lower, upper, parents, placements, kinds, axes, qidx, base,
                     m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                     s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs)


@njit(cache=True)
def bisection_order(n, skip_end, out):
    """The step indices 1..n of a motion in the order end, middle, quarters, ... into out; returns
    how many (n, or n - 1 without the end). A breadth-first split of [0, n], as the python-fcl path."""
    count = 0
    if not skip_end:
        out[count] = n
        count += 1
    queue = np.empty((2 * n + 2, 2), dtype=np.int64)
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
def check_motion(q1, q2, n, skip_end, lower, upper, parents, placements, kinds, axes, qidx, base,
                 m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                 s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs):
    """Whether the n-step straight motion q1 -> q2 is valid, checked end first and then by bisection
    (without its end when `skip_end`); returns (valid, states evaluated), stopping at the first
    invalid state."""
    Q = np.empty((n, q1.shape[0]))
    count = _motion_states(q1, q2, n, skip_end, Q, 0)
    out = np.empty(count, dtype=np.bool_)
    evaluated = _validity(Q[:count], True, out, lower, upper, parents, placements, kinds, axes, qidx, base,
                          m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                          s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs)
    return evaluated == 0 or out[evaluated - 1], evaluated


@njit(cache=True)
def check_motions_from(q1, targets, steps, skip_end, valid, evaluated, lower, upper, parents, placements, kinds,
                       axes, qidx, base, m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                       s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs):
    """The motions q1 -> targets[i] (M, dof) of steps[i] steps, each as `check_motion` checks it, into
    valid (M,) and evaluated (M,) (the states each one evaluated up to its first invalid one)."""
    Q = np.empty((np.max(steps) if steps.shape[0] else 1, q1.shape[0]))
    out = np.empty(Q.shape[0], dtype=np.bool_)
    for i in range(targets.shape[0]):
        count = _motion_states(q1, targets[i], steps[i], skip_end, Q, 0)
        e = _validity(Q[:count], True, out[:count], lower, upper, parents, placements, kinds, axes, qidx, base,
                      m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                      s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs)
        valid[i] = e == 0 or out[e - 1]
        evaluated[i] = e


@njit(cache=True)
def check_path(path, steps, lower, upper, parents, placements, kinds, axes, qidx, base,
               m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
               s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs):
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
    evaluated = _validity(Q[:row], True, out, lower, upper, parents, placements, kinds, axes, qidx, base,
                          m_kind, m_dims, m_joint, m_local, tcp_joint, tcp_local,
                          s_kind, s_dims, s_pose, s_lo, s_hi, s_width, pairs)
    if out[evaluated - 1]:
        return -1, evaluated
    bad = evaluated - 1
    if bad == 0:
        return -2, evaluated
    k = 0
    while k + 1 < path.shape[0] - 1 and first[k + 1] <= bad:
        k += 1
    return k, evaluated
