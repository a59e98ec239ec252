"""MotionBenchMaker's real Panda set as shipped, the sphere model of `panda_mbm`, the block kernel and
the planners on it (issue 25)."""

import threading
from pathlib import Path

import numpy as np
import pytest

import harvestbench as hb
from harvestbench import RobotModelError
from harvestbench.benchmark._mbm import endpoint_counts, load_mbm, mbm_scenes
from harvestbench.collision import CollisionChecker
from harvestbench.collision import _block as B
from harvestbench.collision import _kernels as K
from harvestbench.collision import _rake as R
from harvestbench.collision._throughput import compare_backends

SCENES = ("bookshelf_small_panda", "bookshelf_tall_panda", "bookshelf_thin_panda", "box_panda", "cage_panda",
          "table_pick_panda", "table_under_pick_panda")


@pytest.fixture(scope="module")
def first_problems():
    return {scene: problems[0].scenario for scene, problems in load_mbm(3).items()}


def c_variants():
    """The C kernel's variants this machine runs (their lanes: 8 AVX-512, 4 AVX2, 2 any), each in turn in
    use while the loop body runs; the widest again afterwards."""
    runs = sorted({R.use_vector_lanes(lanes) for lanes in (8, 4, 2)}, reverse=True)
    try:
        for lanes in runs:
            assert R.use_vector_lanes(lanes) == lanes == R.vector_lanes()
            yield lanes
    finally:
        R.use_vector_lanes(0)


@pytest.mark.slow
def test_the_shipped_set_loads_and_its_endpoints_are_counted_per_backend(capsys):
    assert tuple(mbm_scenes()) == SCENES
    counts = endpoint_counts()
    assert sum(c.problems for c in counts) == 700 and sum(c.imported for c in counts) == 700
    with capsys.disabled():
        print("\nscene | problems | starts and goals valid: meshes (python-fcl) | sphere model (fast)")
        for c in counts:
            print(f"{c.scene} | {c.imported} | {c.valid_meshes}/{2 * c.imported} | {c.valid_spheres}/{2 * c.imported}")
            for line in c.sphere_only + c.mesh_only:
                print("   ", line)
    for c in counts:
        # every start and goal the meshes reject and the spheres accept is reported with its contact
        assert c.valid_spheres + len(c.mesh_only) - len(c.sphere_only) == c.valid_meshes
        assert all(" touches " in line or "outside" in line for line in c.sphere_only)
        assert all("sphere model" in line for line in c.mesh_only)
    # the problems were made for this robot: its meshes accept every start and goal
    assert sum(c.valid_meshes for c in counts) == 1400


@pytest.mark.slow
def test_the_block_kernel_gives_the_one_at_a_time_verdict_on_100000_states_per_scene(first_problems):
    for scene, scenario in first_problems.items():
        F, I = scenario.context(backend="fast").planning.compiled_world
        rng = np.random.default_rng(25)
        Q = rng.uniform(scenario.robot.lower - 0.05, scenario.robot.upper + 0.05, size=(100_000, 7))
        one, block = np.zeros(len(Q), dtype=np.bool_), np.ones(len(Q), dtype=np.bool_)
        K.check_states(Q, False, one, F, I)
        B.check_states_block(Q, block, F, I)
        assert np.array_equal(one, block), f"{scene}: {np.count_nonzero(one != block)} verdicts differ"
        assert 0.3 < one.mean() < 0.95  # both verdicts occur often
        rake = scenario.context(backend="fast").planning._fast.rake
        assert rake is not None  # a sphere model: the C kernel's world
        for lanes in c_variants() if R.AVAILABLE else ():
            c = rake.states(Q)
            assert np.array_equal(one, c), (f"{scene}: the C kernel ({lanes} lanes) differs on "
                                            f"{np.count_nonzero(one != c)} states")


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_the_c_kernel_finds_the_first_invalid_segment_of_a_path_as_the_numba_kernel(first_problems):
    scenario = first_problems["table_pick_panda"]
    world = scenario.context(backend="fast").validation._fast
    rng = np.random.default_rng(4)
    answers = []
    for _ in range(60):
        path = np.vstack([scenario.start, scenario.start + rng.normal(0, 0.5, size=(3, 7))])
        path = np.clip(path, scenario.robot.lower, scenario.robot.upper)
        steps = np.array([12, 30, 7])
        numba = K.check_path(np.ascontiguousarray(path), steps, *world.world)
        for lanes in c_variants():
            assert world.rake.path(path, steps)[0] == numba[0], f"{lanes} lanes"
        answers.append(numba[0])
    assert len(set(answers)) >= 3  # valid paths, and paths invalid on different segments


def test_the_c_world_layout_round_trips(first_problems):
    arrays = first_problems["cage_panda"].context(backend="fast").planning._fast.arrays
    fields = R.sphere_world_fields(arrays)
    F, I = R.pack_sphere_world(fields)
    back, sizes = R.unpack_sphere_world(F, I)
    assert set(back) == {name for name, _ in R.SPHERE_WORLD}
    for name, _ in R.SPHERE_WORLD:
        assert np.array_equal(back[name], np.asarray(fields[name]).ravel()), name
    assert sizes == {"dof": 7, "joints": 8, "groups": 11, "spheres": 59, "statics": len(arrays["s_kind"]),
                     "pairs": len(arrays["pairs"])}


@pytest.mark.parametrize("scene", ["cage_panda", "harvest_approach"])
def test_the_numba_world_layout_round_trips_every_field(first_problems, scene):
    """`_fast.WORLD_FIELDS` is the one table of the numba kernels' packed world: every field comes back
    from `_kernels.unpack_world` with its values and shape, in the table's order (a mesh robot with
    hulls and a grid, and a sphere model)."""
    from harvestbench.collision import _fast

    scenario = first_problems[scene] if scene in first_problems else hb.load_scenario(scene)
    arrays = scenario.context(backend="fast").planning._fast.arrays
    F, I = _fast.pack_world(arrays)
    back = K.unpack_world(F, I)
    assert len(back) == len(_fast.WORLD_FIELDS)
    sizes = _fast.world_sizes(arrays)
    for (name, kind, shape), value in zip(_fast.WORLD_FIELDS, back):
        assert value.dtype == (np.float64 if kind == "F" else np.int64), name
        assert value.shape == _fast.field_shape(shape, sizes), name
        assert np.array_equal(value, np.asarray(arrays[name]).reshape(value.shape)), name
    with pytest.raises(ValueError, match="world field axes"):
        _fast.pack_world({**arrays, "axes": arrays["axes"][:, :2]})


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_the_c_and_numba_kernels_grow_the_same_trees(first_problems):
    """The planner calls the C kernel where it serves the world and the numba block kernel elsewhere:
    the same verdicts, so the same seed gives the same path either way."""
    scenario = first_problems["bookshelf_tall_panda"]
    paths = []
    for use_c in (True, False):
        context = scenario.context(backend="fast")
        if not use_c:
            context.planning._fast.rake = None
        result = hb.make_planner("rrt_connect_native", context).plan(scenario.start, scenario.goal,
                                                                     time_limit_s=300.0, seed=11)
        assert result.status is hb.PlanStatus.SOLVED
        paths.append(result.path)
    assert np.array_equal(paths[0], paths[1])


def test_without_the_library_the_stubs_answer_minus_one():
    import ctypes

    motion = ctypes.CFUNCTYPE(ctypes.c_int64, *[ctypes.c_uint64] * 5, ctypes.c_int64, ctypes.c_uint64,
                              ctypes.c_uint64)(R._motion_stub.address)
    assert motion(0, 0, 0, 0, 0, 0, 0, 0) == -1
    assert ctypes.CFUNCTYPE(ctypes.c_int64, ctypes.c_uint64)(R._work_stub.address)(0) == -1


@pytest.mark.parametrize("name", ["harvest_approach", "paper_6dof", "cans_top_grasp"])
def test_the_block_kernel_serves_primitive_robots_with_the_same_verdicts(name):
    scenario = hb.load_scenario(name)
    checker = scenario.context(backend="fast").planning
    F, I = checker.compiled_world
    Q = scenario.robot.random_configurations(20_000, np.random.default_rng(3))
    one, block = np.zeros(len(Q), dtype=np.bool_), np.ones(len(Q), dtype=np.bool_)
    K.check_states(Q, False, one, F, I)
    B.check_states_block(Q, block, F, I)
    assert np.array_equal(one, block)
    # a motion in block order has the verdict of the checker's own motion check
    for k in range(0, 200, 2):
        a, b = Q[k], Q[k + 1]
        valid, _ = B.check_motion_block(a, b, checker.joint_steps, False, F, I)
        assert valid == checker.is_motion_valid(a, b), k


def test_block_motions_match_the_checker_on_the_sphere_model(first_problems):
    scenario = first_problems["box_panda"]
    checker = scenario.context(backend="fast").planning
    F, I = checker.compiled_world
    rng = np.random.default_rng(7)
    starts = scenario.robot.random_configurations(300, rng)
    ends = starts + rng.normal(0, 0.4, size=starts.shape)
    ends = np.clip(ends, scenario.robot.lower, scenario.robot.upper)
    verdicts = []
    for a, b in zip(starts, ends):
        valid, evaluated = B.check_motion_block(a, b, checker.joint_steps, False, F, I)
        assert valid == checker.is_motion_valid(a, b)
        verdicts.append(valid)
        assert evaluated >= 1
    assert 0.1 < np.mean(verdicts) < 0.9


@pytest.mark.slow
def test_the_sphere_model_is_measured_against_the_meshes(first_problems, capsys):
    for scene, scenario in first_problems.items():
        agreement = compare_backends(scenario.checker(backend="fast"), samples=300, seed=1)
        with capsys.disabled():
            print(f"\n{scene}: spheres vs meshes on 300 states: misses {agreement['misses']}, false positives "
                  f"{agreement['false_positives']} ({100 * agreement['false_positive_rate']:.1f} % of the valid ones)")
        assert agreement["agree"] + agreement["misses"] + agreement["false_positives"] == agreement["samples"]
        assert agreement["agree"] >= 0.8 * agreement["samples"]


def test_panda_mbm_is_the_robot_the_problems_were_made_for():
    robot = hb.load_robot("panda_mbm")
    assert robot.dof == 7 and robot.sphere_model.count == 59
    assert robot.upper[3] == pytest.approx(0.0873) and robot.lower[3] == pytest.approx(-3.1416)
    fingers = robot.link_poses(robot.home)
    hand = fingers["panda_hand"]
    left = np.linalg.inv(hand) @ fingers["panda_leftfinger"]
    assert left[1, 3] == pytest.approx(0.065)  # the fingers fixed open at 0.065 m (a fixed joint with <mimic>)


def test_rrt_connect_native_solves_real_problems_with_paths_valid_when_rechecked(first_problems):
    for scene, scenario in first_problems.items():
        context = scenario.context(backend="fast")
        result = hb.make_planner("rrt_connect_native", context).plan(scenario.start, scenario.goal,
                                                                     time_limit_s=300.0, seed=2)
        assert result.status is hb.PlanStatus.SOLVED, (scene, result.message)
        assert result.revalidated
        assert context.validation.is_path_valid(result.path)


def test_the_portfolio_returns_a_valid_path_and_leaves_no_thread_running(first_problems):
    scenario = first_problems["cage_panda"]
    context = scenario.context(backend="fast")
    before = set(threading.enumerate())
    result = hb.make_planner("rrt_connect_portfolio", context, threads=3).plan(
        scenario.start, scenario.goal, time_limit_s=300.0, seed=5)
    assert set(threading.enumerate()) == before
    assert result.status is hb.PlanStatus.SOLVED and result.revalidated
    assert context.validation.is_path_valid(result.path)
    if not result.details["direct"]:
        assert result.details["threads"] == 3 and result.details["winner"] in (0, 1, 2)
        assert result.details["winner_seed"] == result.details["thread_seeds"][result.details["winner"]]
        assert result.details["thread_seeds"][0] == 5
    assert hb.planners.planner_entry("rrt_connect_portfolio").factory.reproducible is False


def test_a_timed_out_portfolio_stops_every_thread():
    scenario = hb.load_scenario("no_path")
    context = scenario.context(backend="fast")
    before = set(threading.enumerate())
    result = hb.make_planner("rrt_connect_portfolio", context, threads=2).plan(
        scenario.start, scenario.goal, time_limit_s=0.3, seed=0)
    assert result.status is hb.PlanStatus.TIMEOUT and result.planning_time_s >= 0.3
    assert set(threading.enumerate()) == before


# --------------------------------------------------------------------------- sphere models and mimic joints
def _arm(tmp_path: Path, extra_joint: str = "", limit: float = 2.0) -> Path:
    (tmp_path / "arm.urdf").write_text(f"""<robot name="arm">
  <link name="base"/><link name="l1"><collision><geometry><box size="0.1 0.1 0.5"/></geometry>
  <origin xyz="0 0 0.25"/></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
  <limit lower="{-limit}" upper="{limit}" velocity="1" effort="1"/></joint>{extra_joint}
</robot>""")
    return tmp_path / "arm.urdf"


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_the_c_kernel_agrees_over_the_whole_range_of_a_joint(tmp_path):
    """Joint limits go to +-100 rad: the C kernel's sine and cosine hold over all of it (angles of 6 pi
    and more once escaped a polynomial valid for |x| <= 4)."""
    _arm(tmp_path, limit=30.0)
    (tmp_path / "spheres.yml").write_text("collision_spheres:\n  l1:\n    - {center: [0.4, 0, 0.1], radius: 0.05}\n")
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\ncollision_spheres: spheres.yml\n")
    robot = hb.load_robot(tmp_path / "config.yaml")
    ball = np.eye(4)
    ball[:3, 3] = [0.4, 0.0, 0.1]  # where the sphere is at q = 0 (mod 2 pi)
    checker = CollisionChecker(robot, hb.Scene([hb.Obstacle("ball", "other", hb.Sphere(0.02), ball)]), backend="fast")
    Q = np.concatenate([np.linspace(-30, 30, 20_001), [6 * np.pi, -6 * np.pi, 20.0, 8 * np.pi + 0.05]])[:, None]
    one = np.zeros(len(Q), dtype=np.bool_)
    K.check_states(np.ascontiguousarray(Q), False, one, *checker.compiled_world)
    assert np.array_equal(one, checker._fast.rake.states(Q))
    assert not one[-4] and not one[-3] and one[-2] and not one[-1]  # 6 pi: touching; 20 rad: 1.15 rad round


def test_a_curobo_sphere_model_is_the_fast_backends_geometry(tmp_path):
    _arm(tmp_path)
    (tmp_path / "spheres.yml").write_text("robot_cfg:\n  kinematics:\n    collision_spheres:\n      l1:\n"
                                          "        - {center: [0, 0, 0.25], radius: 0.08}\n"
                                          "        - {center: [0, 0, 0.9], radius: 0.05}\n"
                                          "        - {center: [0, 0, 0], radius: -1}\n")
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\ncollision_spheres: spheres.yml\n")
    robot = hb.load_robot(tmp_path / "config.yaml")
    assert robot.sphere_model.count == 2  # cuRobo's negative radius: a sphere not in use
    probe = np.eye(4)
    probe[:3, 3] = [0.0, 0.0, 0.9]
    scene = hb.Scene([hb.Obstacle("ball", "other", hb.Sphere(0.01), probe)])
    # the box stops at 0.5 m; the sphere model reaches 0.95 m: the fast backend checks the spheres
    assert CollisionChecker(robot, scene, backend="fcl").is_valid(np.zeros(1))
    assert not CollisionChecker(robot, scene, backend="fast").is_valid(np.zeros(1))


def test_sphere_models_that_do_not_fit_the_robot_are_named_errors(tmp_path):
    _arm(tmp_path)
    (tmp_path / "spheres.yml").write_text("collision_spheres:\n  elbow:\n    - {center: [0, 0, 0], radius: 0.1}\n")
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\ncollision_spheres: spheres.yml\n")
    with pytest.raises(RobotModelError, match=r"link 'elbow', which the robot does not have"):
        hb.load_robot(tmp_path / "config.yaml")
    (tmp_path / "spheres.yml").write_text("collision_spheres:\n  l1:\n    - {center: [0, 0], radius: 0.1}\n")
    with pytest.raises(RobotModelError, match=r"spheres.yml: field 'collision_spheres.l1\[0\]': center"):
        hb.load_robot(tmp_path / "config.yaml")
    # a spherized URDF made for other kinematics
    moved = (tmp_path / "arm.urdf").read_text().replace('<axis xyz="0 0 1"/>', '<origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>')
    moved = moved.replace('<box size="0.1 0.1 0.5"/>', '<sphere radius="0.1"/>')
    (tmp_path / "spherized.urdf").write_text(moved)
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\ncollision_spheres: spherized.urdf\n")
    with pytest.raises(RobotModelError, match=r"link 'l1' stands .* away from the robot's own"):
        hb.load_robot(tmp_path / "config.yaml")


_FINGERS = """
  <link name="l2"><collision><origin xyz="0 0 0.6"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><axis xyz="1 0 0"/>
  <limit lower="0" upper="0.1" velocity="1" effort="1"/></joint>
  <link name="l3"><collision><origin xyz="0 0 0.6"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
  <joint name="j3" type="prismatic"><parent link="l1"/><child link="l3"/><axis xyz="0 -1 0"/>
  <limit lower="0" upper="0.04" velocity="0.2" effort="1"/><mimic joint="j2" multiplier="0.5" offset="0.01"/></joint>"""


def test_a_moving_mimic_joint_follows_the_joint_it_mimics_when_that_is_locked(tmp_path):
    _arm(tmp_path, _FINGERS)
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\nlocked_joints: {j2: 0.06}\n")
    robot = hb.load_robot(tmp_path / "config.yaml")
    assert robot.joint_names == ("j1",) and not robot.mimic_joints
    assert robot.locked_joints["j3"] == pytest.approx(0.04)
    assert robot.link_poses(np.zeros(1))["l3"][1, 3] == pytest.approx(-0.04)


@pytest.mark.parametrize("change, message", [
    (('mimic joint="j2"', 'mimic joint="nowhere"'), r"joint 'j3' mimics joint 'nowhere', which is not a joint"),
    (('<mimic joint="j2" multiplier="0.5"', '<mimic joint="j2" multiplier="x"'), r"<mimic multiplier>: expected 1"),
])
def test_mimic_joints_that_cannot_be_followed_are_named_errors(tmp_path, change, message):
    _arm(tmp_path, _FINGERS.replace(*change))
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\n")
    with pytest.raises(RobotModelError, match=message):
        hb.load_robot(tmp_path / "config.yaml")


def test_a_locked_mimic_joint_of_a_moving_joint_is_refused(tmp_path):
    _arm(tmp_path, _FINGERS)
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\nlocked_joints: {j3: 0.02}\n")
    with pytest.raises(RobotModelError, match=r"joint 'j3' is locked but mimics joint 'j2', which moves"):
        hb.load_robot(tmp_path / "config.yaml")


def test_a_mimic_of_a_mimic_joint_is_refused(tmp_path):
    _arm(tmp_path, _FINGERS + """
  <link name="l4"/><joint name="j4" type="prismatic"><parent link="l1"/><child link="l4"/><axis xyz="0 0 1"/>
  <limit lower="0" upper="0.1" velocity="1" effort="1"/><mimic joint="j3"/></joint>""")
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\n")
    with pytest.raises(RobotModelError, match=r"joint 'j4' mimics joint 'j3', itself a mimic joint"):
        hb.load_robot(tmp_path / "config.yaml")


def test_a_moving_mimic_joint_follows_a_planned_joint_on_every_backend_and_kernel(tmp_path):
    """A gripper's second finger (j3 = 0.01 + 0.5 j2, along -y) has no coordinate of its own: the
    configuration is (j1, j2); j2's limits narrow to keep j3 within its own (j3 <= 0.04: j2 <= 0.06, and
    its velocity to 0.2 / 0.5); the compiled kinematics (numba one at a time, numba blocks, C) place it
    where pinocchio does, and the backends agree on states where it touches an obstacle or not."""
    _arm(tmp_path, _FINGERS)
    (tmp_path / "spheres.yml").write_text("collision_spheres:\n  l1:\n    - {center: [0, 0, 0.25], radius: 0.05}\n"
                                          "  l2:\n    - {center: [0, 0, 0.6], radius: 0.015}\n"
                                          "  l3:\n    - {center: [0, 0, 0.6], radius: 0.015}\n")
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\ncollision_spheres: spheres.yml\n"
                                          "allowed_collisions: [[l2, l3]]\n")
    robot = hb.load_robot(tmp_path / "config.yaml")
    assert robot.joint_names == ("j1", "j2") and robot.dof == 2 and set(robot.mimic_joints) == {"j3"}
    assert robot.upper[1] == pytest.approx(0.06) and robot.lower[1] == 0.0 and robot.velocity[1] == pytest.approx(0.4)
    q = np.array([0.3, 0.05])
    finger = robot.link_poses(q)["l3"]
    turn = np.array([[np.cos(0.3), -np.sin(0.3), 0.0], [np.sin(0.3), np.cos(0.3), 0.0], [0.0, 0.0, 1.0]])
    assert np.allclose(finger[:3, 3], turn @ [0.0, -(0.01 + 0.5 * 0.05), 0.0])
    assert robot.joint_values(q)["j3"] == pytest.approx(0.035)
    # an obstacle that the second finger's box reaches at j2 = 0.04 (j3 = 0.03), its sphere at j2 = 0.03
    post = np.eye(4)
    post[:3, 3] = [0.0, -0.03 - 0.02, 0.6]
    scene = hb.Scene([hb.Obstacle("post", "other", hb.Box([0.02, 0.02, 0.02]), post)])
    Q = np.array([[0.0, v] for v in np.linspace(0.0, 0.06, 121)])
    on_fcl = CollisionChecker(robot, scene, backend="fcl").is_valid_batch(Q)
    assert on_fcl[:79].all() and not on_fcl[82:].any()  # touching from j2 = 0.04 (index 80) on
    spheres = CollisionChecker(robot, scene, backend="fast")
    one = np.zeros(len(Q), dtype=np.bool_)
    K.check_states(np.ascontiguousarray(Q), False, one, *spheres.compiled_world)
    block = np.zeros(len(Q), dtype=np.bool_)
    B.check_states_block(np.ascontiguousarray(Q), block, *spheres.compiled_world)
    assert np.array_equal(one, block) and one[:59].all() and not one[62:].any()  # its sphere from j2 = 0.03
    if R.AVAILABLE:
        assert np.array_equal(one, spheres._fast.rake.states(Q))
    # the kernels' joint frames are pinocchio's, the mimic joint's included
    rng = np.random.default_rng(3)
    for q in robot.random_configurations(20, rng):
        frames = K.joint_frames(np.ascontiguousarray(q[None]), *spheres.compiled_world)[0]
        assert np.allclose(frames, robot.joint_poses(q)[:, :3, :], atol=1e-12)
    # a plan opens both fingers away from the post; its path is valid on the reference backend too
    context = hb.PlanningContext(robot, scene, backend="fast")
    start, goal = np.array([-1.0, 0.0]), np.array([1.0, 0.06])
    result = hb.make_planner("rrt_connect_native", context).plan(start, goal, time_limit_s=5.0, seed=1)
    assert result.success
    assert context.replace(backend="fcl").validate_path(result.path, start, goal).valid


def test_a_locked_mimic_pair_beside_a_planned_one_is_placed_by_its_own_values(tmp_path):
    """A second gripper locked (j5 = 0.04, so its mimic j6 = 0.03) while the first moves (the model then
    has mimic joints): each locked joint keeps its own value."""
    second = _FINGERS.replace("l2", "l5").replace("l3", "l6").replace('"j2"', '"j5"').replace('"j3"', '"j6"')
    _arm(tmp_path, _FINGERS + second)
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\nlocked_joints: {j5: 0.04}\nallowed_collisions: "
                                          "[[l2, l3], [l5, l6], [l2, l5], [l2, l6], [l3, l5], [l3, l6]]\n")
    robot = hb.load_robot(tmp_path / "config.yaml")
    assert robot.joint_names == ("j1", "j2") and set(robot.mimic_joints) == {"j3"}
    assert robot.locked_joints == {"j5": 0.04, "j6": pytest.approx(0.03)}
    poses = robot.link_poses(np.array([0.0, 0.05]))
    assert poses["l5"][0, 3] == pytest.approx(0.04) and poses["l6"][1, 3] == pytest.approx(-0.03)
    assert poses["l3"][1, 3] == pytest.approx(-0.035)


@pytest.mark.parametrize("mimic, lower, upper, note", [
    ('multiplier="-0.5" offset="0.04"', 0.0, 0.08, False),  # j3 = 0.04 - 0.5 j2 in [0, 0.04]: j2 <= 0.08
    ('multiplier="-1"', 0.0, 0.1, True),  # j3 = -j2 never in [0, 0.04] but at 0: its limits are not enforced
])
def test_a_mimic_joints_limits_narrow_its_joints_or_are_noted_where_they_cannot(tmp_path, mimic, lower, upper, note):
    _arm(tmp_path, _FINGERS.replace('multiplier="0.5" offset="0.01"', mimic))
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\nallowed_collisions: [[l2, l3]]\n")
    robot = hb.load_robot(tmp_path / "config.yaml")
    assert robot.lower[1] == pytest.approx(lower) and robot.upper[1] == pytest.approx(upper)
    assert ("mimic limits" in robot.assumptions) == note


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_every_c_variant_gives_the_exact_verdict_of_a_sphere_grazing_a_box_face(tmp_path):
    """The culls widen the statics' boxes by `CULL_MARGIN_M`: a sphere a hair (1e-12 m) from a box face,
    or touching it, gets the exact test's verdict on every variant, as on the numba kernels."""
    _arm(tmp_path, limit=0.5)
    (tmp_path / "spheres.yml").write_text("collision_spheres:\n  l1:\n    - {center: [0.4, 0, 0.1], radius: 0.05}\n")
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\ncollision_spheres: spheres.yml\n")
    robot = hb.load_robot(tmp_path / "config.yaml")
    Q = np.zeros((9, 1))
    for gap in (-1e-9, -1e-12, 0.0, 1e-12, 1e-9, 2e-9):
        wall = np.eye(4)
        wall[:3, 3] = [0.4 + 0.05 + gap + 0.1, 0.0, 0.1]  # its face 0.45 + gap from the joint axis
        checker = CollisionChecker(robot, hb.Scene([hb.Obstacle("wall", "other", hb.Box([0.2, 0.2, 0.2]), wall)]),
                                   backend="fast")
        one = np.zeros(len(Q), dtype=np.bool_)
        K.check_states(Q, False, one, *checker.compiled_world)
        for lanes in (2, 4, 8):
            if R.use_vector_lanes(lanes) == lanes:
                assert np.array_equal(one, checker._fast.rake.states(Q)), (gap, lanes)
        R.use_vector_lanes(0)
        if abs(gap) >= 1e-9:  # (nearer, the rounding of the wall's pose decides; the kernels agree on it)
            assert one.all() == (gap > 0) and (one.any() == (gap > 0)), gap


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_a_second_copy_of_the_c_kernel_chooses_its_own_variant(tmp_path):
    """The library is loaded globally (numba resolves its symbols); another copy loaded beside it (a second
    build, a user's) must set its own variant when it loads, not call the first copy's entry point."""
    import ctypes
    import shutil

    copy = tmp_path / "copy_of_rake_c.so"
    shutil.copy(R._library_path(), copy)
    widest = R.use_vector_lanes(0)
    try:
        R.use_vector_lanes(2)  # the first copy now answers 2: a copy that called it would stay at its default
        library = ctypes.CDLL(str(copy))
        library.hb_vector_lanes.restype = ctypes.c_int64
        assert library.hb_vector_lanes() == widest
        assert R.vector_lanes() == 2
    finally:
        R.use_vector_lanes(0)


def _cloud_and_shapes(robot, seed: int = 0) -> hb.Scene:
    """A camera's cloud (about 2,000 boxes) in front of the Panda, with 40 seeded spheres, capsules,
    cylinders and turned boxes among its boxes: every kind of static, aligned and not."""
    from harvestbench.perception import DepthCamera, DepthNoise, PointCloud

    truth = hb.load_scenario("harvest_approach")
    camera = DepthCamera.looking_at([0.3, -1.5, 1.2], [0.6, 0.4, 1.0], width_px=400, height_px=300)
    points = camera.capture(truth.scene, DepthNoise(0.002, seed=1)).points()
    points = points - points.mean(axis=0) + np.array([0.6, 0.0, 0.6])  # in front of the Panda
    rng = np.random.default_rng(seed)
    shapes = []
    for k in range(40):
        T = np.eye(4)
        T[:3, :3] = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        if np.linalg.det(T[:3, :3]) < 0:
            T[:3, 0] *= -1
        T[:3, 3] = rng.uniform([0.2, -0.6, 0.1], [0.9, 0.6, 1.0])
        a, b = rng.uniform(0.01, 0.06, size=2)
        shape = (hb.Sphere(radius=a), hb.Capsule(radius=a, length=2 * b), hb.Cylinder(radius=a, length=2 * b),
                 hb.Box(size=(a, b, a + b)))[k % 4]
        shapes.append(hb.Obstacle(name=f"shape{k}", kind="other", shape=shape, pose=T))
    return hb.Scene(PointCloud(points, 0.005, 0.02).obstacles("seen") + shapes)


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_the_c_kernels_distance_fields_give_the_same_verdicts_as_the_exact_tests(first_problems):
    """Above `FIELD_STATICS` statics (a camera's cloud as boxes, with spheres, capsules, cylinders and
    turned boxes) the C kernel decides by its distance fields where their bounds decide and tests the
    near grid's statics otherwise: every variant gives the one-at-a-time kernel's verdict on 20,000
    seeded states, and the motions the checker's."""
    robot = first_problems["table_pick_panda"].robot
    checker = hb.PlanningContext(robot, _cloud_and_shapes(robot), backend="fast").planning
    assert len(checker.scene) > 1000 and checker._fast.rake is not None
    fields, _ = R.unpack_sphere_world(checker._fast.rake.F, checker._fast.rake.I)
    assert fields["field_dims"].prod() > 0 and fields["group_field_dims"].prod() > 0
    Q = np.ascontiguousarray(robot.random_configurations(20_000, np.random.default_rng(0)))
    one = np.zeros(len(Q), dtype=np.bool_)
    K.check_states(Q, False, one, *checker.compiled_world)
    assert 0.05 < one.mean() < 0.95
    for lanes in c_variants():
        assert np.array_equal(checker._fast.rake.states(Q), one), lanes
    ends = robot.random_configurations(300, np.random.default_rng(1))
    expected = [checker.is_motion_valid(a, b) for a, b in zip(Q[:300], ends)]
    assert 0 < sum(expected) < 300
    step = np.ascontiguousarray(checker.joint_steps, dtype=float)
    for lanes in c_variants():
        assert [checker._fast.rake.motion(a, b, step)[0] for a, b in zip(Q[:300], ends)] == expected, lanes


def _distance_to(obstacle: hb.Obstacle, p: np.ndarray) -> np.ndarray:
    """The distance [m] (0 inside) from points p (N, 3) to an obstacle's solid, written out here apart
    from the kernels' own."""
    T = np.asarray(obstacle.pose)
    x = (p - T[:3, 3]) @ T[:3, :3]
    shape = obstacle.shape
    if isinstance(shape, hb.Box):
        return np.linalg.norm(np.maximum(np.abs(x) - np.asarray(shape.size) / 2, 0.0), axis=1)
    if isinstance(shape, hb.Sphere):
        return np.maximum(np.linalg.norm(x, axis=1) - shape.radius, 0.0)
    along = np.maximum(np.abs(x[:, 2]) - shape.length / 2, 0.0)
    if isinstance(shape, hb.Capsule):
        return np.maximum(np.hypot(np.hypot(x[:, 0], x[:, 1]), along) - shape.radius, 0.0)
    return np.hypot(np.maximum(np.hypot(x[:, 0], x[:, 1]) - shape.radius, 0.0), along)


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_the_distance_fields_hold_each_cell_centres_distance_to_the_nearest_static(first_problems):
    """Each field's cell holds the distance from its centre to the nearest static (computed here apart
    from the kernel), or the cap where none is nearer: checked on 3,000 seeded cells of each field,
    near and far."""
    robot = first_problems["table_pick_panda"].robot
    scene = _cloud_and_shapes(robot)
    world = hb.PlanningContext(robot, scene, backend="fast").planning._fast.rake
    fields, _ = R.unpack_sphere_world(world.F, world.I)
    rng = np.random.default_rng(2)
    for name in ("field", "group_field"):
        origin, h, half_diagonal, cap = fields[name][:3], *fields[name][3:]
        dims = fields[f"{name}_dims"]
        values = fields[f"{name}_d"].view(np.float32)[:dims.prod()].reshape(dims)
        assert np.isclose(half_diagonal, h * np.sqrt(3) / 2)
        near = np.argwhere(values < cap - 1e-6)
        cells = np.vstack([near[rng.choice(len(near), 2000)], rng.integers(0, dims, size=(1000, 3))])
        centres = origin + (cells + 0.5) * h
        truth = np.min([_distance_to(o, centres) for o in scene], axis=0)
        got = values[tuple(cells.T)].astype(float)
        assert np.allclose(got, np.minimum(truth, cap), atol=1e-6), name
        assert (truth < cap).sum() > 1000  # most cells near a static


@pytest.mark.skipif(not R.AVAILABLE, reason="the C block kernel is not built")
def test_the_cloud_table_reports_a_cameras_cloud_of_an_mbm_scene(first_problems):
    """`speed --clouds`' table: an MBM scene as the three cameras see it (a small image here) becomes a
    cloud's boxes above `FIELD_STATICS`, whose row has the points, boxes and the C kernel's verdicts
    the same as the one-at-a-time kernel's."""
    from harvestbench.benchmark._clouds import CloudSpeed, format_cloud_speeds, seen_by_cameras
    from harvestbench.benchmark._mbm import block_speed

    scenario = first_problems["cage_panda"]
    cloud = seen_by_cameras("cage_panda", scenario.robot, scenario.scene, px=120)
    assert cloud.points > 5000 and len(cloud.scene) > R.FIELD_STATICS
    assert all(o.name.startswith("seen/") for o in cloud.scene)  # nothing of the truth kept
    checker = hb.PlanningContext(cloud.robot, cloud.scene, backend="fast").planning
    speed = block_speed(cloud.name, checker, samples=2000, repeats=1)
    assert speed.c_disagreements == 0 and 0.05 < speed.valid_fraction < 0.99
    table = format_cloud_speeds([CloudSpeed(cloud, speed, 0.1, repeats=1)])
    row = table.splitlines()[2]
    assert row.startswith("| cage_panda (panda_mbm) |") and f"| {cloud.points:,} | {len(cloud.scene):,} |" in row
    assert "| 0 of 2,000 |" in row and "medians of 1 pass;" in table
