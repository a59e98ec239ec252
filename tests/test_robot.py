"""Robot models: limits from URDF + config, and forward kinematics against hand computations."""

import math
import textwrap

import numpy as np
import pinocchio as pin
import pytest

import harvestbench as hb
from harvestbench import RobotModelError
from harvestbench._limits import MAX_VELOCITY

D = math.radians


@pytest.mark.parametrize("q_deg, tool_xy", [
    ((0, 0), (0.9, 0.0)),
    ((90, 0), (0.0, 0.9)),
    ((0, 90), (0.5, 0.4)),
    ((30, -30), (0.5 * math.cos(D(30)) + 0.4, 0.5 * math.sin(D(30)))),
])
def test_planar_fk_matches_hand_computation(planar, q_deg, tool_xy):
    T = planar.tcp_pose(np.radians(q_deg))
    assert T[:3, 3] == pytest.approx([*tool_xy, 0.0], abs=1e-9)


def test_rv_e2_fk_matches_link_lengths(rv_e2):
    # upright: base 0.15 + waist 0.145 (= 0.295 to J2) + upper arm 0.23 + forearm 0.27 + 0.07 flange
    # + 0.12 tool-centre point, and the 50 mm elbow offset behind the arm.
    assert rv_e2.tcp_pose(np.zeros(6))[:3, 3] == pytest.approx([-0.05, 0.0, 0.985], abs=1e-9)
    # forearm horizontal (J3 = 90), wrist down (J5 = 90): tool 0.27 forward, 0.05 + 0.525 - 0.19 high
    T = rv_e2.tcp_pose(np.radians([0, 0, 90, 0, 90, 0]))
    assert T[:3, 3] == pytest.approx([0.27, 0.0, 0.385], abs=1e-9)
    assert T[:3, 2] == pytest.approx([0, 0, -1], abs=1e-9)  # tool axis points down
    # J1 turns the whole arm about the vertical axis
    T = rv_e2.tcp_pose(np.radians([90, 0, 90, 0, 90, 0]))
    assert T[:3, 3] == pytest.approx([0.0, 0.27, 0.385], abs=1e-9)


def test_rv_e2_slide_carries_the_arm_along_the_rail(rv_e2_slide):
    q = np.array([0.3, 0, 0, D(90), 0, D(90), 0])
    # carriage at y = 0.15, arm base 0.85 m above the rail, slide 0.3 m along x
    assert rv_e2_slide.tcp_pose(q)[:3, 3] == pytest.approx([0.57, 0.15, 1.235], abs=1e-9)
    assert rv_e2_slide.dof == 7
    assert rv_e2_slide.joint_types[0] == "prismatic"
    assert rv_e2_slide.upper[0] - rv_e2_slide.lower[0] == pytest.approx(1.0)
    assert rv_e2_slide.velocity[0] == pytest.approx(0.5)
    assert np.degrees(rv_e2_slide.velocity[1:]) == pytest.approx([300, 150, 300, 450, 450, 720])
    assert np.degrees(rv_e2_slide.upper[1:]) == pytest.approx([240, 120, 160, 200, 120, 360])
    assert np.degrees(rv_e2_slide.lower[3]) == pytest.approx(0.0)
    assert len(rv_e2_slide.geometries) == 8  # carriage, base, 5 arm links, end-effector
    assert all(isinstance(g.shape, hb.Box) for g in rv_e2_slide.geometries)


@pytest.mark.parametrize("name, shapes", [("panda", {hb.Mesh, hb.Box}), ("panda_spheres", {hb.Sphere, hb.Cylinder})])
def test_panda_from_example_robot_data(name, shapes):
    panda = hb.load_robot(name)
    assert panda.dof == 7
    assert "panda_finger_joint1" not in panda.joint_names  # locked, open as in MotionBenchMaker
    assert panda.locked_joints == {"panda_finger_joint1": 0.04, "panda_finger_joint2": 0.04}
    # Franka DH at q = 0: x = a4 + a5 + a7 = 0.088; flange at 0.333 + 0.316 + 0.384 - 0.107 = 0.926
    assert panda.frame_pose(np.zeros(7), "panda_link8")[:3, 3] == pytest.approx([0.088, 0, 0.926], abs=1e-9)
    assert {type(g.shape) for g in panda.geometries} == shapes  # panda.urdf: meshes, boxes for the finger pads
    # Franka's published limits (position [rad], velocity [rad/s], acceleration [rad/s^2])
    assert panda.lower == pytest.approx([-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973])
    assert panda.upper == pytest.approx([2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973])
    assert panda.velocity == pytest.approx([2.175] * 4 + [2.61] * 3)
    assert panda.acceleration == pytest.approx([15, 7.5, 10, 12.5, 15, 20, 20])


@pytest.mark.slow
def test_the_sphere_fit_of_mesh_links_is_a_robot_setting(tmp_path):
    from harvestbench.collision._fast import FastWorld

    from harvestbench._resources import robots_dir

    config = (robots_dir() / "panda" / "config.yaml").read_text()
    coarse = tmp_path / "coarse" / "config.yaml"
    coarse.parent.mkdir()
    coarse.write_text(config.replace("sphere_fit: {excess_m: 0.004, max_per_mesh: 160}",
                                     "sphere_fit: {excess_m: 0.02, max_per_mesh: 12}"))
    robot = hb.load_robot(coarse)
    assert robot.sphere_fit == (0.02, 12) and hb.load_robot("panda").sphere_fit == (0.004, 160)
    coarse_world, fine_world = FastWorld(robot, hb.Scene(), None), FastWorld(hb.load_robot("panda"), hb.Scene(), None)
    assert len(coarse_world.arrays["m_kind"]) < len(fine_world.arrays["m_kind"])
    coarse.write_text(config.replace("max_per_mesh: 160", "max_per_mesh: 0"))
    with pytest.raises(hb.RobotModelError, match="sphere_fit.max_per_mesh"):
        hb.load_robot(coarse)


def test_link_poses_and_random_configurations(rv_e2_slide, rng):
    poses = rv_e2_slide.link_poses(rv_e2_slide.home)
    assert {"carriage", "upper_arm", "flange", "tcp"} <= set(poses)
    Q = rv_e2_slide.random_configurations(100, rng)
    assert Q.shape == (100, 7)
    assert all(rv_e2_slide.within_limits(q) for q in Q)


def test_base_pose_moves_every_frame(planar):
    moved = planar.with_base_pose(hb.pose([1.0, 2.0, 0.5]))
    assert moved.tcp_pose(np.zeros(2))[:3, 3] == pytest.approx([1.9, 2.0, 0.5])
    poses, tcp = moved.collision_poses(np.zeros(2))
    assert tcp[:3, 3] == pytest.approx([1.9, 2.0, 0.5])
    assert poses[0][:3, 3] == pytest.approx([1.25, 2.0, 0.5])


def test_unknown_robot_names_the_shipped_ones():
    with pytest.raises(RobotModelError, match="unknown robot 'ur5'.*rv_e2_slide"):
        hb.load_robot("ur5")


def _write_urdf(folder, joint_xml, geometry="<box size='0.1 0.1 0.1'/>"):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "arm.urdf").write_text(textwrap.dedent(f"""\
        <robot name="arm">
          <link name="base"/>
          <link name="link1"><collision><geometry>{geometry}</geometry></collision></link>
          {joint_xml}
        </robot>"""))
    return folder


def test_bare_urdf_folder_loads_with_recorded_assumptions(tmp_path):
    folder = _write_urdf(tmp_path / "arm", """<joint name="j" type="revolute"><parent link="base"/>
        <child link="link1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="1"/></joint>""")
    robot = hb.load_robot(folder)
    assert robot.dof == 1 and robot.acceleration[0] == pytest.approx(4.0)
    assert "acceleration" in robot.assumptions


def test_a_continuous_joint_is_planned_as_a_revolute_joint_over_one_turn(tmp_path):
    """pinocchio gives a continuous joint two coordinates (cos, sin); harvestbench plans it as a
    revolute joint over [-pi, pi] (noted), at the same poses, on both backends and the compiled
    kinematics; a relative mesh path still resolves (the model is read from rewritten text)."""
    from harvestbench.collision import CollisionChecker
    from harvestbench.collision import _kernels as K

    folder = _write_urdf(tmp_path / "cont", """<joint name="spin" type="continuous"><parent link="base"/>
        <child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit velocity="2" effort="1"/></joint>
        <link name="link2"><collision><origin xyz="0.3 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry>
        </collision></link>
        <joint name="turn" type="continuous"><parent link="link1"/><child link="link2"/><axis xyz="0 1 0"/></joint>
        <link name="link3"><visual><geometry><mesh filename="part.stl"/></geometry></visual></link>
        <joint name="tip" type="fixed"><parent link="link2"/><child link="link3"/></joint>""")
    import trimesh

    trimesh.creation.box((0.05, 0.05, 0.05)).export(folder / "part.stl")
    (folder / "config.yaml").write_text("urdf: arm.urdf\nacceleration: {spin: 4.0, turn: 4.0}\n")
    with pytest.raises(RobotModelError, match="joint 'turn'.*velocity"):  # no <limit velocity>: named
        hb.load_robot(folder)
    text = (folder / "arm.urdf").read_text().replace('<axis xyz="0 1 0"/>',
                                                     '<axis xyz="0 1 0"/><limit velocity="3" effort="1"/>')
    (folder / "arm.urdf").write_text(text)
    robot = hb.load_robot(folder)
    assert robot.joint_names == ("spin", "turn") and robot.joint_types == ("revolute", "revolute")
    assert np.allclose(robot.lower, -np.pi) and np.allclose(robot.upper, np.pi) and robot.velocity[1] == 3.0
    assert "spin, turn" in robot.assumptions["continuous joints"] and robot.continuous_joints == ("spin", "turn")
    from harvestbench._moveit import _joint_vector

    notes: list[str] = []  # a MoveIt state's 4 rad of a continuous joint: the same angle within the turn
    assert np.allclose(_joint_vector({"spin": 4.0, "turn": 0.5}, robot, folder, "start", notes), [4.0 - 2 * np.pi, 0.5])
    assert "continuous joint 'spin' = 4.0000 taken as -2.2832" in notes[0]
    assert len(robot.visual_geometries()) == 1  # the relative mesh, found
    q = np.array([2.5, -1.0])
    original = pin.buildModelFromUrdf(str(folder / "arm.urdf"))  # (cos, sin) per joint
    data = original.createData()
    pin.forwardKinematics(original, data, np.array([np.cos(2.5), np.sin(2.5), np.cos(-1.0), np.sin(-1.0)]))
    assert np.allclose(robot.joint_poses(q)[2], data.oMi[2].homogeneous)
    fast = CollisionChecker(robot, hb.Scene([]), backend="fast")
    assert np.allclose(K.joint_frames(q[None], *fast.compiled_world)[0], robot.joint_poses(q)[:, :3, :])
    Q = robot.random_configurations(200, np.random.default_rng(0))
    assert np.array_equal(fast.is_valid_batch(Q), fast.variant(backend="fcl").is_valid_batch(Q))


def test_a_urdf_velocity_limit_beyond_reason_is_clipped_and_noted(tmp_path):
    folder = _write_urdf(tmp_path / "fast", """<joint name="j" type="revolute"><parent link="base"/>
        <child link="link1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="10000" effort="1"/></joint>""")
    robot = hb.load_robot(folder)  # Baxter's head says 10,000 rad/s
    assert robot.velocity[0] == MAX_VELOCITY and "j (10000)" in robot.assumptions["velocity"]


def test_config_errors_name_the_field(tmp_path):
    folder = _write_urdf(tmp_path / "cfg", """<joint name="j" type="revolute"><parent link="base"/>
        <child link="link1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="1"/></joint>""")
    (folder / "config.yaml").write_text("urdf: arm.urdf\nacceleration: {j: 1.0}\nhoem: [0]\n")
    with pytest.raises(RobotModelError, match="'hoem'"):
        hb.load_robot(folder)
    (folder / "config.yaml").write_text("urdf: arm.urdf\nacceleration: {k: 1.0}\n")
    with pytest.raises(RobotModelError, match="acceleration.j.*missing"):
        hb.load_robot(folder)
    (folder / "config.yaml").write_text("urdf: arm.urdf\ntcp_frame: nowhere\nacceleration: {j: 1.0}\n")
    with pytest.raises(RobotModelError, match="tcp_frame"):
        hb.load_robot(folder)


def test_robot_survives_pickling(rv_e2_slide):
    import pickle

    clone = pickle.loads(pickle.dumps(rv_e2_slide))
    q = rv_e2_slide.home
    assert clone.tcp_pose(q) == pytest.approx(rv_e2_slide.tcp_pose(q))


@pytest.mark.slow
@pytest.mark.parametrize("urdf, dof, notes", [
    ("ur_description/urdf/ur5_robot.urdf", 6, ()),
    ("xarm_description/urdf/xarm7.urdf", 7, ()),
    ("kinova_description/robots/kinova.urdf", 6, ("continuous joints",)),
    ("baxter_description/urdf/baxter.urdf", 17, ("velocity",)),
    ("pr2_description/urdf/pr2.urdf", 20, ("continuous joints", "mimic limits")),
])
def test_the_field_s_robots_from_example_robot_data_load(urdf, dof, notes):
    """Other robots' URDFs as they ship (continuous joints, mimic grippers, placeholder limits) load
    with what they hold noted; their compiled kinematics are pinocchio's."""
    from harvestbench._resources import cmeel_share_dirs
    from harvestbench.collision import _kernels as K

    path = next(d / "example-robot-data" / "robots" / urdf for d in cmeel_share_dirs()
                if (d / "example-robot-data" / "robots" / urdf).is_file())
    robot = hb.load_robot(path)
    assert robot.dof == dof and all(n in robot.assumptions for n in notes)
    tree = robot.kinematic_tree()
    q = robot.lower + 0.3 * (robot.upper - robot.lower)
    frames = np.empty((len(tree["parents"]), 3, 4))
    placements = np.ascontiguousarray(tree["placements"][:, :3, :])
    pure = np.array([np.allclose(T[:3, :3], np.eye(3)) for T in tree["placements"]], dtype=np.int64)
    K.forward_kinematics(np.ascontiguousarray(q[None]), 0, tree["parents"], placements, pure, tree["kinds"],
                         tree["axes"], tree["qidx"], tree["q_scale"], tree["q_offset"],
                         np.ascontiguousarray(robot.base_pose[None, :3, :]), frames)
    assert np.allclose(frames, robot.joint_poses(q)[:, :3, :], atol=1e-9)


def test_an_example_robot_data_robot_loads_by_name_with_its_srdf():
    """`erd:NAME` names example-robot-data's robots (it ships URDFs and SRDFs, no module to import): the
    UR5 with ur5.srdf's disabled pairs; a `package://` URL of the same URDF keeps its '//' and loads it
    without them; an unknown name lists the known ones."""
    ur5 = hb.load_robot("erd:ur5")
    bare = hb.load_robot("package://example-robot-data/robots/ur_description/urdf/ur5_robot.urdf")
    assert ur5.dof == bare.dof == 6 and ur5.joint_names == bare.joint_names
    assert set(map(tuple, ur5.self_collision_pairs.tolist())) < set(map(tuple, bare.self_collision_pairs.tolist()))
    assert "ur5.srdf" in ur5.assumptions["source"]
    assert hb.load_robot("erd:anymal_c_simple_description/anymal").source.endswith("anymal_c_simple_description/urdf/anymal.urdf")
    with pytest.raises(RobotModelError, match=r"erd:ur6'.*no robot of that name.*ur5_robot"):
        hb.load_robot("erd:ur6")
    with pytest.raises(RobotModelError, match=r"package://nowhere/arm.urdf: not a file of any installed package"):
        hb.load_robot("package://nowhere/arm.urdf")
    with pytest.raises(RobotModelError, match="locks no joint"):
        hb.load_robot("erd:ur5", locked_joints={"shoulder_pan_joint": 0.0})
