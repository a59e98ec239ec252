"""MoveIt planning scenes and motion plan requests (MotionBenchMaker's files) in and out."""

import dataclasses
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

import harvestbench as hb
from harvestbench._moveit import (import_moveit, matrix_quaternion, matrix_rpy, moveit_folder,
                                  quaternion_matrix, save_scenario, write_moveit)
from harvestbench.benchmark import load_spec, run_benchmark
from harvestbench.cli import main
from _limits import GENEROUS_LIMIT_S

MBM = Path(__file__).parent / "data" / "mbm"
FOLDERS = ("table", "shelf_cans", "cage")


def _same_obstacles(a: hb.Scene, b: hb.Scene) -> None:
    assert [o.name for o in a] == [o.name for o in b]
    for x, y in zip(a, b):
        assert x.kind == y.kind and type(x.shape) is type(y.shape), x.name
        assert np.allclose(np.asarray(dataclasses.astuple(x.shape), dtype=float),
                           np.asarray(dataclasses.astuple(y.shape), dtype=float), atol=1e-12, rtol=0), x.name
        assert np.abs(x.pose - y.pose).max() < 1e-9, x.name


@pytest.mark.parametrize("name", ["paper_2dof", "paper_6dof", "harvest_approach", "harvest_retreat", "panda_shelf",
                                  "cans_top_grasp", "no_path"])
def test_a_scenario_exported_to_moveit_and_imported_again_is_the_same_problem(name, tmp_path):
    s = hb.load_scenario(name)
    s = dataclasses.replace(s, attached=None)
    scene_file, request_file = write_moveit(s, tmp_path)
    back = import_moveit(scene_file, request_file, hb.load_robot(s.robot.source))
    assert back.scenario is not None, back.refused
    _same_obstacles(s.scene, back.scenario.scene)
    assert np.array_equal(back.scenario.start, s.start) and np.array_equal(back.scenario.goal, s.goal)
    # and the scenario file written from the import reads back to the same problem
    path = save_scenario(back.scenario, tmp_path / "again.yaml", str(s.robot.source))
    again = hb.load_scenario(path)
    _same_obstacles(s.scene, again.scene)
    assert np.allclose(again.start, s.start, atol=1e-12) and np.allclose(again.goal, s.goal, atol=1e-12)


def test_the_robot_base_pose_travels_as_moveit_s_virtual_joint(tmp_path):
    robot = hb.load_robot("panda", base_pose=hb.pose([0.3, -0.2, 0.5], [0.1, -0.2, 1.2]))
    s = hb.Scenario("moved", None, robot, hb.Scene([hb.Obstacle("ball", "fruit", hb.Sphere(0.05), hb.pose([0.6, 0, 0.5]))]),
                    robot.home, robot.home)
    back = import_moveit(*write_moveit(s, tmp_path), hb.load_robot("panda")).scenario
    assert np.abs(back.robot.base_pose - robot.base_pose).max() < 1e-12
    _same_obstacles(s.scene, back.scene)


def test_rotations_convert_both_ways_near_every_pitch():
    rng = np.random.default_rng(3)
    for rpy in list(rng.uniform(-np.pi, np.pi, (200, 3))) + [(0.3, np.pi / 2, 0.2), (0.1, -np.pi / 2, -1.0)]:
        R = hb.pose(rpy=rpy)[:3, :3]
        assert np.abs(quaternion_matrix(*matrix_quaternion(R)) - R).max() < 1e-12
        assert np.abs(hb.pose(rpy=matrix_rpy(R))[:3, :3] - R).max() < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("folder", FOLDERS)
def test_the_motionbenchmaker_folders_import_with_valid_starts_and_goals(folder):
    """Our own MBM-format problems (tests/data/mbm/make_mbm_folders.py, postures with 1-100 mm of mesh
    clearance): every problem imports, the finger joints of the start state are reported, every start
    and goal is valid on the meshes (python-fcl) and on the fast backend (spheres, then the convex
    hulls of the meshes)."""
    robot = hb.load_robot("panda")
    problems = moveit_folder(MBM / folder, robot)
    assert len(problems) == 20 and all(p.scenario is not None for p in problems), [p.refused for p in problems]
    valid_fast = 0
    for p in problems:
        assert any("panda_finger_joint1" in n for n in p.notes)
        fast = p.scenario.checker(backend="fast")
        reference = fast.variant(backend="fcl")
        assert reference.is_valid(p.scenario.start) and reference.is_valid(p.scenario.goal), p.name
        valid_fast += fast.is_valid(p.scenario.start) + fast.is_valid(p.scenario.goal)
    assert valid_fast == 2 * len(problems)
    assert {type(o.shape).__name__ for p in problems for o in p.scenario.scene} >= (
        {"Box"} if folder == "table" else {"Box", "Cylinder"})


def _problem(tmp_path: Path, scene_edit=None, request_edit=None) -> tuple[Path, Path]:
    scene = yaml.safe_load((MBM / "shelf_cans" / "scene0001.yaml").read_text())
    request = yaml.safe_load((MBM / "shelf_cans" / "request0001.yaml").read_text())
    if scene_edit:
        scene_edit(scene)
    if request_edit:
        request_edit(request)
    paths = tmp_path / "scene0001.yaml", tmp_path / "request0001.yaml"
    for p, data in zip(paths, (scene, request)):
        p.write_text(yaml.safe_dump(data))
    return paths


def _drop_joint(r):
    i = r["start_state"]["joint_state"]["name"].index("panda_joint3")
    del r["start_state"]["joint_state"]["name"][i], r["start_state"]["joint_state"]["position"][i]


REFUSALS = {
    "missing joint": (None, _drop_joint, "no value for joint 'panda_joint3'"),
    "outside the limits": (None, lambda r: r["goal_constraints"][0]["joint_constraints"][0].update(position=9.0),
                           "panda_joint1' = 9.0000 is outside its limits"),
    "pose goal": (None, lambda r: r["goal_constraints"][0].update(position_constraints=[{"link_name": "panda_hand"}]),
                  "only joint-space goals"),
    "mesh": (lambda s: s["world"]["collision_objects"][0].update(meshes=[{"vertices": []}]), None, "meshes are not imported"),
    "unknown frame": (lambda s: s["world"]["collision_objects"][0]["header"].update(frame_id="camera"), None,
                      "header.frame_id"),
    "bad primitive": (lambda s: s["world"]["collision_objects"][0]["primitives"][0].update(type=7), None,
                      "primitive type 1-4"),
    "attached object": (lambda s: s.update(robot_state={"attached_collision_objects": [{"link_name": "panda_hand"}]}),
                        None, "attached collision objects"),
    "no goal": (None, lambda r: r.update(goal_constraints=[]), "expected a goal constraint"),
    # round 3: nothing dropped or altered without a word
    "misspelt object key": (lambda s: s["world"]["collision_objects"][0].update(primitve_poses=[]), None,
                            "primitve_poses': not a field of a MoveIt CollisionObject"),
    "misspelt world key": (lambda s: s["world"].update(collision_object=s["world"].pop("collision_objects")), None,
                           "world.collision_object': not a field of a MoveIt PlanningSceneWorld"),
    "misspelt scene key": (lambda s: s.update(wrld=s.pop("world")), None, "'wrld': not a field of a MoveIt PlanningScene"),
    "box with 5 dimensions": (lambda s: s["world"]["collision_objects"][0]["primitives"][0].update(
        type="box", dimensions=[0.1, 0.2, 0.3, 0.4, 0.5]), None, "a box has 3 dimensions, got 5"),
    "joint named twice": (None, lambda r: (r["start_state"]["joint_state"]["name"].append("panda_joint1"),
                                           r["start_state"]["joint_state"]["position"].append(0.3)),
                          "joint 'panda_joint1' is named twice"),
    "goal joint twice": (None, lambda r: r["goal_constraints"][0]["joint_constraints"].append(
        dict(r["goal_constraints"][0]["joint_constraints"][0])), "has a second constraint"),
    "path constraints": (None, lambda r: r.update(path_constraints={"name": "", "orientation_constraints": [{}]}),
                         "constraints along the path are not imported"),
}


@pytest.mark.parametrize("case", sorted(REFUSALS))
def test_a_problem_that_does_not_import_is_refused_with_its_reason(case, tmp_path):
    scene_edit, request_edit, reason = REFUSALS[case]
    problem = import_moveit(*_problem(tmp_path, scene_edit, request_edit), hb.load_robot("panda"))
    assert problem.scenario is None and reason in problem.refused, problem.refused
    assert "scene0001.yaml" in problem.refused or "request0001.yaml" in problem.refused


def test_an_object_without_shapes_and_subframes_are_named_notes(tmp_path):
    def edit(scene):
        scene["world"]["collision_objects"][0]["primitives"] = []
        scene["world"]["collision_objects"][0]["primitive_poses"] = []
        scene["world"]["collision_objects"][1]["subframe_names"] = ["handle"]

    problem = import_moveit(*_problem(tmp_path, edit), hb.load_robot("panda"))
    assert problem.scenario is not None
    first = yaml.safe_load((MBM / "shelf_cans" / "scene0001.yaml").read_text())["world"]["collision_objects"]
    assert any(f"'{first[0]['id']}': no primitives, nothing imported" in n for n in problem.notes), problem.notes
    assert any(f"'{first[1]['id']}': subframes ignored" in n for n in problem.notes), problem.notes


def test_a_cone_becomes_its_cylinder_and_is_noted(tmp_path):
    def cone(scene):
        scene["world"]["collision_objects"][1]["primitives"][0] = {"type": 4, "dimensions": [0.12, 0.03]}

    problem = import_moveit(*_problem(tmp_path, cone), hb.load_robot("panda"))
    assert problem.scenario is not None and any("cone" in n for n in problem.notes)
    can = next(o for o in problem.scenario.scene if o.name == "can0")
    assert isinstance(can.shape, hb.Cylinder) and can.shape.length == 0.12 and can.shape.radius == 0.03


@pytest.mark.slow
def test_a_moveit_family_in_a_spec_runs_and_lists_the_problems_it_skipped(tmp_path):
    folder = tmp_path / "mini"
    folder.mkdir()
    for n in (1, 2):
        for kind in ("scene", "request"):
            shutil.copy(MBM / "table" / f"{kind}{n:04d}.yaml", folder / f"{kind}{n:04d}.yaml")
    shutil.copy(MBM / "table" / "scene0003.yaml", folder / "scene0003.yaml")  # without its request
    spec_file = tmp_path / "spec.yaml"
    spec_file.write_text(yaml.safe_dump({"name": "mbm", "families": [{"type": "moveit", "dir": "mini"}],
                                         "planners": ["rrt_connect"], "runs": 2, "time_limit_s": GENEROUS_LIMIT_S,
                                         "trajectory": False}))
    spec = load_spec(spec_file)
    family = spec.families[0]
    assert family["members"] and len(family["members"]) == 2 and list(family["skipped"]) == ["mini-0003"]
    trials = run_benchmark(spec, tmp_path / "run", workers=1)
    assert len(trials) == 4 and trials["success"].all() and set(trials["scenario"]) == {"mini-0001", "mini-0002"}


@pytest.mark.slow
def test_the_check_moveit_command_tables_imports_validity_and_agreement(capsys):
    from harvestbench.benchmark._moveit_check import check_moveit_folder

    row = check_moveit_folder(MBM / "table", hb.load_robot("panda"), samples=20, seed=1)
    assert (row["problems"], row["imported"], row["postures"], row["valid_reference"]) == (20, 20, 40, 40)
    assert row["misses"] == 0 and row["samples"] == 400 and 0 < row["reference_valid_samples"] <= 400
    assert main(["check-moveit", str(MBM / "table"), "--samples", "5"]) == 0
    out = capsys.readouterr().out
    assert "| table | 20 | 20 | 0 | 40/40 |" in out


def test_the_import_and_export_commands(tmp_path, capsys):
    out = tmp_path / "cage.yaml"
    assert main(["import-moveit", str(MBM / "cage" / "scene0002.yaml"), str(MBM / "cage" / "request0002.yaml"),
                 "-o", str(out)]) == 0
    cage = hb.load_scenario(out)
    assert cage.robot.name == "panda" and len(cage.scene) == 12
    assert main(["export-moveit", "harvest_retreat", "-o", str(tmp_path / "mv")]) == 2
    assert "carried object" in capsys.readouterr().err
    assert main(["export-moveit", "harvest_retreat", "--no-attached", "-o", str(tmp_path / "mv")]) == 0
    assert (tmp_path / "mv" / "scene0001.yaml").is_file() and (tmp_path / "mv" / "request0001.yaml").is_file()


def test_motionbenchmaker_s_list_vectors_zero_quaternions_and_octomaps(tmp_path):
    """robowflex (MotionBenchMaker's writer) stores positions and orientations as lists; an unset
    quaternion (all zeros) is the identity in MoveIt; an octomap whose data do not make a tree is refused
    by name, not dropped."""
    def as_lists(scene):
        for obj in scene["world"]["collision_objects"]:
            for key in ("pose",):
                p = obj[key]
                obj[key] = {"position": [p["position"][a] for a in "xyz"], "orientation": [0.0, 0.0, 0.0, 0.0]}
            for k, p in enumerate(obj["primitive_poses"]):
                obj["primitive_poses"][k] = {"position": [p["position"][a] for a in "xyz"],
                                             "orientation": [p["orientation"][a] for a in "xyzw"]}

    robot = hb.load_robot("panda")
    (tmp_path / "plain").mkdir()
    plain = import_moveit(*_problem(tmp_path / "plain"), robot).scenario
    listed = import_moveit(*_problem(tmp_path, as_lists), robot)
    assert listed.scenario is not None, listed.refused
    # the shelf's object pose has no rotation, so the zero quaternion changes nothing
    for x, y in zip(plain.scene, listed.scenario.scene):
        assert np.abs(x.pose - y.pose).max() < 1e-12
    octo = import_moveit(*_problem(tmp_path, lambda s: s["world"].update(
        octomap={"octomap": {"data": [1, 2], "resolution": 0.02}})), robot)
    assert octo.scenario is None and "world.octomap.octomap.data" in octo.refused and "ends inside a node" in octo.refused


def _full_octree(leaves: dict) -> bytes:
    """OctoMap's full serialisation (a node: float32 log-odds, a byte of its children) of the tree
    whose leaves are {(depth, lower key x, y, z): log-odds}, written here apart from the reader."""
    import struct

    def below(depth, low):
        edge = 1 << (16 - depth)
        return {k: v for k, v in leaves.items() if k[0] > depth and all(low[i] <= k[1 + i] < low[i] + edge for i in range(3))}

    def node(depth, low):
        if (depth, *low) in leaves:
            return struct.pack("<f", leaves[(depth, *low)]) + bytes([0])
        half = 1 << (16 - depth - 1)
        children = [(i, tuple(low[a] + half * ((i >> a) & 1) for a in range(3))) for i in range(8)]
        children = [(i, c) for i, c in children if below(depth, low) and ((depth + 1, *c) in leaves or below(depth + 1, c))]
        out = struct.pack("<f", 1.0) + bytes([sum(1 << i for i, _ in children)])
        return out + b"".join(node(depth + 1, c) for _, c in children)

    return node(0, (0, 0, 0))


def _in_box(o: hb.Obstacle, p: np.ndarray) -> bool:
    """Whether the point p (3,) lies in the box obstacle o (its pose turned or not)."""
    local = (p - o.pose[:3, 3]) @ o.pose[:3, :3]
    return bool(np.all(np.abs(local) <= np.asarray(o.shape.size) / 2 + 1e-9))


def test_octomaps_without_data_import_nothing_and_malformed_data_is_refused_by_name(tmp_path):
    robot = hb.load_robot("panda")
    empty = {"header": {"frame_id": "odom_combined"}, "octomap": {"binary": True, "resolution": 0.02, "data": []}}
    plain = import_moveit(*_problem(tmp_path, lambda s: s["world"].update(octomap=empty)), robot)
    assert plain.scenario is not None, plain.refused
    for data, message in (([1, [2, 3]], "expected a list of bytes"), ([1, 300], "expected a list of bytes"),
                          ([0, 0, 0], "bytes after")):
        bad = {"header": {"frame_id": "world"}, "octomap": {"binary": True, "resolution": 0.02, "data": data}}
        refused = import_moveit(*_problem(tmp_path, lambda s: s["world"].update(octomap=bad)), robot)
        assert refused.scenario is None and "world.octomap.octomap.data" in refused.refused, refused.refused
        assert message in refused.refused


def test_octomap_trees_read_back_their_occupied_leaves_binary_and_full():
    from harvestbench.perception._octomap import binary_octree, occupied_leaves

    rng = np.random.default_rng(4)
    keys = np.unique(rng.integers(32700, 32800, size=(300, 3)), axis=0)
    lows, edges = occupied_leaves(binary_octree(keys), binary=True)
    assert np.array_equal(np.unique(lows, axis=0), keys) and (edges == 1).all()
    base = (32768, 32768, 32768)
    leaves = {(16, *base): 2.0, (16, 32768, 32768, 32769): -1.0,        # an occupied and a free voxel
              (15, 32770, 32768, 32768): 0.5, (14, 32764, 32764, 32764): 0.3}  # pruned: 2 and 4 voxels an edge
    lows, edges = occupied_leaves(_full_octree(leaves), binary=False)
    got = {(tuple(l), int(e)) for l, e in zip(lows, edges)}
    assert got == {(base, 1), ((32770, 32768, 32768), 2), ((32764, 32764, 32764), 4)}
    with pytest.raises(hb.InputError, match="bytes after"):
        occupied_leaves(binary_octree(keys) + b"\x00", binary=True)
    # written by hand: the root's child 0 inner, child 1 a free leaf, child 2 an occupied leaf (a pruned
    # eighth of the tree); child 0's child 3 an occupied leaf (a pruned 64th)
    lows, edges = occupied_leaves(bytes([0b00100111, 0, 0b10000000, 0]), binary=True)
    assert {(tuple(l), int(e)) for l, e in zip(lows, edges)} == {((0, 32768, 0), 32768), ((16384, 16384, 0), 16384)}


@pytest.mark.parametrize("frame, turned", [("world", False), ("world", True), ("panda_link0", True)])
def test_a_moveit_scene_s_octomap_imports_as_obstacles_of_its_voxels(tmp_path, frame, turned):
    """Sensed occupancy (an OcTree of 2 cm voxels, a wall, placed by the octomap's origin, turned or not,
    in the world or the robot's root frame) becomes obstacles of exactly its voxels: each voxel's centre
    lies in one, a point a wall's depth behind it in none."""
    from harvestbench.perception._octomap import binary_octree

    res = 0.02
    wall = np.array([(x, y, z) for x in range(4) for y in range(-10, 10) for z in range(0, 25)]) + 32768
    data = [int(b) - 256 if b > 127 else int(b) for b in binary_octree(wall)]  # int8, as ROS writes them
    quaternion = [0.0, 0.0, float(np.sin(0.35)), float(np.cos(0.35))] if turned else [0.0, 0.0, 0.0, 1.0]
    origin = {"position": [0.45, 0.0, 0.2], "orientation": quaternion}
    octomap = {"header": {"frame_id": frame}, "origin": origin,
               "octomap": {"binary": True, "id": "OcTree", "resolution": res, "data": data}}
    robot = hb.load_robot("panda")
    imported = import_moveit(*_problem(tmp_path, lambda s: s["world"].update(octomap=octomap)), robot)
    assert imported.scenario is not None, imported.refused
    boxes = [o for o in imported.scenario.scene if o.name.startswith("octomap/")]
    assert 0 < len(boxes) < len(wall) and any("world.octomap" in n for n in imported.notes)
    lo = np.array([o.pose[:3, 3] - np.asarray(o.shape.size) / 2 for o in boxes])
    hi = np.array([o.pose[:3, 3] + np.asarray(o.shape.size) / 2 for o in boxes])
    T = hb.pose([0.45, 0.0, 0.2], [0.0, 0.0, 0.7 if turned else 0.0])
    if frame != "world":  # the robot's root frame stands at the robot's base
        T = imported.scenario.robot.base_pose @ T
    local = (wall - 32768 + 0.5) * res
    inside = lambda p: any(_in_box(o, p) for o in boxes)
    for q in local[::7]:  # each voxel's centre (every 7th), and a wall's depth behind it
        assert inside(T[:3, :3] @ q + T[:3, 3])
        assert not inside(T[:3, :3] @ (q + [4 * res, 0, 0]) + T[:3, 3])
    assert abs(sum(np.prod(o.shape.size) for o in boxes) - len(wall) * res ** 3) < 1e-9  # exactly the voxels


@pytest.mark.slow
def test_family_members_keep_their_padding(tmp_path):
    from harvestbench.benchmark import ScenarioResolver

    resolver = ScenarioResolver()
    refs0, _, _ = resolver.moveit_family(MBM / "table", "panda", 0.0)
    refs5, _, _ = resolver.moveit_family(MBM / "table", "panda", 0.05)
    assert set(refs0).isdisjoint(refs5)
    assert resolver.resolve(refs0[0]).padding_m == 0.0 and resolver.resolve(refs5[0]).padding_m == 0.05
    fresh = ScenarioResolver()  # another resolver imports the same problem from its reference alone
    assert fresh.resolve(refs5[0]).padding_m == 0.05 and fresh.resolve(refs5[0]) is not resolver.resolve(refs5[0])


def test_the_finger_opening_travels_with_the_start_state(tmp_path):
    """Joints the robot locks (the Panda's fingers) take the start state's values on import, keep
    them through a scenario file, and are written on export."""
    robot = hb.load_robot("panda").with_locked_joints({"panda_finger_joint1": 0.01, "panda_finger_joint2": 0.01})
    s = hb.Scenario("fingers", None, robot, hb.Scene(), robot.home, robot.home)
    back = import_moveit(*write_moveit(s, tmp_path), hb.load_robot("panda"))
    assert back.scenario.robot.locked_joints == robot.locked_joints
    assert any("panda_finger_joint1 = 0.01" in n for n in back.notes)
    again = hb.load_scenario(save_scenario(back.scenario, tmp_path / "f.yaml", "panda"))
    assert again.robot.locked_joints == robot.locked_joints


def test_locked_joints_are_a_setting_of_robots_and_scenarios(tmp_path):
    import pickle

    with pytest.raises(hb.RobotModelError, match="not a joint this robot locks"):
        hb.load_robot("panda", locked_joints={"panda_joint1": 0.2})
    opened = hb.load_robot("panda", locked_joints={"panda_finger_joint1": 0.04})
    assert pickle.loads(pickle.dumps(opened)).locked_joints["panda_finger_joint1"] == 0.04
    path = tmp_path / "s.yaml"
    path.write_text("robot: panda\nstart: home\ngoal: home\nlocked_joints: {panda_finger_joint2: 0.03}\n")
    assert hb.load_scenario(path).robot.locked_joints == {"panda_finger_joint1": 0.04, "panda_finger_joint2": 0.03}
    path.write_text("robot: panda\nstart: home\ngoal: home\nlocked_joints: {panda_joint3: 0.03}\n")
    with pytest.raises(hb.ScenarioError, match="locked_joints"):
        hb.load_scenario(path)


@pytest.mark.slow
def test_the_readme_s_mbm_spec_loads_every_problem():
    """tests/data/mbm/spec.yaml (README "MotionBenchMaker-format problems"): 60 problems x 4 planners x 3."""
    spec = load_spec(MBM / "spec.yaml")
    assert len(spec.trials()) == 720 and all(not f["skipped"] for f in spec.families)
