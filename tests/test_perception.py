"""What the robot sees (issue 29, first part): point clouds as obstacles on both backends, PLY files, and
a simulated depth camera with seeded noise."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import harvestbench as hb
from harvestbench import InputError, ScenarioError
from harvestbench.collision._throughput import compare_backends
from harvestbench.perception import DepthCamera, DepthNoise, PointCloud, read_ply, write_ply

FRONT = hb.Obstacle("front", "other", hb.Box((0.2, 0.2, 0.2)), hb.pose([1.0, 0.0, 0.0]))
BACK = hb.Obstacle("back", "other", hb.Box((0.6, 0.6, 0.6)), hb.pose([2.0, 0.0, 0.0]))


def _camera(**settings) -> DepthCamera:
    """A camera at the origin looking along +x (64 x 48 pixels: its centre pixels see the x axis)."""
    return DepthCamera.looking_at([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], width_px=64, height_px=48, **settings)


def test_the_camera_sees_a_box_in_front_at_its_distance_and_not_what_it_hides():
    image = _camera().capture(hb.Scene([FRONT, BACK]))
    assert image.depth.shape == (48, 64)
    centre = image.depth[23:25, 31:33]
    assert np.allclose(centre, 0.9, atol=1e-12)  # the front face of the front box, 0.9 m along the axis
    seen = image.points()
    assert np.all(seen[:, 0] <= 1.7 + 1e-9)  # nothing behind the back box's face ...
    behind_front = (np.abs(seen[:, 1]) < 0.05) & (np.abs(seen[:, 2]) < 0.05)
    assert np.allclose(seen[behind_front, 0], 0.9)  # ... and none of it where the front box hides it
    alone = _camera().capture(hb.Scene([BACK]))
    assert np.allclose(alone.depth[23:25, 31:33], 1.7)  # the back box itself, once the front one is gone
    assert np.isfinite(image.depth).sum() == np.isfinite(alone.depth).sum()  # the back box's silhouette holds the front's
    far = _camera(max_range_m=1.5).capture(hb.Scene([BACK]))
    assert not np.isfinite(far.depth).any()  # out of range: no return


@pytest.mark.parametrize("shape, expected", [
    (hb.Sphere(0.25), 0.75), (hb.Cylinder(0.1, 1.0), 0.9), (hb.Capsule(0.1, 1.0), 0.9),
])
def test_the_camera_casts_every_primitive_exactly(shape, expected):
    """A sphere's, a cylinder's (its side, axis along z) and a capsule's nearest point on the optical axis."""
    image = _camera().capture(hb.Scene([hb.Obstacle("o", "other", shape, hb.pose([1.0, 0.0, 0.0]))]))
    assert image.depth[23:25, 31:33] == pytest.approx(np.full((2, 2), expected), abs=2e-3)  # (pixel centres: a hair off axis)


def test_depth_noise_is_seeded_grows_with_range_and_drops_pixels():
    scene = hb.Scene([BACK])
    clean = _camera().capture(scene).depth
    noise = DepthNoise(sigma_at_1m_m=0.01, exponent=2.0, dropout=0.2, seed=7)
    a, b = _camera().capture(scene, noise).depth, _camera().capture(scene, noise).depth
    assert np.array_equal(a, b, equal_nan=True)  # the same seed, the same image
    other = _camera().capture(scene, DepthNoise(0.01, 2.0, 0.2, seed=8)).depth
    assert not np.array_equal(a, other, equal_nan=True)
    valid = np.isfinite(clean)
    lost = valid & ~np.isfinite(a)
    assert 0.1 < lost.sum() / valid.sum() < 0.3  # about a fifth dropped
    errors = (a - clean)[valid & np.isfinite(a)]
    assert 0.5 * 0.01 * 1.7**2 < errors.std() < 1.5 * 0.01 * 1.7**2  # sigma x depth^2 at 1.7 m


def test_a_cloud_round_trips_through_ply(tmp_path):
    points = np.random.default_rng(0).normal(size=(1000, 3))
    for binary in (True, False):
        path = write_ply(points, tmp_path / f"cloud_{binary}.ply", binary=binary)
        assert np.array_equal(read_ply(path), points)
    (tmp_path / "bad.ply").write_text("not a ply file\n")
    with pytest.raises(InputError, match=r"bad.ply: not a PLY file"):
        read_ply(tmp_path / "bad.ply")


def test_a_clouds_boxes_hold_every_points_ball_and_merge_runs():
    """No contact with a point is missed: a ball of radius r around each point lies in a box; runs of
    voxels along x are one box (fewer boxes than voxels)."""
    rng = np.random.default_rng(1)
    cloud = PointCloud(rng.uniform(-0.2, 0.2, size=(3000, 3)), point_radius_m=0.004, voxel_m=0.03,
                       pose=hb.pose([0.3, 0.1, 0.2], [0.1, 0.2, 0.3]))
    centres, sizes = cloud.boxes()
    assert len(centres) < len(cloud.voxels())
    ball = rng.normal(size=(3000, 3))
    ball = cloud.points + 0.004 * ball / np.linalg.norm(ball, axis=1, keepdims=True)  # a point of each ball's surface
    inside = np.any(np.all(np.abs(ball[:, None, :] - centres[None]) <= sizes[None] / 2 + 1e-12, axis=2), axis=1)
    assert inside.all()
    obstacles = cloud.obstacles("scan", "leaf")
    assert obstacles[0].name == "scan/0" and obstacles[0].kind == "leaf" and len(obstacles) == len(centres)
    world = obstacles[0].pose[:3, 3]
    assert np.allclose(world, cloud.pose[:3, :3] @ centres[0] + cloud.pose[:3, 3])


def test_a_perceived_cloud_blocks_the_robot_on_both_backends_alike():
    """The camera's cloud of a scene, as obstacles: python-fcl and the fast backend agree on seeded
    states (no miss), and a state through the true stem collides with its cloud too."""
    truth = hb.load_scenario("paper_2dof")
    camera = DepthCamera.looking_at([0.5, -1.5, 0.3], [0.5, 0.5, 0.0], width_px=160, height_px=120)
    cloud = camera.capture(truth.scene, DepthNoise(0.002, seed=0)).cloud(point_radius_m=0.005, voxel_m=0.02)
    perceived = hb.Scene(cloud.obstacles("seen", "stem"))
    context = hb.PlanningContext(truth.robot, perceived, backend="fast")
    result = compare_backends(context.planning, samples=3000, seed=0)
    assert result["misses"] == 0 and result["false_positive_rate"] <= 0.005
    true_checker = truth.context().planning
    states = truth.robot.random_configurations(2000, np.random.default_rng(2))
    in_truth = ~true_checker.is_valid_batch(states)
    seen_too = ~context.planning.is_valid_batch(states)
    assert in_truth.sum() > 50 and (seen_too & in_truth).sum() >= 0.5 * in_truth.sum()  # what it sees, it avoids


def test_a_scenario_names_a_cloud_inline_or_by_ply_file(tmp_path):
    write_ply(np.random.default_rng(0).uniform([-0.05, -0.05, 0.0], [0.05, 0.05, 0.5], size=(15000, 3)),
              tmp_path / "plant.ply")
    body = ("robot: planar_2r\nstart: [0, 0]\ngoal: [1.0, 0.5]\nobstacles:\n"
            "  - {name: scan, kind: stem, shape: point_cloud, file: plant.ply, point_radius_m: 0.005, voxel_m: 0.02, "
            "xyz: [0.7, 0.0, -0.2]}\n"
            "  - {name: few, kind: leaf, shape: point_cloud, points: [[0.5, 0.5, 0.0], [0.52, 0.5, 0.0]]}\n")
    (tmp_path / "cloudy.yaml").write_text(body)
    scenario = hb.load_scenario(tmp_path / "cloudy.yaml")
    names = [o.name for o in scenario.scene]
    assert names[0] == "scan/0" and "few/0" in names and len(scenario.scene.of_kind("leaf")) == 1
    assert scenario.scene["few/0"].shape.size == pytest.approx((0.03, 0.01, 0.01))  # their run: the 2 cm between, + 5 mm
    for broken, message in ((body.replace("file: plant.ply", "file: missing.ply"), r"obstacles\[0\]\.file.*missing.ply"),
                            (body.replace("file: plant.ply, ", ""), r"obstacles\[0\]\.file.*one of the two"),
                            (body.replace("[0.52, 0.5, 0.0]", "[0.52, 0.5]"), r"obstacles\[1\]\.points\[1\]"),
                            (body.replace("voxel_m: 0.02", "voxel_m: 0.0005"), r"obstacles\[0\]\.voxel_m.*larger voxel_m")):
        (tmp_path / "broken.yaml").write_text(broken)
        with pytest.raises(ScenarioError, match=message):
            hb.load_scenario(tmp_path / "broken.yaml")


def _perceived_spec(camera: dict, **family):
    from harvestbench.benchmark._spec import spec_from_mapping

    return spec_from_mapping({"name": "seen", "families": [{"type": "perceived", "base": "paper_2dof",
                                                            "cameras": [camera], **family}],
                              "planners": ["rrt_connect_native"], "runs": 2, "time_limit_s": 300.0,
                              "trajectory": False})


def test_a_perceived_family_plans_on_what_it_sees_and_reports_collisions_in_truth():
    """A camera that looks away sees none of paper_2dof's stems: every plan is found on the empty
    perceived scene and collides with a true stem (the straight line does), and is reported so; a camera
    in front of the stems sees them, and no plan collides. The family's rows add up: noise levels x
    paddings x noise seeds x runs, each row with its noise, padding and seed."""
    from harvestbench.benchmark import summarize
    from harvestbench.benchmark._summary import perceived_table
    from harvestbench.benchmark._trial import run_trial

    import pandas as pd

    away = _perceived_spec({"eye": [0.0, 0.0, 0.5], "target": [0.0, -1.0, 0.5]}, noise_m=[0.0, 0.01],
                           padding_m=[0.0, 0.01], noise_seeds=2)
    assert len(away.scenarios) == 2 * 2 * 2 and len(away.trials()) == 16
    rows = pd.DataFrame([run_trial(t, away.resolver) for t in away.trials()])
    assert rows["success"].all() and rows["true_collision"].all()
    assert set(rows["perceived_outcome"]) == {"solved, collides in truth"}
    assert rows["true_first_contact"].str.contains("stem_").all() and (rows["true_clearance_m"] == 0).all()
    assert sorted(set(zip(rows["perceived_noise_m"], rows["perceived_padding_m"], rows["perceived_seed"]))) == \
        [(n, p, s) for n in (0.0, 0.01) for p in (0.0, 0.01) for s in (0, 1)]
    table = perceived_table(rows)
    assert len(table) == 4 and table["runs"].sum() == 16 and (table["true-collision rate"] == 1.0).all()
    front = _perceived_spec({"eye": [0.1, -1.5, 0.6], "target": [0.1, 0.55, 0.0], "width_px": 200, "height_px": 150})
    rows = pd.DataFrame([run_trial(t, front.resolver) for t in front.trials()])
    assert rows["success"].all() and not rows["true_collision"].any()
    assert set(rows["perceived_outcome"]) == {"solved"} and (rows["true_clearance_m"] > 0).all()
    assert len(summarize(rows)) == 1


def test_the_report_of_a_perceived_run_has_its_table_figure_and_padding_answer(tmp_path):
    """Rows of a perceived family, written to a run folder: the report adds the per noise and padding
    table (collisions in truth with Wilson intervals), the padding each noise level needs for at most
    1 % true collisions, perceived.csv and perceived.png."""
    from harvestbench.benchmark import RunStore, build_report
    from harvestbench.benchmark._summary import padding_needed, perceived_table
    from harvestbench.benchmark._trial import run_trial

    import pandas as pd

    spec = _perceived_spec({"eye": [0.1, -1.5, 0.6], "target": [0.1, 0.55, 0.0], "width_px": 200, "height_px": 150},
                           noise_m=[0.0, 0.02], padding_m=[0.0, 0.03])
    store = RunStore(tmp_path / "run")
    store.start(spec, resume=False)
    rows = [run_trial(t, spec.resolver) for t in spec.trials()]
    for row in rows:
        store.append(row)
    store.unlock()
    import json

    recorded = json.loads((tmp_path / "run" / "meta.json").read_text())["scenario_files"]
    assert [Path(p).name for p in recorded] == ["paper_2dof.yaml"]  # the family's base: an edit is noticed
    report = build_report(tmp_path / "run", arena=False)
    assert "Perceived scenes" in report.markdown and "observed true-collision rate is at most 1 %" in report.brief
    assert (tmp_path / "run" / "perceived.png").stat().st_size > 10_000
    table = perceived_table(pd.DataFrame(rows))
    assert len(table) == 4 and list(table["runs"]) == [2, 2, 2, 2]
    assert (table.loc[table["padding [m]"] == 0.03, "solved"] == 0).all()  # 3 cm more: the goal is inside what was seen
    needed = padding_needed(table).set_index("noise at 1 m [m]")
    assert needed.loc[0.0, "padding needed [m]"] == 0.0 and needed.loc[0.0, "success there"] == "2/2"
    from harvestbench.viewer._content import trial_content

    solved = next(r for r in rows if r["success"])  # `view` of a trial: its family builds the perceived scene again
    content = trial_content(tmp_path / "run", solved["trial_id"])
    assert content.truth is not None and len(content.points) > 100 and "camera saw" in content.notes[-1]


def test_a_perceived_problem_is_rebuilt_by_its_spec_only():
    from harvestbench.benchmark import ScenarioResolver

    with pytest.raises(hb.HarvestBenchError, match="made by its spec's family"):
        ScenarioResolver().resolve("perceived:paper_2dof:0.0:0.0:0")


def test_the_truth_is_rechecked_at_the_revalidation_resolution_joint_by_joint():
    """A plan's segment is cut so that no joint moves more than its re-validation step: a thin true
    obstacle between two coarse samples is found, and its contact named (the clearance then 0)."""
    from harvestbench.perception import perceived_scenario, truth_columns
    from harvestbench.perception._perceived import states_along

    truth = hb.load_scenario("paper_2dof")
    wall = hb.Obstacle("thin", "stem", hb.Box((0.003, 0.4, 0.4)), hb.pose([0.62, 0.0, 0.0]))
    scene = hb.Scene([wall])
    truth = dataclasses.replace(truth, scene=scene)
    seen = perceived_scenario(truth, PointCloud(np.empty((0, 3))), 0.0)  # nothing seen
    a, b = np.array([-0.3, 0.0]), np.array([0.3, 0.0])  # the tool (0.86 m out) sweeps through the wall
    steps = np.asarray(seen.context(backend="fcl").validation.joint_steps)
    states = states_along(np.array([a, b]), steps)
    assert np.all(np.abs(np.diff(states, axis=0)) <= steps + 1e-12) and np.allclose(states[[0, -1]], [a, b])
    row = truth_columns(seen, np.array([a, b]), None, True)
    assert row["true_collision"] and "thin" in row["true_first_contact"] and row["true_clearance_m"] == 0.0
    assert row["perceived_outcome"] == "solved, collides in truth"
    refused = truth_columns(seen, None, None, False)
    assert refused["perceived_outcome"] == "refused, truth unknown" and refused["true_collision"] is None


def test_a_cloud_is_no_attached_object_and_errors_name_the_files_entries(tmp_path):
    body = ("robot: planar_2r\nstart: [0, 0]\ngoal: [1.0, 0.5]\nobstacles:\n"
            "  - {name: a, kind: leaf, shape: point_cloud, points: [[0.5, 0.5, 0.0]]}\n"
            "  - {name: b, kind: leaf, shape: box, size: [0.1, 0.1, 0.1], xyz: [0.5, -0.5, 0]}\n"
            "  - {name: a/0, kind: leaf, shape: box, size: [0.1, 0.1, 0.1], xyz: [-0.5, 0.5, 0]}\n")
    (tmp_path / "s.yaml").write_text(body)
    with pytest.raises(ScenarioError, match=r"obstacles\[2\]\.name.*'a/0' is used twice \(first by obstacles\[0\]\)"):
        hb.load_scenario(tmp_path / "s.yaml")
    held = body.split("  - {name: b")[0] + "attached: {name: f, shape: point_cloud, radius: 0.02, length: 0.05}\n"
    (tmp_path / "s.yaml").write_text(held)
    with pytest.raises(ScenarioError, match=r"attached\.shape.*point_cloud"):
        hb.load_scenario(tmp_path / "s.yaml")


def test_a_cloud_reads_from_pcd_as_pcl_writes_it(tmp_path):
    """PCD (PCL's format): a round trip, binary and ascii; PCL's usual float32 x y z rgb of an organised
    cloud (NaN where a pixel returned nothing: dropped); binary_compressed and other files refused by
    name; a scenario's cloud from a .pcd file."""
    from harvestbench.perception import read_cloud, read_pcd, write_pcd

    points = np.random.default_rng(0).normal(size=(500, 3))
    for binary in (True, False):
        assert np.array_equal(read_pcd(write_pcd(points, tmp_path / f"c{binary}.pcd", binary=binary)), points)
    organised = np.zeros(4, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<f4")])
    organised["x"], organised["y"], organised["z"] = [0.5, np.nan, 1.0, 2.0], [0.1, np.nan, 0.2, 0.3], [1, np.nan, 2, 3]
    header = ("VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 2\n"
              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA binary\n")
    (tmp_path / "pcl.pcd").write_bytes(header.encode() + organised.tobytes())
    got = read_cloud(tmp_path / "pcl.pcd")
    assert got.shape == (3, 3) and np.allclose(got[:, 0], [0.5, 1.0, 2.0])
    (tmp_path / "z.pcd").write_bytes(header.replace("binary", "binary_compressed").encode() + b"\0" * 64)
    with pytest.raises(InputError, match=r"z.pcd: .*binary_compressed is not read"):
        read_pcd(tmp_path / "z.pcd")
    with pytest.raises(InputError, match=r"cloud.xyz: expected a point cloud file ending .ply or .pcd"):
        read_cloud(tmp_path / "cloud.xyz")
    write_pcd(points * 0.05 + [0.7, 0.0, 0.0], tmp_path / "plant.pcd")
    (tmp_path / "s.yaml").write_text("robot: planar_2r\nstart: [0, 0]\ngoal: [1.0, 0.5]\nobstacles:\n"
                                     "  - {name: scan, kind: stem, shape: point_cloud, file: plant.pcd}\n")
    assert hb.load_scenario(tmp_path / "s.yaml").scene["scan/0"].kind == "stem"
