"""The fast backend against python-fcl: same kinematics, never a missed contact, same planning outcomes."""

from pathlib import Path

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.collision import _kernels as K
from harvestbench.collision._fast import FastWorld, merge_capsules
from harvestbench.collision._throughput import compare_backends
from harvestbench._resources import scenarios_dir
from _limits import GENEROUS_LIMIT_S

SCENARIOS = sorted(p.stem for p in scenarios_dir().glob("*.yaml"))


@pytest.mark.slow
@pytest.mark.parametrize("name", ["rv_e2_slide", "rv_e2", "planar_2r", "panda_spheres", "panda"])
def test_compiled_kinematics_match_pinocchio(name, rng):
    robot = hb.load_robot(name, base_pose=hb.pose([0.3, -0.2, 0.1], [0.1, 0.0, 0.7]))
    world = FastWorld(robot, hb.Scene(), None).world
    Q = robot.random_configurations(20, rng)
    frames = K.joint_frames(Q, *world)
    for q, out in zip(Q, frames):
        assert np.abs(out - robot.joint_poses(q)[:, :3]).max() < 1e-12


@pytest.mark.slow
@pytest.mark.parametrize("name", SCENARIOS)
def test_the_backends_agree_on_every_shipped_scenario(name):
    """Uniform samples, and samples around the goal (where the gripper is near the obstacles: the
    can tops of cans_top_grasp, the stems of the harvest scenes). Primitive robots are tested exactly;
    a mesh robot's spheres bulge out of the meshes (panda_shelf: 1.4 % false positives, uniform)."""
    s = hb.load_scenario(name)
    meshes = any(isinstance(g.shape, hb.Mesh) for g in s.robot.geometries)
    for around in (None, s.goal):
        result = compare_backends(s.checker(backend="fast"), samples=1500, seed=7, around=around)
        assert result["misses"] == 0, result
        assert result["false_positive_rate"] <= (0.03 if meshes else 0.0005), result


@pytest.mark.slow
def test_a_gripper_above_a_can_is_free_on_both_backends_and_was_not_on_the_first_kernels():
    import importlib.util

    path = Path(__file__).parents[1] / "docs" / "history" / "kernels_v1.py"  # history, outside the package
    module_spec = importlib.util.spec_from_file_location("kernels_v1", path)
    kernels_v1 = importlib.util.module_from_spec(module_spec)
    module_spec.loader.exec_module(kernels_v1)
    FirstKernelWorld = kernels_v1.FirstKernelWorld

    s = hb.load_scenario("cans_top_grasp")
    fcl, fast = s.checker(backend="fcl"), s.checker(backend="fast")
    assert fcl.clearance(s.goal) == pytest.approx(0.010, abs=1e-6)  # 10 mm above the can's flat top
    assert fcl.is_valid(s.goal) and fast.is_valid(s.goal)
    assert not FirstKernelWorld(fcl).check(s.goal[None])[0]  # a cylinder as a capsule: a false contact
    for lift in (0.009, 0.011):  # raise the cans 1 mm short of the gripper, then 1 mm into it
        cans = hb.Scene([hb.Obstacle(o.name, o.kind, o.shape, hb.pose(o.pose[:3, 3] + [0, 0, lift]))
                         for o in s.scene if o.kind == "other"])
        verdicts = {hb.CollisionChecker(s.robot, cans, backend=b).is_valid(s.goal) for b in ("fcl", "fast")}
        assert verdicts == {lift < 0.010}, lift


PAIR_SHAPES = {"box": hb.Box((0.12, 0.05, 0.2)), "sphere": hb.Sphere(0.04), "capsule": hb.Capsule(0.03, 0.15),
               "cylinder": hb.Cylinder(0.035, 0.12), "disc": hb.Cylinder(0.06, 0.01), "rod": hb.Cylinder(0.005, 0.4)}


@pytest.mark.parametrize("first", sorted(PAIR_SHAPES))
def test_every_pair_of_primitives_agrees_with_python_fcl(first):
    """Random poses of two shapes close to each other (half of them touching): the compiled pair
    test against python-fcl's collide, for every pair of kinds."""
    import fcl

    from harvestbench.collision import _kernels as K
    from harvestbench.collision._fast import kernel_shape
    from harvestbench.collision._fcl import fcl_geometry

    rng = np.random.default_rng(sorted(PAIR_SHAPES).index(first))
    for second in sorted(PAIR_SHAPES):
        a, b = PAIR_SHAPES[first], PAIR_SHAPES[second]
        (ka, da), (kb, db) = kernel_shape(a), kernel_shape(b)
        misses = false_contacts = touching = 0
        for _ in range(400):
            T = [hb.pose(rng.uniform(-0.12, 0.12, 3) * (k == 1), rng.uniform(-np.pi, np.pi, 3)) for k in range(2)]
            objs = [fcl.CollisionObject(fcl_geometry(shape), fcl.Transform(t[:3, :3], t[:3, 3])) for shape, t in zip((a, b), T)]
            reference = fcl.collide(objs[0], objs[1], fcl.CollisionRequest(), fcl.CollisionResult()) > 0
            poses = np.ascontiguousarray(np.array(T)[:, :3, :])
            verdict = K.shapes_touch(ka, K.pose_of(poses, 0), tuple(da), kb, K.pose_of(poses, 1), tuple(db))
            misses += reference and not verdict
            false_contacts += verdict and not reference
            touching += reference
        assert misses == 0, (first, second)
        assert false_contacts <= 2, (first, second, false_contacts)  # pairs within rounding of touching
        assert 20 < touching < 380, (first, second, touching)  # the sample covers both outcomes



@pytest.mark.parametrize("cylinder", ["cylinder", "disc", "rod"])
def test_cylinder_flat_ends_agree_with_python_fcl_within_a_tenth_of_a_millimetre(cylinder):
    """Every kind of shape, at a random orientation and a random offset across the face, slid along a
    cylinder's axis until python-fcl says it leaves the flat end (bisection): 0.1 mm inside the fast
    backend reports the contact (never a miss), 0.1 mm outside it reports none (no false contact)."""
    import fcl

    from harvestbench.collision._fast import kernel_shape
    from harvestbench.collision._fcl import fcl_geometry

    rng = np.random.default_rng(11)
    cyl = PAIR_SHAPES[cylinder]
    kc, dc = kernel_shape(cyl)
    identity = np.ascontiguousarray(np.eye(4)[:3])
    for name, other in sorted(PAIR_SHAPES.items()):
        ko, do = kernel_shape(other)
        for _ in range(25):
            rotation = hb.pose([0, 0, 0], rng.uniform(-np.pi, np.pi, 3))[:3, :3]
            lateral = rng.uniform(-1, 1, 2) * cyl.radius * 0.7
            side = rng.choice([-1.0, 1.0])

            def placed(t):
                return np.column_stack([rotation, [lateral[0], lateral[1], side * t]])

            def fcl_touch(t):
                objs = [fcl.CollisionObject(fcl_geometry(cyl), fcl.Transform()),
                        fcl.CollisionObject(fcl_geometry(other), fcl.Transform(rotation, placed(t)[:, 3]))]
                return fcl.collide(objs[0], objs[1], fcl.CollisionRequest(), fcl.CollisionResult()) > 0

            inside, outside = 0.0, 2.0  # touching at the centre, apart 2 m away
            for _ in range(40):
                mid = 0.5 * (inside + outside)
                inside, outside = (mid, outside) if fcl_touch(mid) else (inside, mid)
            for t, expected in ((inside - 1e-4, True), (outside + 1e-4, False)):
                pose = np.ascontiguousarray(placed(t))[None]
                verdict = K.shapes_touch(kc, K.pose_of(identity[None], 0), tuple(dc), ko, K.pose_of(pose, 0), tuple(do))
                assert verdict == expected, (cylinder, name, t, expected)

def test_boxes_and_spheres_are_exact():
    # paper_2dof and no_path have only boxes: the backends agree on every configuration
    for name in ("paper_2dof", "no_path"):
        s = hb.load_scenario(name)
        assert compare_backends(s.checker(), samples=3000, seed=1)["agree"] == 3000
    planar = hb.load_robot("planar_2r")
    ball = hb.Scene([hb.Obstacle("ball", "fruit", hb.Sphere(0.05), hb.pose([0.7, 0.02 + 0.05 + 0.0005, 0.0]))])
    for backend in ("fcl", "fast"):
        assert hb.CollisionChecker(planar, ball, backend=backend).is_valid(np.zeros(2))
        assert not hb.CollisionChecker(planar, ball, backend=backend, padding_m=0.001).is_valid(np.zeros(2))


def test_constructed_cases_on_the_fast_backend(rv_e2):
    checker = hb.CollisionChecker(rv_e2, hb.Scene(), backend="fast")
    assert checker.is_valid(np.radians([0, 0, 90, 0, 90, 0]))
    assert not checker.is_valid(np.radians([0, 0, 160, 0, 0, 0]))       # self-collision
    assert not checker.is_valid(np.radians([0, 0, 90, 0, 130, 0]))      # beyond a joint limit
    assert "upper_arm touches link forearm" in checker.explain(np.radians([0, 0, 160, 0, 0, 0]))
    crate = hb.Scene([hb.Obstacle("crate", "crate", hb.Box((0.1, 0.1, 0.1)), hb.pose([0.27, 0, 0.10]))])
    fruit = hb.AttachedObject("cucumber", hb.Cylinder(0.021, 0.30), hb.pose([0, 0, 0.15]), touch_links=("flange",))
    q = np.radians([0, 0, 90, 0, 90, 0])
    assert hb.CollisionChecker(rv_e2, crate, backend="fast").is_valid(q)
    assert not hb.CollisionChecker(rv_e2, crate, fruit, backend="fast").is_valid(q)


def test_motion_checks_and_counters_match(planar):
    scene = hb.Scene([hb.Obstacle("cube", "other", hb.Box((0.02, 0.02, 0.02)), hb.pose([0.7, 0.0, 0.0]))])
    fcl, fast = (hb.CollisionChecker(planar, scene, backend=b) for b in ("fcl", "fast"))
    q1, q2 = np.radians([-30, 0]), np.radians([30, 0])
    assert fcl.is_motion_valid(q1, q2) == fast.is_motion_valid(q1, q2) is False
    assert fcl.last_valid_on_motion(q1, q2) == fast.last_valid_on_motion(q1, q2)
    assert fcl.states_checked == fast.states_checked
    free = np.radians([-30, -90])
    assert fast.is_motion_valid(q1, free) and fast.is_path_valid(np.array([q1, free]))


@pytest.mark.slow
@pytest.mark.parametrize("name, planners", [
    ("paper_2dof", ["astar", "rrt_connect", "prm", "bit_star"]),
    ("no_path", ["astar", "rrt_connect"]),
    ("paper_6dof", ["rrt_connect", "prm", "bit_star"]),
    ("harvest_approach", ["rrt_connect", "prm", "bit_star"]),
    ("harvest_retreat", ["rrt_connect", "prm", "bit_star"]),
    ("panda_shelf", ["rrt_connect", "bit_star"]),
    ("cans_top_grasp", ["rrt_connect", "bit_star"]),
])
def test_every_planner_has_the_same_outcome_on_both_backends(name, planners):
    s = hb.load_scenario(name)
    for planner in planners:
        limit = 1.0 if name == "no_path" else GENEROUS_LIMIT_S
        options = {"resolution_deg": 10.0} if planner == "astar" and name == "no_path" else {}
        outcomes = [hb.make_planner(planner, s.context(backend=b), **options).plan(
            s.start, s.goal, time_limit_s=limit, seed=1).success for b in ("fcl", "fast")]
        assert outcomes[0] == outcomes[1] == s.expected.get("solvable", True), planner


def test_astar_finds_the_same_optimal_cost_and_counts_the_same_with_batched_expansion():
    s = hb.load_scenario("paper_2dof")
    results = [hb.make_planner("astar", s.context(backend=b), direction=d).plan(s.start, s.goal)
               for b in ("fcl", "fast") for d in ("forward", "backward")]
    assert all(r.success for r in results)
    assert len({round(r.details["cost"], 9) for r in results}) == 1
    for fcl, fast in ((results[0], results[2]), (results[1], results[3])):
        assert fcl.iterations == fast.iterations
        assert fcl.states_checked == fast.states_checked  # one meaning on both backends
        assert fcl.details["nodes_checked"] == fast.details["nodes_checked"]
    assert results[0].iterations == 149 and results[1].iterations == 107  # Fig. 7, as in the README


def test_batched_motion_checks_count_like_one_by_one_checks(planar, rng):
    scene = hb.Scene([hb.Obstacle("post", "post", hb.Box((0.1, 0.1, 1.0)), hb.pose([0.6, 0.3, 0.0]))])
    fcl, fast = (hb.CollisionChecker(planar, scene, backend=b) for b in ("fcl", "fast"))
    q1, targets = np.zeros(2), planar.random_configurations(30, rng)
    for check_end in (True, False):
        expected = np.array([fcl.is_motion_valid(q1, q2, check_end) for q2 in targets])
        before_fcl = fcl.states_checked
        assert np.array_equal(fcl.are_motions_valid(q1, targets, check_end), expected)
        assert np.array_equal(fast.are_motions_valid(q1, targets, check_end), expected)
        assert fast.states_checked == fcl.states_checked - before_fcl
        fast.reset_counters()
    assert 0 < expected.sum() < len(expected)


def _frame(origin, z_axis=(0.0, 0.0, 1.0)) -> np.ndarray:
    """A (3, 4) placement at `origin` whose z axis is `z_axis` (unit)."""
    z = np.asarray(z_axis, dtype=float)
    x = np.cross(z, [0.0, 1.0, 0.0] if abs(z[1]) < 0.9 else [1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z, origin])


def test_a_cylinder_capped_by_two_spheres_becomes_one_capsule_and_nothing_else_merges():
    """Cylinder 0 (r 0.05, half length 0.1, along (0.6, 0.8, 0)) with spheres 1, 2 on its end centres
    merges; sphere 4 is 1 micron off cylinder 3's end and sphere 5 has another radius: no merge there."""
    axis = np.array([0.6, 0.8, 0.0])
    c0, c3 = np.array([0.1, 0.2, 0.3]), np.array([-0.4, 0.0, 0.2])
    kinds = np.array([K.CYLINDER, K.SPHERE, K.SPHERE, K.CYLINDER, K.SPHERE, K.SPHERE])
    dims = np.array([[0.05, 0.1, 0], [0.05, 0, 0], [0.05, 0, 0], [0.04, 0.2, 0], [0.04, 0, 0], [0.041, 0, 0]])
    local = np.array([_frame(c0, axis), _frame(c0 + 0.1 * axis), _frame(c0 - 0.1 * axis), _frame(c3),
                      _frame(c3 + [0, 0, 0.2 + 1e-6]), _frame(c3 - [0, 0, 0.2])])
    joint = np.array([1, 1, 1, 2, 2, 2])
    all_pairs = np.array([(a, b) for a in range(3) for b in range(3, 6)])
    k, d, j, loc, pairs, group = merge_capsules(kinds, dims, joint, local, all_pairs)
    assert list(k) == [K.CAPSULE, K.CYLINDER, K.SPHERE, K.SPHERE]
    assert np.allclose(d[0], [0.05, 0.1, 0]) and list(j) == [1, 2, 2, 2]
    assert np.allclose(loc[0], local[0]) and list(group) == [0, 0, 0, 1, 2, 3]
    assert sorted(map(tuple, pairs)) == [(0, 1), (0, 2), (0, 3)]
    # a pair to only one member of the group: the groups do not fit the pairs, nothing merges
    unchanged = merge_capsules(kinds, dims, joint, local, all_pairs[1:])
    assert list(unchanged[0]) == list(kinds) and list(unchanged[5]) == list(range(6))


@pytest.mark.slow
def test_the_panda_s_capped_cylinders_are_capsules_with_the_same_verdicts(rng):
    """example-robot-data's sphere-and-cylinder Panda, merged (fewer shapes and pairs), against python-fcl."""
    robot = hb.load_robot("panda_spheres")
    fast = FastWorld(robot, hb.Scene(), None)
    from harvestbench.collision._fcl import moving_shapes
    _, shapes, pairs = moving_shapes(robot, None)
    assert len(fast.arrays["m_kind"]) < len(shapes) and len(fast.arrays["pairs"]) < len(pairs)
    assert (fast.arrays["m_kind"] == K.CAPSULE).sum() >= 5
    Q = robot.random_configurations(3000, rng)
    fcl = hb.CollisionChecker(robot, hb.Scene(), backend="fcl")
    assert list(fast.check(Q)[0]) == [fcl.is_valid(q) for q in Q]


def test_the_broadphase_grid_lists_every_static_a_moving_box_can_overlap(rng):
    """Random static boxes and random moving boxes of half extent up to `reach`: every overlapping
    (moving, static) pair is listed in the cell of the moving box's centre, and a centre outside the
    grid overlaps nothing."""
    from harvestbench.collision._fast import static_grid

    centre = rng.uniform(-1, 1, (60, 3))
    half = rng.uniform(0.001, 0.3, (60, 3))
    lo, hi = centre - half, centre + half
    reach = 0.15
    grid, dims, start, items = static_grid(lo, hi, reach)
    for _ in range(4000):
        c, h = rng.uniform(-1.6, 1.6, 3), rng.uniform(0, reach, 3)
        overlapping = set(np.flatnonzero(np.all((c - h <= hi) & (c + h >= lo), axis=1)))
        cell = np.floor((c - grid[:3]) / grid[3]).astype(int)
        if np.any(cell < 0) or np.any(cell >= dims):
            assert not overlapping
            continue
        flat = (cell[0] * dims[1] + cell[1]) * dims[2] + cell[2]
        assert overlapping <= set(items[start[flat]:start[flat + 1]].tolist())


def _capsule_between(p0, p1) -> np.ndarray:
    """The pose of a capsule whose core runs from p0 to p1."""
    z = (p1 - p0) / np.linalg.norm(p1 - p0)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = np.column_stack([x, np.cross(z, x), z]), 0.5 * (p0 + p1)
    return T


@pytest.mark.parametrize("length, angle", [(1e-3, 0.03), (2e-3, 0.007), (1e-2, 3e-4), (0.3, 1e-7), (1e-4, 1.0)])
def test_nearly_parallel_capsules_that_overlap_are_in_contact(length, angle):
    """Short, nearly parallel cores (where the closed form of the segment distance loses precision):
    radii set so that the capsules overlap by half the gap between their closest and farthest ends."""
    gap = 0.01
    p0, p1 = np.zeros(3), np.array([length, 0.0, 0.0])
    q0, q1 = np.array([0.0, gap, 0.0]), np.array([length * np.cos(angle), gap - length * np.sin(angle), 0.0])
    radius = 0.25 * (2 * gap - length * np.sin(angle))  # the sum: midway between the least and largest distance
    poses = np.ascontiguousarray(np.array([_capsule_between(p0, p1), _capsule_between(q0, q1)])[:, :3, :])
    ka, da = K.CAPSULE, (radius, length / 2, 0.0)
    assert K.shapes_touch(ka, K.pose_of(poses, 0), da, ka, K.pose_of(poses, 1), da)
    far = poses.copy()
    far[1, 1, 3] += gap  # and apart once moved away by the gap
    assert not K.shapes_touch(ka, K.pose_of(far, 0), da, ka, K.pose_of(far, 1), da)


def test_nan_and_strided_configurations_on_the_trusted_and_public_paths(planar):
    box = hb.Scene([hb.Obstacle("room", "other", hb.Box((10.0, 10.0, 0.1)), hb.pose([0, 0, -1.0]))])
    fast = hb.CollisionChecker(planar, box, backend="fast")
    assert not fast.is_valid_trusted(np.array([np.nan, 0.0]))
    assert not fast.is_motion_valid_trusted(np.zeros(2), np.array([np.nan, 0.0]))
    Q = np.asfortranarray(np.zeros((3, 2)))
    assert fast.is_valid(Q[0]) and fast.is_valid_trusted(Q[1])


@pytest.mark.slow
def test_fitted_spheres_cover_every_vertex_and_surface_point_of_the_panda_meshes():
    from harvestbench.collision._spheres import coverage_margin, fit_spheres

    robot = hb.load_robot("panda")
    meshes = [g.shape for g in robot.geometries if isinstance(g.shape, hb.Mesh)]
    assert len(meshes) >= 9
    for mesh in meshes:
        centres, radii = fit_spheres(mesh)
        assert coverage_margin(mesh, centres, radii) >= 0.0
        d = np.linalg.norm(mesh.vertices[:, None, :] - centres[None], axis=2)
        assert np.all((d <= radii[None]).any(axis=1))  # every vertex inside a sphere


@pytest.mark.slow
def test_the_sphere_model_never_misses_a_contact_of_the_mesh_panda():
    """Seeded samples around a shelf of cans, against python-fcl's triangle meshes."""
    robot = hb.load_robot("panda")
    shelf = hb.load_scenario("panda_shelf").scene
    fast = hb.CollisionChecker(robot, shelf, backend="fast")
    fcl = hb.CollisionChecker(robot, shelf, backend="fcl")
    Q = robot.random_configurations(600, np.random.default_rng(5))
    fast_valid = fast.is_valid_batch(Q)
    fcl_valid = np.array([fcl.is_valid(q) for q in Q])
    assert not np.any(fast_valid & ~fcl_valid)  # no miss
    assert fcl_valid.sum() > 100 and (~fcl_valid).sum() > 50  # the sample has both outcomes
    # the spheres alone call contacts that the meshes do not have; the convex hulls decide those
    import harvestbench.collision._fast as fast_module

    hull = fast_module.mesh_hull
    try:
        fast_module.mesh_hull = lambda mesh: np.empty((0, 3))
        spheres_valid = hb.CollisionChecker(robot, shelf, backend="fast").is_valid_batch(Q)
    finally:
        fast_module.mesh_hull = hull
    assert not np.any(spheres_valid & ~fcl_valid) and (fcl_valid & ~spheres_valid).sum() > 0
    assert (fcl_valid & ~fast_valid).sum() <= 0.01 * fcl_valid.sum() < (fcl_valid & ~spheres_valid).sum()


@pytest.mark.slow
def test_fitted_spheres_cover_a_test_mesh_of_long_thin_and_small_triangles():
    """A 40 cm sliver, a tetrahedron and a tiny triangle in one mesh: every vertex and surface point covered."""
    from harvestbench.collision._spheres import coverage_margin, fit_spheres

    v = [[0, 0, 0], [0.4, 0.001, 0], [0.2, 0.003, 0.002], [0.1, 0.1, 0.1], [0.2, 0.1, 0.1], [0.1, 0.2, 0.1],
         [0.1, 0.1, 0.2], [0.5, 0.5, 0.5], [0.5001, 0.5, 0.5], [0.5, 0.5001, 0.5]]
    t = [[0, 1, 2], [3, 4, 5], [3, 4, 6], [3, 5, 6], [4, 5, 6], [7, 8, 9]]
    mesh = hb.Mesh(v, t, "test")
    for excess, count in ((0.004, 160), (0.05, 4), (0.002, 8)):
        centres, radii = fit_spheres(mesh, excess, count)
        assert len(radii) <= count and coverage_margin(mesh, centres, radii) >= 0.0
        assert np.all((np.linalg.norm(mesh.vertices[:, None] - centres[None], axis=2) <= radii[None]).any(axis=1))


def _cube_mesh_files(folder, half=(0.1, 0.05, 0.03)):
    """A box of half extents `half` [m] as an OBJ and an ASCII STL file, triangles wound outward."""
    V = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float) * half
    faces = [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6], [0, 2, 6],
             [0, 6, 4], [1, 5, 7], [1, 7, 3]]
    faces = [f if np.cross(V[f[1]] - V[f[0]], V[f[2]] - V[f[0]]) @ V[f].mean(axis=0) > 0 else [f[0], f[2], f[1]]
             for f in faces]
    (folder / "cube.obj").write_text("".join(f"v {x} {y} {z}\n" for x, y, z in V)
                                     + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces))
    facets = []
    for f in faces:
        n = np.cross(V[f[1]] - V[f[0]], V[f[2]] - V[f[0]])
        n = n / np.linalg.norm(n)
        facets.append(f" facet normal {n[0]} {n[1]} {n[2]}\n  outer loop\n"
                      + "".join(f"   vertex {x} {y} {z}\n" for x, y, z in V[f]) + "  endloop\n endfacet\n")
    (folder / "cube.stl").write_text("solid cube\n" + "".join(facets) + "endsolid cube\n")


@pytest.mark.slow
@pytest.mark.parametrize("ext", ["stl", "obj"])
def test_a_convex_mesh_link_from_stl_or_obj_gets_python_fcl_s_verdicts_on_the_fast_backend(tmp_path, ext):
    """A box-shaped mesh link swept through boxes, spheres and cylinders: the fitted spheres, then the
    mesh's convex hull, give exactly python-fcl's verdicts on the triangles (the mesh is convex)."""
    _cube_mesh_files(tmp_path)
    (tmp_path / "arm.urdf").write_text(f"""<robot name="cube_arm"><link name="base"/>
      <link name="arm"><collision><origin xyz="0.3 0 0" rpy="0.2 0.1 0"/>
        <geometry><mesh filename="cube.{ext}"/></geometry></collision></link>
      <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" velocity="1" effort="1"/></joint></robot>""")
    robot = hb.load_robot(tmp_path / "arm.urdf")
    assert [type(g.shape) for g in robot.geometries] == [hb.Mesh] and len(robot.geometries[0].shape.triangles) == 12
    rng = np.random.default_rng(0)
    place = lambda: hb.pose(rng.uniform(-0.4, 0.4, 3) * [1, 1, 0.2], rng.uniform(-1, 1, 3))
    scene = hb.Scene([hb.Obstacle(f"s{i}", "other", hb.Sphere(0.03), place()) for i in range(6)]
                     + [hb.Obstacle(f"b{i}", "other", hb.Box([0.05, 0.08, 0.04]), place()) for i in range(3)]
                     + [hb.Obstacle(f"c{i}", "other", hb.Cylinder(0.02, 0.3), place()) for i in range(3)])
    Q = np.linspace(-3, 3, 2000)[:, None]
    fast = hb.CollisionChecker(robot, scene, backend="fast").is_valid_batch(Q)
    fcl = hb.CollisionChecker(robot, scene, backend="fcl")
    reference = np.array([fcl.is_valid(q) for q in Q])
    assert 200 < reference.sum() < 1800  # both outcomes, with many transitions in between
    assert np.array_equal(fast, reference)
