"""The block kernel ("rake", as VAMP's): `LANES` configurations checked at once.

The world is the one the one-at-a-time kernel reads (`_kernels.unpack_world`), and the verdict is its
verdict, state for state (tested on 100,000 states per scene); only the order of work differs:

1. forward kinematics of the block in structure-of-arrays form: every joint frame's twelve entries
   are arrays over the lanes (`frames[joint, entry, lane]`), so each step is one loop over the lanes
   that the compiler turns into vector instructions;
2. each group's bounding sphere (a link's spheres, or one primitive shape, or the carried object)
   per lane, against the statics listed in the broadphase grid cell of its centre (its box against
   theirs, then the exact test); where it touches one, the group's shapes: a sphere's centre only
   (nine multiply-adds, no pose), its exact distance to the static in closed form (box: the clamped
   point, sphere, capsule: the core segment, cylinder: radial and axial excess); other shapes (boxes,
   capsules, cylinders of primitive robots) get their pose and `_kernels.shapes_touch`; a mesh link's
   convex hull decides where it has one, as in the one-at-a-time kernel;
3. the checked pairs of groups: their bounding spheres for every lane at once, then their shapes;
4. a lane stops at its first contact and the block as soon as every lane has one.

That is the path of sphere-model robots (`sphere_world`); it serves any world, but for primitive robots
and mesh links with convex hulls, whose one-at-a-time kernel is faster (tight boxes before exact
tests), `states_validity` and `motion_valid_block` send the states through `_kernels.validity_into`
one at a time, in the same block order.

All in float64 (no margins needed, no fastmath: the exact tests keep their order of operations).
A motion is checked in VAMP's order: its states are dealt into `LANES` stripes of the segment, and
block k checks the k-th state of every stripe, so the first block already samples the whole motion
(and holds its end); the motion stops at the first block with a contact.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import _kernels as K

#: configurations per block (8 doubles: two AVX2 registers, one AVX-512 register per entry)
LANES = 8


@njit(cache=True)
def block_work(world):
    """The block kernel's work arrays for `world`: lane frames (J, 12, LANES), group centres (G, 3,
    LANES), lane states (LANES, dof), alive (LANES,), one lane's frames (J, 3, 4) and shape poses
    (M, 3, 4) for the shapes that need a pose, two lists of a group's shapes with their centres
    (as long as the largest group), every sphere's centre (M, 3, LANES), whether the world is a
    `sphere_world` (1,) and the one-at-a-time kernel's work arrays (for the other worlds)."""
    J, M = world[2].shape[0], world[9].shape[0]
    G = world[24].shape[0] - 1
    dof = world[0].shape[0]
    group_start = world[24]
    largest = 1
    for g in range(G):
        largest = max(largest, group_start[g + 1] - group_start[g])
    return (np.empty((J, 12, LANES)), np.empty((G, 3, LANES)), np.empty((LANES, dof)),
            np.zeros(LANES, dtype=np.bool_), np.empty((J, 3, 4)), np.empty((M, 3, 4)),
            np.empty(largest, dtype=np.int64), np.empty(largest, dtype=np.int64), np.empty((largest, 3)),
            np.empty((largest, 3)), np.empty((M, 3, LANES)), np.array([sphere_world(world)]), K.work_arrays(world))


@njit(cache=True)
def sphere_world(world):
    """Whether every moving shape is a sphere and no group has a convex hull (a sphere-model robot):
    the worlds whose blocks run lane-parallel. Other worlds (primitive robots, mesh links with hulls)
    check a block's states one at a time with `_kernels.validity_into`, which is faster for them (its
    tight boxes spare most exact tests), in the same block order."""
    m_kind, g_hull = world[9], world[28]
    for m in range(m_kind.shape[0]):
        if m_kind[m] != K.SPHERE:
            return False
    return g_hull[g_hull.shape[0] - 1] == 0


@njit(cache=True, inline="always")
def _block_fk(Qb, parents, placements, kinds, axes, qidx, q_scale, q_offset, base, T):
    """Joint frames of the block of states Qb (LANES, dof) into T (J, 12, LANES): entry
    4 * row + column of each (3, 4) frame [R | t]; joint j moves by q_offset[j] + q_scale[j] * q[qidx[j]]."""
    for e in range(12):
        v = base[0, e // 4, e % 4]
        for ln in range(LANES):
            T[0, e, ln] = v
    c = np.empty(LANES)
    s = np.empty(LANES)
    for j in range(1, parents.shape[0]):
        p = parents[j]
        # T[j] = T[p] * placement[j]
        for i in range(3):
            b00, b01, b02, b03 = placements[j, 0, 0], placements[j, 0, 1], placements[j, 0, 2], placements[j, 0, 3]
            b10, b11, b12, b13 = placements[j, 1, 0], placements[j, 1, 1], placements[j, 1, 2], placements[j, 1, 3]
            b20, b21, b22, b23 = placements[j, 2, 0], placements[j, 2, 1], placements[j, 2, 2], placements[j, 2, 3]
            for ln in range(LANES):
                a0, a1, a2, a3 = T[p, 4 * i, ln], T[p, 4 * i + 1, ln], T[p, 4 * i + 2, ln], T[p, 4 * i + 3, ln]
                T[j, 4 * i, ln] = a0 * b00 + a1 * b10 + a2 * b20
                T[j, 4 * i + 1, ln] = a0 * b01 + a1 * b11 + a2 * b21
                T[j, 4 * i + 2, ln] = a0 * b02 + a1 * b12 + a2 * b22
                T[j, 4 * i + 3, ln] = a0 * b03 + a1 * b13 + a2 * b23 + a3
        q, scale, offset = qidx[j], q_scale[j], q_offset[j]
        ax, ay, az = axes[j, 0], axes[j, 1], axes[j, 2]
        if kinds[j] == K.PRISMATIC:
            for i in range(3):
                for ln in range(LANES):
                    v = offset + scale * Qb[ln, q]
                    T[j, 4 * i + 3, ln] += v * (T[j, 4 * i, ln] * ax + T[j, 4 * i + 1, ln] * ay
                                                + T[j, 4 * i + 2, ln] * az)
            continue
        for ln in range(LANES):
            v = offset + scale * Qb[ln, q]
            c[ln] = math.cos(v)
            s[ln] = math.sin(v)
        if ax == 0.0 and ay == 0.0:  # about +-z: columns 0 and 1 turn
            sign = 1.0 if az > 0.0 else -1.0
            for i in range(3):
                for ln in range(LANES):
                    x, y = T[j, 4 * i, ln], T[j, 4 * i + 1, ln]
                    sn = sign * s[ln]
                    T[j, 4 * i, ln] = c[ln] * x + sn * y
                    T[j, 4 * i + 1, ln] = c[ln] * y - sn * x
        elif ay == 0.0 and az == 0.0:  # about +-x: columns 1 and 2
            sign = 1.0 if ax > 0.0 else -1.0
            for i in range(3):
                for ln in range(LANES):
                    y, z = T[j, 4 * i + 1, ln], T[j, 4 * i + 2, ln]
                    sn = sign * s[ln]
                    T[j, 4 * i + 1, ln] = c[ln] * y + sn * z
                    T[j, 4 * i + 2, ln] = c[ln] * z - sn * y
        elif ax == 0.0 and az == 0.0:  # about +-y: columns 2 and 0
            sign = 1.0 if ay > 0.0 else -1.0
            for i in range(3):
                for ln in range(LANES):
                    z, x = T[j, 4 * i + 2, ln], T[j, 4 * i, ln]
                    sn = sign * s[ln]
                    T[j, 4 * i + 2, ln] = c[ln] * z + sn * x
                    T[j, 4 * i, ln] = c[ln] * x - sn * z
        else:
            for ln in range(LANES):
                cc, ss = c[ln], s[ln]
                t = 1.0 - cc
                r00, r01, r02 = t * ax * ax + cc, t * ax * ay - ss * az, t * ax * az + ss * ay
                r10, r11, r12 = t * ax * ay + ss * az, t * ay * ay + cc, t * ay * az - ss * ax
                r20, r21, r22 = t * ax * az - ss * ay, t * ay * az + ss * ax, t * az * az + cc
                for i in range(3):
                    p0, p1, p2 = T[j, 4 * i, ln], T[j, 4 * i + 1, ln], T[j, 4 * i + 2, ln]
                    T[j, 4 * i, ln] = p0 * r00 + p1 * r10 + p2 * r20
                    T[j, 4 * i + 1, ln] = p0 * r01 + p1 * r11 + p2 * r21
                    T[j, 4 * i + 2, ln] = p0 * r02 + p1 * r12 + p2 * r22


@njit(cache=True, inline="always")
def _point(T, j, ln, x, y, z):
    """The point (x, y, z) of joint j's frame in the world, lane ln."""
    return (T[j, 0, ln] * x + T[j, 1, ln] * y + T[j, 2, ln] * z + T[j, 3, ln],
            T[j, 4, ln] * x + T[j, 5, ln] * y + T[j, 6, ln] * z + T[j, 7, ln],
            T[j, 8, ln] * x + T[j, 9, ln] * y + T[j, 10, ln] * z + T[j, 11, ln])


@njit(cache=True)
def sphere_touches(cx, cy, cz, r, kind, P, D):
    """Whether the sphere of centre (cx, cy, cz) and radius r touches shape `kind` at pose P (12-tuple)
    of dims D: the exact distance from the centre to the shape, in closed form."""
    dx, dy, dz = cx - P[3], cy - P[7], cz - P[11]
    x = dx * P[0] + dy * P[4] + dz * P[8]  # the centre in the shape's frame
    y = dx * P[1] + dy * P[5] + dz * P[9]
    z = dx * P[2] + dy * P[6] + dz * P[10]
    if kind == K.BOX:
        ex = max(abs(x) - D[0], 0.0)
        ey = max(abs(y) - D[1], 0.0)
        ez = max(abs(z) - D[2], 0.0)
        return ex * ex + ey * ey + ez * ez <= r * r
    if kind == K.SPHERE:
        rr = r + D[0]
        return x * x + y * y + z * z <= rr * rr
    if kind == K.CAPSULE:
        ez = max(abs(z) - D[1], 0.0)
        rr = r + D[0]
        return x * x + y * y + ez * ez <= rr * rr
    if kind == K.CYLINDER:
        er = max(math.sqrt(x * x + y * y) - D[0], 0.0)
        ez = max(abs(z) - D[1], 0.0)
        return er * er + ez * ez <= r * r
    return True  # no other static kind exists: never call a contact free


@njit(cache=True, inline="always")
def _lane_pose(T, j, ln, local, m, pure):
    """The pose (12-tuple) of shape m (placement local[m] in joint j's frame) in lane ln."""
    a00, a01, a02, a03 = T[j, 0, ln], T[j, 1, ln], T[j, 2, ln], T[j, 3, ln]
    a10, a11, a12, a13 = T[j, 4, ln], T[j, 5, ln], T[j, 6, ln], T[j, 7, ln]
    a20, a21, a22, a23 = T[j, 8, ln], T[j, 9, ln], T[j, 10, ln], T[j, 11, ln]
    x, y, z = local[m, 0, 3], local[m, 1, 3], local[m, 2, 3]
    t0 = a00 * x + a01 * y + a02 * z + a03
    t1 = a10 * x + a11 * y + a12 * z + a13
    t2 = a20 * x + a21 * y + a22 * z + a23
    if pure:
        return (a00, a01, a02, t0, a10, a11, a12, t1, a20, a21, a22, t2)
    L = local
    return (a00 * L[m, 0, 0] + a01 * L[m, 1, 0] + a02 * L[m, 2, 0], a00 * L[m, 0, 1] + a01 * L[m, 1, 1] + a02 * L[m, 2, 1],
            a00 * L[m, 0, 2] + a01 * L[m, 1, 2] + a02 * L[m, 2, 2], t0,
            a10 * L[m, 0, 0] + a11 * L[m, 1, 0] + a12 * L[m, 2, 0], a10 * L[m, 0, 1] + a11 * L[m, 1, 1] + a12 * L[m, 2, 1],
            a10 * L[m, 0, 2] + a11 * L[m, 1, 2] + a12 * L[m, 2, 2], t1,
            a20 * L[m, 0, 0] + a21 * L[m, 1, 0] + a22 * L[m, 2, 0], a20 * L[m, 0, 1] + a21 * L[m, 1, 1] + a22 * L[m, 2, 1],
            a20 * L[m, 0, 2] + a21 * L[m, 1, 2] + a22 * L[m, 2, 2], t2)


@njit(cache=True)
def _lane_frames(T, ln, out):
    """Lane ln's joint frames as a (J, 3, 4) stack (for the convex-hull tests)."""
    for j in range(T.shape[0]):
        for e in range(12):
            out[j, e // 4, e % 4] = T[j, e, ln]


@njit(cache=True, inline="always")
def _box_of(kind, P, D):
    """Half extents (3-tuple) of the world axis-aligned box of a shape at pose P (12-tuple), dims D,
    about its centre (P[3], P[7], P[11]), as `_kernels.aabb_into`."""
    r0, r1, r2 = 0.0, 0.0, 0.0
    for i in range(3):
        a0, a1, a2 = abs(P[4 * i]), abs(P[4 * i + 1]), abs(P[4 * i + 2])
        if kind == K.BOX:
            r = a0 * D[0] + a1 * D[1] + a2 * D[2]
        elif kind == K.SPHERE:
            r = D[0]
        elif kind == K.CAPSULE:
            r = a2 * D[1] + D[0]
        else:
            r = a2 * D[1] + D[0] * np.sqrt(max(0.0, 1.0 - a2 * a2))
        if i == 0:
            r0 = r
        elif i == 1:
            r1 = r
        else:
            r2 = r
    return r0, r1, r2


@njit(cache=True, inline="always")
def _member_touches_static(T, SC, ln, m, j, m_kind, m_dims, m_local, m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, s):
    """Whether moving shape m (on joint j) touches static s, in lane ln."""
    if m_kind[m] == K.SPHERE:
        return sphere_touches(SC[m, 0, ln], SC[m, 1, ln], SC[m, 2, ln], m_dims[m, 0], s_kind[s], K.pose_of(s_pose, s),
                              K.dims_of(s_dims, s))
    P, D = _lane_pose(T, j, ln, m_local, m, m_pure[m]), K.dims_of(m_dims, m)
    r0, r1, r2 = _box_of(m_kind[m], P, D)
    if (P[3] - r0 > s_hi[s, 0] or P[3] + r0 < s_lo[s, 0] or P[7] - r1 > s_hi[s, 1] or P[7] + r1 < s_lo[s, 1]
            or P[11] - r2 > s_hi[s, 2] or P[11] + r2 < s_lo[s, 2]):
        return False  # their boxes are apart
    return K.shapes_touch(m_kind[m], P, D, s_kind[s], K.pose_of(s_pose, s), K.dims_of(s_dims, s))


@njit(cache=True, inline="always")
def _members_touch(T, ln, a, ja, b, jb, m_kind, m_dims, m_local, m_pure):
    """Whether moving shapes a (on joint ja) and b (on joint jb) touch, in lane ln."""
    if m_kind[a] == K.SPHERE and m_kind[b] == K.SPHERE:
        ax, ay, az = _point(T, ja, ln, m_local[a, 0, 3], m_local[a, 1, 3], m_local[a, 2, 3])
        bx, by, bz = _point(T, jb, ln, m_local[b, 0, 3], m_local[b, 1, 3], m_local[b, 2, 3])
        rr = m_dims[a, 0] + m_dims[b, 0]
        return (ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2 <= rr * rr
    Pa, Da = _lane_pose(T, ja, ln, m_local, a, m_pure[a]), K.dims_of(m_dims, a)
    Pb, Db = _lane_pose(T, jb, ln, m_local, b, m_pure[b]), K.dims_of(m_dims, b)
    a0, a1, a2 = _box_of(m_kind[a], Pa, Da)
    b0, b1, b2 = _box_of(m_kind[b], Pb, Db)
    if abs(Pa[3] - Pb[3]) > a0 + b0 or abs(Pa[7] - Pb[7]) > a1 + b1 or abs(Pa[11] - Pb[11]) > a2 + b2:
        return False  # their boxes are apart
    return K.shapes_touch(m_kind[a], Pa, Da, m_kind[b], Pb, Db)


@njit(cache=True, inline="always")
def _group_hits_static(T, ln, g, s, world, work):
    """Whether group g touches static s in lane ln: its first shape that touches, and then (a mesh
    link) its convex hull, decide, as in `_kernels.validity_into`."""
    (lower, upper, parents, placements, placement_pure, kinds, axes, qidx, base, m_kind, m_dims, m_joint, m_local,
     m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, grid, grid_dims, cell_start, cell_items, pairs, group_start,
     g_joint, g_center, g_radius, g_hull, h_vertices, q_scale, q_offset) = world
    j = g_joint[g]
    for m in range(group_start[g], group_start[g + 1]):
        if _member_touches_static(T, work[10], ln, m, j, m_kind, m_dims, m_local, m_pure, s_kind, s_dims, s_pose, s_lo,
                                  s_hi, s):
            if g_hull[g + 1] == g_hull[g]:
                return True
            frames = work[4]
            _lane_frames(T, ln, frames)
            return K._hull_touch(frames, j, h_vertices, g_hull[g], g_hull[g + 1], s_kind[s], K.pose_of(s_pose, s),
                                 K.dims_of(s_dims, s))
    return False


@njit(cache=True, inline="always")
def _near_members(T, SC, ln, g, ox, oy, oz, o_r, m_kind, m_dims, m_local, j, g_start, g_end, near, centres):
    """The shapes of group g (on joint j) that may touch the sphere (ox, oy, oz, o_r) around another
    group, in index order, into near (their world centres into centres where they are spheres);
    returns how many. Shapes other than spheres are always listed."""
    count = 0
    for m in range(g_start, g_end):
        if m_kind[m] == K.SPHERE:
            cx, cy, cz = SC[m, 0, ln], SC[m, 1, ln], SC[m, 2, ln]
            rr = m_dims[m, 0] + o_r
            if (cx - ox) ** 2 + (cy - oy) ** 2 + (cz - oz) ** 2 > rr * rr:
                continue
            centres[count, 0], centres[count, 1], centres[count, 2] = cx, cy, cz
        near[count] = m
        count += 1
    return count


@njit(cache=True, inline="always")
def _groups_hit(T, C, ln, ga, gb, world, work):
    """Whether groups ga and gb touch in lane ln: their first pair of touching shapes (in the order
    of the one-at-a-time kernel; only shapes that meet the other group's bounding sphere can touch)
    and then, where a group is a mesh link, its convex hull decide."""
    (lower, upper, parents, placements, placement_pure, kinds, axes, qidx, base, m_kind, m_dims, m_joint, m_local,
     m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, grid, grid_dims, cell_start, cell_items, pairs, group_start,
     g_joint, g_center, g_radius, g_hull, h_vertices, q_scale, q_offset) = world
    near_a, near_b, centres_a, centres_b = work[6], work[7], work[8], work[9]
    ja, jb = g_joint[ga], g_joint[gb]
    na = _near_members(T, work[10], ln, ga, C[gb, 0, ln], C[gb, 1, ln], C[gb, 2, ln], g_radius[gb], m_kind, m_dims, m_local,
                       ja, group_start[ga], group_start[ga + 1], near_a, centres_a)
    if na == 0:
        return False
    nb = _near_members(T, work[10], ln, gb, C[ga, 0, ln], C[ga, 1, ln], C[ga, 2, ln], g_radius[ga], m_kind, m_dims, m_local,
                       jb, group_start[gb], group_start[gb + 1], near_b, centres_b)
    for ka in range(na):
        a = near_a[ka]
        for kb in range(nb):
            b = near_b[kb]
            if m_kind[a] == K.SPHERE and m_kind[b] == K.SPHERE:
                rr = m_dims[a, 0] + m_dims[b, 0]
                touch = ((centres_a[ka, 0] - centres_b[kb, 0]) ** 2 + (centres_a[ka, 1] - centres_b[kb, 1]) ** 2
                         + (centres_a[ka, 2] - centres_b[kb, 2]) ** 2) <= rr * rr
            else:
                touch = _members_touch(T, ln, a, ja, b, jb, m_kind, m_dims, m_local, m_pure)
            if touch:
                if g_hull[ga + 1] == g_hull[ga] and g_hull[gb + 1] == g_hull[gb]:
                    return True
                frames, poses = work[4], work[5]
                _lane_frames(T, ln, frames)
                K._place(frames, m_joint[a], m_local, a, m_pure[a], poses, a)
                K._place(frames, m_joint[b], m_local, b, m_pure[b], poses, b)
                return K._groups_touch(ga, a, gb, b, frames, g_joint, g_hull, h_vertices, m_kind, poses, m_dims)
    return False


@njit(cache=True)
def block_validity(Qb, lanes, out, world, work):
    """Validity of the block's first `lanes` states Qb (LANES, dof) into out[:lanes] (lanes beyond are
    left as they are); returns whether every one of them is valid."""
    (lower, upper, parents, placements, placement_pure, kinds, axes, qidx, base, m_kind, m_dims, m_joint, m_local,
     m_pure, s_kind, s_dims, s_pose, s_lo, s_hi, grid, grid_dims, cell_start, cell_items, pairs, group_start,
     g_joint, g_center, g_radius, g_hull, h_vertices, q_scale, q_offset) = world
    T, C, _, alive = work[0], work[1], work[2], work[3]
    dof, n_groups = Qb.shape[1], group_start.shape[0] - 1
    gx, gy, gz, per_cell = grid[0], grid[1], grid[2], 1.0 / grid[3]
    nx, ny, nz = grid_dims[0], grid_dims[1], grid_dims[2]
    left = 0
    for ln in range(LANES):
        ok = ln < lanes
        if ok:
            for i in range(dof):
                if not (lower[i] <= Qb[ln, i] <= upper[i]):  # NaN is outside too
                    ok = False
                    break
        alive[ln] = ok
        left += ok
    if left > 0:
        if lanes < LANES:  # idle lanes get a valid state's values so that their arithmetic is harmless
            for ln in range(LANES):
                if not alive[ln]:
                    for i in range(dof):
                        Qb[ln, i] = lower[i]
        _block_fk(Qb, parents, placements, kinds, axes, qidx, q_scale, q_offset, base, T)
        for g in range(n_groups):
            j = g_joint[g]
            for ln in range(LANES):
                cx, cy, cz = _point(T, j, ln, g_center[g, 0], g_center[g, 1], g_center[g, 2])
                C[g, 0, ln], C[g, 1, ln], C[g, 2, ln] = cx, cy, cz
        SC = work[10]  # every sphere's centre, every lane
        for m in range(m_kind.shape[0]):
            if m_kind[m] != K.SPHERE:
                continue
            j = m_joint[m]
            x, y, z = m_local[m, 0, 3], m_local[m, 1, 3], m_local[m, 2, 3]
            for ln in range(LANES):
                cx, cy, cz = _point(T, j, ln, x, y, z)
                SC[m, 0, ln], SC[m, 1, ln], SC[m, 2, ln] = cx, cy, cz
        # each group against the statics listed in the grid cell of its centre
        for g in range(n_groups):
            r = g_radius[g]
            for ln in range(LANES):
                if not alive[ln]:
                    continue
                cx, cy, cz = C[g, 0, ln], C[g, 1, ln], C[g, 2, ln]
                fx, fy, fz = (cx - gx) * per_cell, (cy - gy) * per_cell, (cz - gz) * per_cell
                if not (0.0 <= fx < nx and 0.0 <= fy < ny and 0.0 <= fz < nz):
                    continue  # out of every static's reach
                cell = (int(fx) * ny + int(fy)) * nz + int(fz)
                for e in range(cell_start[cell], cell_start[cell + 1]):
                    s = cell_items[e]
                    if (cx - r > s_hi[s, 0] or cx + r < s_lo[s, 0] or cy - r > s_hi[s, 1] or cy + r < s_lo[s, 1]
                            or cz - r > s_hi[s, 2] or cz + r < s_lo[s, 2]):
                        continue
                    if not sphere_touches(cx, cy, cz, r, s_kind[s], K.pose_of(s_pose, s), K.dims_of(s_dims, s)):
                        continue  # the group's bounding sphere holds its shapes
                    if _group_hits_static(T, ln, g, s, world, work):
                        alive[ln] = False
                        left -= 1
                        break
            if left == 0:
                break
        # the checked pairs of groups: bounding spheres for all lanes, then their shapes
        for k in range(pairs.shape[0]):
            if left == 0:
                break
            ga, gb = pairs[k, 0], pairs[k, 1]
            rr = g_radius[ga] + g_radius[gb]
            for ln in range(LANES):
                if not alive[ln]:
                    continue
                d2 = ((C[ga, 0, ln] - C[gb, 0, ln]) ** 2 + (C[ga, 1, ln] - C[gb, 1, ln]) ** 2
                      + (C[ga, 2, ln] - C[gb, 2, ln]) ** 2)
                if d2 > rr * rr:
                    continue
                if _groups_hit(T, C, ln, ga, gb, world, work):
                    alive[ln] = False
                    left -= 1
    for ln in range(lanes):
        out[ln] = alive[ln]
    return left == lanes


@njit(cache=True)
def states_validity(Q, out, world, work):
    """Validity of every row of Q (N, dof) into out (N,), a block of `LANES` rows at a time."""
    if not work[11][0]:  # not a sphere world: the one-at-a-time kernel's one loop
        K.validity_into(Q, False, out, world, work[12])
        return
    Qb = work[2]
    verdict = np.empty(LANES, dtype=np.bool_)
    for b in range(0, Q.shape[0], LANES):
        lanes = min(LANES, Q.shape[0] - b)
        for ln in range(lanes):
            for i in range(Q.shape[1]):
                Qb[ln, i] = Q[b + ln, i]
        block_validity(Qb, lanes, verdict, world, work)
        for ln in range(lanes):
            out[b + ln] = verdict[ln]


@njit(cache=True)
def check_states_block(Q, out, F, I):
    """Validity of every row of Q (N, dof) into out (N,) in the world (F, I), in blocks."""
    world = K.unpack_world(F, I)
    states_validity(Q, out, world, block_work(world))


@njit(cache=True)
def motion_valid_block(a, b, step, skip_end, world, work, counts):
    """Whether the straight motion a -> b is valid at joint steps `step`: its states i / n (i = 1..n,
    without n when `skip_end`) dealt into `LANES` stripes from the end backward, block k checking the
    k-th state of every stripe (so the first block holds the end and spans the motion), to the first
    block with a contact. counts[0] += states evaluated (whole blocks), counts[1] += 1."""
    n = K.motion_steps(a, b, step)
    m = n - 1 if skip_end else n  # states 1..m
    counts[1] += 1
    if m <= 0:
        return True
    stride = (m + LANES - 1) // LANES
    if not work[11][0]:  # not a sphere world: the same order, one state at a time, in one call
        Qm = np.empty((m, a.shape[0]))
        row = 0
        for k in range(stride):
            row += _stripe_states(a, b, n, m, stride, k, Qm, row)
        verdicts = np.empty(m, dtype=np.bool_)
        evaluated = K.validity_into(Qm, True, verdicts, world, work[12])
        counts[0] += evaluated
        return verdicts[evaluated - 1]
    Qb = work[2]
    verdict = np.empty(LANES, dtype=np.bool_)
    for k in range(stride):
        lanes = _stripe_states(a, b, n, m, stride, k, Qb, 0)
        counts[0] += lanes
        if not block_validity(Qb, lanes, verdict, world, work):
            return False
    return True


@njit(cache=True, inline="always")
def _stripe_states(a, b, n, m, stride, k, out, row):
    """Block k of the motion a -> b (states i / n, i = m, m - 1, ..., 1, dealt into `LANES` stripes of
    `stride`): the k-th state of every stripe into out[row:]; returns how many (fewer in the last)."""
    lanes = 0
    for ln in range(LANES):
        p = ln * stride + k
        if p >= m:
            break
        t = (m - p) / n
        for i in range(a.shape[0]):
            out[row + lanes, i] = a[i] + t * (b[i] - a[i])
        lanes += 1
    return lanes


@njit(cache=True)
def check_motion_block(a, b, step, skip_end, F, I):
    """(valid, states evaluated) of the motion a -> b at joint steps `step` (`motion_valid_block`)."""
    world = K.unpack_world(F, I)
    counts = np.zeros(2, dtype=np.int64)
    valid = motion_valid_block(a, b, step, skip_end, world, block_work(world), counts)
    return valid, counts[0]
