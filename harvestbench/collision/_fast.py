"""The fast backend: many configurations per call, compiled kinematics and exact primitive tests.

Same validity as the python-fcl reference (limits, robot and carried object against obstacles, the
same self-collision pairs, the same padding), evaluated by the numba kernels in `_kernels`: boxes,
spheres, capsules and cylinders exactly (see `_kernels`), so the two backends agree on every
configuration up to floating-point rounding; where a cylinder pair cannot be decided the fast
backend reports a contact (it never misses one). `harvestbench check-agreement` measures it.
"""

from __future__ import annotations

import numpy as np

from .._errors import InputError
from .._geometry import Box, Capsule, Cylinder, Mesh, Shape, Sphere
from .._robot import JOINT_LIMIT_TOLERANCE, Robot
from .._scene import AttachedObject, Scene
from . import _kernels as K
from ._block import sphere_world
from ._fcl import moving_shapes
from ._rake import MAX_C_DOF, SphereWorldC, pack_fields
from ._spheres import fit_spheres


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


def _translates_only(T: np.ndarray) -> np.ndarray:
    """(K,) bool: which of the transforms T (K, 3, 4) have exactly the identity rotation."""
    return np.all(T[:, :, :3] == np.eye(3), axis=(1, 2))


def _rigid(T: np.ndarray) -> np.ndarray:
    """The (..., 3, 4) rows [R | t] of (..., 4, 4) homogeneous transforms, contiguous."""
    return np.ascontiguousarray(np.asarray(T, dtype=float)[..., :3, :])


#: the broadphase grid's cells: at least this size [m], at most this many of them and of their entries
MIN_CELL_M = 0.02
MAX_GRID_CELLS = 1 << 21
MAX_GRID_ENTRIES = 1 << 22


def reach_of(kind: int, dims: np.ndarray) -> float:
    """The radius [m] of the ball around a shape's centre that holds it: its AABB's half extent along
    any axis, at any orientation, is at most this."""
    if kind == K.BOX:
        return float(np.linalg.norm(dims))
    if kind == K.SPHERE:
        return float(dims[0])
    if kind == K.CAPSULE:
        return float(dims[0] + dims[1])
    return float(np.hypot(dims[0], dims[1]))  # cylinder


def static_grid(lo: np.ndarray, hi: np.ndarray, reach: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The broadphase grid of static boxes lo, hi (S, 3) for moving boxes of half extent at most
    `reach` [m]: (grid (4,) = origin xyz and cell size [m], cells per axis (3,), cell_start (C + 1,),
    cell_items (E,)). Cell c lists every static whose box grown by `reach` overlaps it, so that a
    moving box overlaps a static's box only if the cell of its centre lists that static; outside the
    grid it overlaps none. Cells are half the reach (at least `MIN_CELL_M`), coarser where there would
    be more than `MAX_GRID_CELLS` cells or `MAX_GRID_ENTRIES` entries."""
    if not len(lo):
        return np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3, dtype=np.int64), np.zeros(1, dtype=np.int64), \
            np.zeros(0, dtype=np.int64)
    origin, top = lo.min(axis=0) - reach - 1e-6, hi.max(axis=0) + reach + 1e-6
    # a centre on a cell boundary may round into either cell, and poses are orthonormal to about 1e-6
    grown = reach * (1.0 + 1e-5) + 1e-9
    cell = max(reach / 2, MIN_CELL_M)
    while True:
        dims = np.maximum(np.ceil((top - origin) / cell).astype(np.int64), 1)
        first = np.clip(np.floor((lo - grown - origin) / cell).astype(np.int64), 0, dims - 1)
        last = np.clip(np.floor((hi + grown - origin) / cell).astype(np.int64), 0, dims - 1)
        entries = int(np.prod(last - first + 1, axis=1).sum())
        if np.prod(dims) <= MAX_GRID_CELLS and (entries <= MAX_GRID_ENTRIES or np.all(dims == 1)):
            break
        cell *= 1.25
    cells, items = [], []
    for s in range(len(lo)):
        ix, iy, iz = (np.arange(first[s, i], last[s, i] + 1) for i in range(3))
        c = ((ix[:, None, None] * dims[1] + iy[None, :, None]) * dims[2] + iz[None, None, :]).ravel()
        cells.append(c)
        items.append(np.full(len(c), s, dtype=np.int64))
    cells, items = np.concatenate(cells), np.concatenate(items)
    order = np.lexsort((items, cells))
    start = np.zeros(int(np.prod(dims)) + 1, dtype=np.int64)
    np.add.at(start, cells + 1, 1)
    return (np.array([*origin, cell]), dims, np.cumsum(start), np.ascontiguousarray(items[order]))


#: The packed world, the one table of its layout: (name, 'F' float64 / 'I' int64, shape), in the order
#: `_kernels.unpack_world` returns the fields; a shape names the sizes of `WORLD_SIZES` or is a number
#: ("G+1": one more than G). `pack_world` writes each field's offset after the sizes.
WORLD_FIELDS = (
    ("lower", "F", ("dof",)), ("upper", "F", ("dof",)), ("parents", "I", ("J",)), ("placements", "F", ("J", 3, 4)),
    ("placement_pure", "I", ("J",)), ("kinds", "I", ("J",)), ("axes", "F", ("J", 3)), ("qidx", "I", ("J",)),
    ("base", "F", (1, 3, 4)), ("m_kind", "I", ("M",)), ("m_dims", "F", ("M", 3)), ("m_joint", "I", ("M",)),
    ("m_local", "F", ("M", 3, 4)), ("m_pure", "I", ("M",)), ("s_kind", "I", ("S",)), ("s_dims", "F", ("S", 3)),
    ("s_pose", "F", ("S", 3, 4)), ("s_lo", "F", ("S", 3)), ("s_hi", "F", ("S", 3)), ("grid", "F", (4,)),
    ("grid_dims", "I", (3,)), ("cell_start", "I", ("C+1",)), ("cell_items", "I", ("E",)), ("pairs", "I", ("P", 2)),
    ("group_start", "I", ("G+1",)), ("g_joint", "I", ("G",)), ("g_center", "F", ("G", 3)), ("g_radius", "F", ("G",)),
    ("g_hull", "I", ("G+1",)), ("h_vertices", "F", ("H", 3)), ("q_scale", "F", ("J",)), ("q_offset", "F", ("J",)),
)
#: the sizes at the head of I: configuration values, joints, moving shapes, statics, pairs, grid cells,
#: grid entries, groups, hull vertices
WORLD_SIZES = ("dof", "J", "M", "S", "P", "C", "E", "G", "H")


if (len(WORLD_SIZES), len(WORLD_FIELDS)) != (K.WORLD_SIZE_COUNT, K.WORLD_FIELD_COUNT):
    raise ImportError("_fast.WORLD_FIELDS and _kernels.unpack_world disagree on the packed world's layout")


def world_sizes(arrays: dict) -> dict[str, int]:
    """The `WORLD_SIZES` of a world's arrays."""
    return {"dof": len(arrays["lower"]), "J": len(arrays["parents"]), "M": len(arrays["m_kind"]),
            "S": len(arrays["s_kind"]), "P": len(arrays["pairs"]), "C": len(arrays["cell_start"]) - 1,
            "E": len(arrays["cell_items"]), "G": len(arrays["group_start"]) - 1, "H": len(arrays["h_vertices"])}


def field_shape(shape: tuple, sizes: dict[str, int]) -> tuple[int, ...]:
    """A `WORLD_FIELDS` shape in numbers."""
    return tuple(d if isinstance(d, int) else sizes[d[:-2]] + 1 if d.endswith("+1") else sizes[d] for d in shape)


def pack_world(arrays: dict) -> tuple[np.ndarray, np.ndarray]:
    """(F, I): the world's arrays flattened into one float64 and one int64 array by `WORLD_FIELDS`: I
    begins with `WORLD_SIZES`, then each field's offset (into F or I), then the int fields; F holds the
    float fields. Each array must have its field's shape."""
    sizes = world_sizes(arrays)
    for name, _, shape in WORLD_FIELDS:
        expected = field_shape(shape, sizes)
        if np.shape(arrays[name]) != expected:
            raise ValueError(f"world field {name}: shape {np.shape(arrays[name])}, expected {expected}")
    return pack_fields(WORLD_FIELDS, arrays, [sizes[k] for k in WORLD_SIZES], sizes_first=True)


def merge_capsules(kinds: np.ndarray, dims: np.ndarray, joint: np.ndarray, local: np.ndarray,
                   pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Each cylinder with a sphere of its radius centred on each end face, on the same joint, as the one
    capsule they make up exactly (their union is the capsule: the Panda's links are modelled so).

    kinds, dims, joint (M,) / (M, 3) / (M,), local (M, 3, 4): the moving shapes; pairs (P, 2): the
    checked pairs. Returns the merged (kinds, dims, joint, local, pairs) and `group` (M,), the merged
    index of every original shape. A group is merged only where the pairs allow it: every pair between
    two groups must be checked for all their members or for none (else nothing is merged).
    """
    m = len(kinds)
    group = np.arange(m)
    for c in np.flatnonzero(kinds == K.CYLINDER):
        r, h = dims[c, 0], dims[c, 1]
        ends = [local[c, :, 3] + side * h * local[c, :, 2] for side in (-1.0, 1.0)]
        found = []
        for end in ends:
            match = [i for i in range(m) if kinds[i] == K.SPHERE and joint[i] == joint[c] and group[i] == i
                     and abs(dims[i, 0] - r) <= 1e-12 * max(r, 1.0) and np.linalg.norm(local[i, :, 3] - end) <= 1e-9]
            found.append(match[0] if match else -1)
        if min(found) >= 0 and found[0] != found[1]:
            group[found] = c
    members = {g: set(np.flatnonzero(group == g)) for g in set(group.tolist())}
    checked = {(int(a), int(b)) for a, b in pairs} | {(int(b), int(a)) for a, b in pairs}
    merged_pairs = set()
    for a, b in pairs:
        ga, gb = int(group[a]), int(group[b])
        if ga == gb or not all((i, j) in checked for i in members[ga] for j in members[gb]):
            return kinds, dims, joint, local, pairs, np.arange(m)  # the pairs do not follow the groups
        merged_pairs.add((min(ga, gb), max(ga, gb)))
    keep = np.array(sorted(members))
    index = {int(g): k for k, g in enumerate(keep)}
    kinds, dims = kinds[keep].copy(), dims[keep].copy()
    for k, g in enumerate(keep):
        if len(members[g]) > 1:
            kinds[k] = K.CAPSULE  # (radius, half length) as the cylinder's
    new_pairs = np.array(sorted((index[a], index[b]) for a, b in merged_pairs), dtype=np.int64).reshape(-1, 2)
    return kinds, dims, joint[keep].copy(), np.ascontiguousarray(local[keep]), new_pairs, np.array([index[int(g)] for g in group])


def group_spheres(kinds: np.ndarray, dims: np.ndarray, joint: np.ndarray, local: np.ndarray,
                  group_start: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A bounding sphere per group of moving shapes: (joint (G,), centre (G, 3) in that joint's frame,
    radius (G,) [m]) holding every shape of the group (each shape lies within `reach_of` of its
    centre; the shapes of a group ride on one joint)."""
    G = len(group_start) - 1
    g_joint = np.empty(G, dtype=np.int64)
    g_center, g_radius = np.empty((G, 3)), np.empty(G)
    for g in range(G):
        members = range(group_start[g], group_start[g + 1])
        g_joint[g] = joint[group_start[g]]
        if any(joint[m] != g_joint[g] for m in members):
            raise ValueError("the shapes of a group must ride on one joint")
        centres = np.array([local[m, :, 3] for m in members])
        reaches = np.array([reach_of(kinds[m], dims[m]) for m in members])
        centre = 0.5 * (np.min(centres - reaches[:, None], axis=0) + np.max(centres + reaches[:, None], axis=0))
        g_center[g] = centre
        g_radius[g] = float(np.max(np.linalg.norm(centres - centre, axis=1) + reaches)) * (1.0 + 1e-9) + 1e-12
    return g_joint, g_center, g_radius


def _primitive_parts(shapes: list[Shape], joints: list[int], placements: list[np.ndarray],
                     pairs: list[tuple[int, int]], sphere_fit: tuple[float, int] | None = None):
    """The moving shapes as kernel primitives (kinds (M,), dims (M, 3), joints (M,), placements
    (M, 3, 4)), the checked pairs of shapes (P, 2) and where each shape's parts begin (M + 1,): a mesh
    becomes its fitted spheres (`_spheres.fit_spheres` with `sphere_fit` = (excess [m], most spheres),
    its defaults if None) on its joint, a primitive one part; and the groups' convex hulls, where
    group g's vertices (in its joint's frame) are h_vertices[g_hull[g]:g_hull[g + 1]] (none for a
    primitive)."""
    kinds, dims, joint, local, parts, hulls = [], [], [], [], [], []
    for shape, j, T in zip(shapes, joints, placements):
        if isinstance(shape, Mesh):
            hulls.append(mesh_hull(shape) @ np.asarray(T, dtype=float)[:3, :3].T + np.asarray(T, dtype=float)[:3, 3])
            centres, radii = fit_spheres(shape, *(sphere_fit or ()))
            members = []
            for c, r in zip(centres, radii):
                P = np.array(T, dtype=float).copy()
                P[:3, 3] = T[:3, :3] @ c + T[:3, 3]
                members.append(len(kinds))
                kinds.append(K.SPHERE)
                dims.append([r, 0.0, 0.0])
                joint.append(j)
                local.append(P)
            parts.append(members)
            continue
        kind, d = kernel_shape(shape)
        parts.append([len(kinds)])
        kinds.append(kind)
        dims.append(d)
        joint.append(j)
        local.append(np.asarray(T, dtype=float))
        hulls.append(np.empty((0, 3)))
    group_start = np.array([0] + [p[-1] + 1 for p in parts], dtype=np.int64)
    g_hull = np.concatenate([[0], np.cumsum([len(h) for h in hulls])]).astype(np.int64)
    return (np.array(kinds, dtype=np.int64), np.array(dims, dtype=float).reshape(-1, 3),
            np.array(joint, dtype=np.int64), _rigid(np.array(local, dtype=float).reshape(-1, 4, 4)),
            np.array(pairs, dtype=np.int64).reshape(-1, 2), group_start, g_hull,
            np.concatenate(hulls).reshape(-1, 3) if hulls else np.empty((0, 3)))


def sphere_model_parts(robot: Robot, attached: AttachedObject | None, tree: dict):
    """The moving shapes of a robot with a sphere model (`Robot.sphere_model`), as `_primitive_parts`
    returns them: one group per link that has spheres (the link's spheres, centred in its joint's
    frame), then the carried object as a group of its own; the checked pairs are the pairs of link
    groups on joints that are neither the same nor adjacent and not allowed to touch (the rule of
    `Robot.self_collision_pairs`), and the carried object against every link but its touch links.
    No convex hulls: the spheres are the model."""
    kinds, dims, joint, local, starts, links = [], [], [], [], [0], []
    for link, (centres, radii) in robot.sphere_model.links.items():
        j, placement = robot.link_frame(link)
        for c, r in zip(centres, radii):
            P = placement.copy()
            P[:3, 3] = placement[:3, :3] @ c + placement[:3, 3]
            kinds.append(K.SPHERE)
            dims.append([r, 0.0, 0.0])
            joint.append(j)
            local.append(P)
        starts.append(len(kinds))
        links.append((link, j))
    pairs = [(a, b) for a in range(len(links)) for b in range(a + 1, len(links))
             if robot.pair_is_checked(links[a][1], links[a][0], links[b][1], links[b][0])]
    if attached is not None:
        kind, d = kernel_shape(attached.shape)
        kinds.append(kind)
        dims.append(d)
        joint.append(tree["tcp_joint"])
        local.append(tree["tcp_placement"] @ attached.pose)
        pairs += [(g, len(links)) for g, (link, _) in enumerate(links) if link not in attached.touch_links]
        starts.append(len(kinds))
    G = len(starts) - 1
    return (np.array(kinds, dtype=np.int64), np.array(dims, dtype=float).reshape(-1, 3),
            np.array(joint, dtype=np.int64), _rigid(np.array(local, dtype=float).reshape(-1, 4, 4)),
            np.array(pairs, dtype=np.int64).reshape(-1, 2), np.array(starts, dtype=np.int64),
            np.zeros(G + 1, dtype=np.int64), np.empty((0, 3)))


def mesh_hull(mesh: Mesh) -> np.ndarray:
    """The vertices (H, 3) [m, mesh frame] of the convex hull of `mesh` (all its vertices where qhull
    finds no hull, e.g. a flat mesh: GJK's support over them is the same)."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        return np.ascontiguousarray(mesh.vertices[ConvexHull(mesh.vertices).vertices])
    except (QhullError, ValueError):
        return np.ascontiguousarray(np.unique(mesh.vertices, axis=0))


class FastWorld:
    """The arrays the kernels read, for one robot, scene, carried object and padding.

    `arrays` names them; `world` is the pair of flat arrays (`pack_world`) every kernel takes last: the robot (limits, kinematic tree, moving shapes and
    their self-collision pairs; cylinders capped by spheres merged into capsules), the static shapes
    and their broadphase grid (`static_grid`).
    """

    def __init__(self, robot: Robot, scene: Scene, attached: AttachedObject | None, padding_m: float = 0.0):
        tree = robot.kinematic_tree()
        _, shapes, pairs = moving_shapes(robot, attached)
        # a carried object rides on the TCP: its joint is the TCP's, its placement the TCP's times its pose
        carried = [tree["tcp_placement"] @ attached.pose] if attached is not None else []
        joints = list(tree["geom_joint"]) + [tree["tcp_joint"]] * len(carried)
        locals_ = list(tree["geom_placement"]) + carried
        if robot.sphere_model is not None:  # the robot's own sphere model: a group of spheres per link
            m_kind, m_dims, m_joint, m_local, pairs, group_start, g_hull, h_vertices = sphere_model_parts(
                robot, attached, tree)
        else:
            m_kind, m_dims, m_joint, m_local, pairs, group_start, g_hull, h_vertices = _primitive_parts(
                shapes, joints, locals_, pairs, robot.sphere_fit)
        if robot.sphere_model is None and not any(isinstance(shape, Mesh) for shape in shapes):
            # primitives only: capped cylinders become capsules, each its own group
            m_kind, m_dims, m_joint, m_local, pairs, _ = merge_capsules(m_kind, m_dims, m_joint, m_local, pairs)
            group_start = np.arange(len(m_kind) + 1, dtype=np.int64)
            g_hull = np.zeros(len(m_kind) + 1, dtype=np.int64)
        if any(isinstance(o.shape, Mesh) for o in scene):
            raise InputError("the fast backend takes primitive obstacles only (boxes, spheres, capsules, cylinders); "
                             "use backend='fcl' for mesh obstacles")
        st = [kernel_shape(o.shape, padding_m) for o in scene]
        s_kind = np.array([k for k, _ in st], dtype=np.int64)
        s_dims = np.array([d for _, d in st], dtype=float).reshape(-1, 3)
        s_pose = _rigid(np.array([o.pose for o in scene], dtype=float).reshape(-1, 4, 4))
        s_lo, s_hi = np.empty((len(st), 3)), np.empty((len(st), 3))
        for i in range(len(st)):
            K.aabb_into(s_kind, s_dims, s_pose, i, s_lo, s_hi)
        g_joint, g_center, g_radius = group_spheres(m_kind, m_dims, m_joint, m_local, group_start)
        reach = float(g_radius.max()) if len(g_radius) else 0.0
        grid, grid_dims, cell_start, cell_items = static_grid(s_lo, s_hi, reach)
        placements = _rigid(tree["placements"])
        self.arrays = dict(
            lower=robot.lower - JOINT_LIMIT_TOLERANCE, upper=robot.upper + JOINT_LIMIT_TOLERANCE,
            parents=tree["parents"], placements=placements, placement_pure=_translates_only(placements),
            kinds=tree["kinds"], axes=tree["axes"], qidx=tree["qidx"], q_scale=tree["q_scale"],
            q_offset=tree["q_offset"], base=_rigid(robot.base_pose[None]),
            m_kind=m_kind, m_dims=m_dims, m_joint=m_joint, m_local=m_local, m_pure=_translates_only(m_local),
            s_kind=s_kind, s_dims=s_dims, s_pose=s_pose, s_lo=s_lo, s_hi=s_hi, grid=grid, grid_dims=grid_dims,
            cell_start=cell_start, cell_items=cell_items, pairs=pairs, group_start=group_start, g_joint=g_joint,
            g_center=g_center, g_radius=g_radius, g_hull=g_hull, h_vertices=h_vertices)
        self.world = pack_world(self.arrays)
        self.dof = robot.dof
        #: the C block kernel's world where this is a sphere world and the robot fits its stack
        self.rake = None
        if robot.dof <= MAX_C_DOF and sphere_world(K.unpack_world(*self.world)):
            self.rake = SphereWorldC(self.arrays)
        self._warm_up(robot.home)

    def _warm_up(self, q: np.ndarray) -> None:
        """Compile (first time) or load (numba's disk cache) every kernel now, not in a planning call."""
        self.check(q[None])
        self.state(q)
        self.motion_at(q, q, np.ones_like(q), 1, False)
        self.motions_from(q, q[None], np.ones(1, dtype=np.int64), True)
        self.path(np.array([q, q]), np.ones(1, dtype=np.int64))

    def check(self, Q: np.ndarray, stop_at_first: bool = False) -> tuple[np.ndarray, int]:
        """(valid (N,) bool, rows evaluated) for configurations Q (N, dof)."""
        Q = np.ascontiguousarray(Q, dtype=float)
        out = np.zeros(len(Q), dtype=np.bool_)
        evaluated = K.check_states(Q, stop_at_first, out, *self.world)
        return out, int(evaluated)

    def state(self, q: np.ndarray) -> bool:
        """Whether the configuration q (dof,) float array is valid (one state evaluated)."""
        return bool(K.check_state(np.ascontiguousarray(q, dtype=float), *self.world))

    def motion_at(self, q1: np.ndarray, q2: np.ndarray, step: np.ndarray, max_steps: int,
                  skip_end: bool) -> tuple[bool, int, int]:
        """(valid, states evaluated, steps) of the motion q1 -> q2 at joint steps `step` (dof,): see
        `_kernels.check_motion_at` (an end outside the limits: invalid, one state; more than
        `max_steps` steps: nothing evaluated)."""
        valid, evaluated, steps = K.check_motion_at(q1, q2, step, max_steps, skip_end, *self.world)
        return bool(valid), int(evaluated), int(steps)

    def motions_from(self, q1: np.ndarray, targets: np.ndarray, steps: np.ndarray,
                     skip_end: bool) -> tuple[np.ndarray, np.ndarray]:
        """(valid (M,), states evaluated (M,)) of the motions q1 -> targets[i] of steps[i] steps."""
        valid = np.zeros(len(targets), dtype=np.bool_)
        evaluated = np.zeros(len(targets), dtype=np.int64)
        K.check_motions_from(q1, np.ascontiguousarray(targets, dtype=float), steps, skip_end, valid, evaluated,
                             *self.world)
        return valid, evaluated

    def path(self, path: np.ndarray, steps: np.ndarray) -> tuple[int, int]:
        """(-1 if valid, -2 for an invalid first state, else the first invalid segment; states evaluated):
        the C block kernel's answer where it serves this world (the same verdicts, in block order), else
        `_kernels.check_path`'s."""
        if self.rake is not None and self.rake.available:
            return self.rake.path(path, steps)
        result, evaluated = K.check_path(np.ascontiguousarray(path, dtype=float), steps, *self.world)
        return int(result), int(evaluated)
