"""What the viewer shows (no browser: tests/test_viewer_browser.py drives one): scenarios, trials of a
run and harvest rows become clips that play the real motion; exports and the command's errors."""

import dataclasses
import re

import numpy as np
import pytest

import harvestbench as hb
from _limits import GENEROUS_LIMIT_S
from harvestbench.benchmark import run_benchmark, spec_from_mapping
from harvestbench.cli import main
from harvestbench.harvest import CycleSettings, generate_row, simulate_row
from _browser import free_port, hue_mask
from harvestbench._render import ROBOT_COLOUR
from harvestbench.harvest._figures import OUTCOME_COLOURS
from harvestbench.viewer import (Clip, Segment, ViewContent, content_of, export_gif, row_content, scenario_content,
                                 trial_content)


def test_a_scenario_plays_its_planned_trajectory_from_start_to_goal():
    s = hb.load_scenario("harvest_retreat")
    content = scenario_content(s, seed=1, time_limit_s=GENEROUS_LIMIT_S)
    (clip,) = content.clips
    (segment,) = clip.segments
    assert clip.duration > 0 and segment.attached is s.attached  # the carried fruit moves with the tool
    assert np.allclose(clip.at(0.0)[1], s.start) and np.allclose(clip.at(clip.duration)[1], s.goal, atol=1e-6)
    assert np.allclose(clip.at(-1.0)[1], s.start) and np.allclose(clip.at(1e9)[1], s.goal, atol=1e-6)
    # what is played is the checked motion: collision-free on the exact geometry, sample to sample
    assert s.context().validation.is_path_valid(segment.positions)
    tool = clip.tool_path()
    assert tool.shape == (len(segment.positions), 3)
    assert np.allclose(tool[0], s.robot.tcp_pose(s.start)[:3, 3]) and np.allclose(tool[-1], s.robot.tcp_pose(s.goal)[:3, 3])
    assert any("solved" in note for note in content.notes) and not clip.contacts


def test_an_invalid_start_is_shown_with_its_contacts_and_not_planned():
    s = hb.load_scenario("paper_2dof")
    stem = hb.Obstacle("stem_x", "stem", hb.Box((0.04, 0.04, 1.0)), hb.pose([0.7, 0.0, 0.0]))
    bad = dataclasses.replace(s, scene=s.scene.with_obstacles(stem), start=np.zeros(2))  # the arm along x, in it
    content = scenario_content(bad)
    (clip,) = content.clips
    assert clip.duration == 0 and np.allclose(clip.at(0.0)[1], bad.start)
    assert clip.contacts and {where for where, _ in clip.contacts} == {"start"}
    named = {name for _, c in clip.contacts for name in (c.first, c.second)}
    assert "stem_x" in named and any(n.startswith("link") for n in named)
    assert any(note.startswith("not planned") and "stem_x" in note for note in content.notes)


@pytest.mark.slow
def test_a_trial_of_a_run_replays_the_trajectory_the_trial_computed(tmp_path):
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["astar"], "runs": 1,
                              "time_limit_s": GENEROUS_LIMIT_S, "trajectory": True})
    trials = run_benchmark(spec, tmp_path / "run", workers=1)
    row = trials.iloc[0]
    content = trial_content(tmp_path / "run", row["trial_id"])
    (clip,) = content.clips
    assert clip.duration == pytest.approx(row["trajectory_duration_s"], rel=1e-9)
    assert np.allclose(clip.segments[0].positions[[0, -1]], np.array(row["path"])[[0, -1]])
    assert content_of(tmp_path / "run").clips[0].duration == clip.duration  # the only trial needs no id
    smoothed = run_benchmark(spec_from_mapping({**spec.to_mapping(), "smooth": True}), tmp_path / "smooth", workers=1)
    row = smoothed.iloc[0]  # smoothing has a time budget: the viewer plays the smoothed path the trial stored
    assert row["trajectory_path"] is not None and row["trajectory_path"] != row["path"]
    assert trial_content(tmp_path / "smooth").clips[0].duration == pytest.approx(row["trajectory_duration_s"], rel=1e-9)
    with pytest.raises(hb.HarvestBenchError, match=r"no trial 'x\|y\|0'; nearest trials: paper_2dof\|astar\|0"):
        trial_content(tmp_path / "run", "x|y|0")
    with pytest.raises(hb.HarvestBenchError, match=r"no trial 'paper_2dof'.*quote"):  # cut at the shell's pipe
        trial_content(tmp_path / "run", "paper_2dof")
    with pytest.raises(hb.HarvestBenchError, match="paper_2dof: no such run folder; --trial needs"):
        content_of("paper_2dof", trial="paper_2dof|astar|0")
    with pytest.raises(hb.HarvestBenchError, match="missing: no such run folder"):
        content_of(tmp_path / "missing", trial="paper_2dof|astar|0")
    with pytest.raises(hb.HarvestBenchError, match="not a benchmark run folder"):
        content_of(tmp_path)


@pytest.mark.slow
def test_a_harvest_row_gives_a_clip_per_pick_with_fruits_coloured_by_outcome():
    robot = hb.load_robot("rv_e2_slide")
    row = generate_row(3, 1.6)
    result = simulate_row(robot, row, CycleSettings(planner="rrt_connect_native", seed=3, smooth=False))
    content = row_content(result)
    moved = [p for p in result.picks if any(leg.trajectory is not None for leg in p.legs)]
    assert len(content.clips) == len(moved) > 0
    for pick in result.picks:
        assert content.colours[pick.fruit] == OUTCOME_COLOURS[pick.outcome]  # the row figure's palette
    clip = content.clips[0]
    pick = moved[0]
    legs = [leg for leg in pick.legs if leg.trajectory is not None]
    assert [s.name for s in clip.segments] == [leg.name for leg in legs]
    assert clip.duration == pytest.approx(sum(leg.trajectory.duration for leg in legs))
    assert clip.carried == pick.fruit and any(s.attached is not None for s in clip.segments)
    carrying = [s.attached is not None for s in clip.segments]
    first = carrying.index(True)  # the fruit stays picked after it is dropped (home leg): never back on the plant
    assert [clip.picked(s) for s in clip.segments] == [i >= first for i in range(len(clip.segments))]
    assert not carrying[-1] and clip.picked(clip.segments[-1])
    assert {o.kind for o in clip.obstacles} >= {"vehicle"}  # the vehicle at the fruit's stop comes with its clip
    stop = next(f.stop for f in row.fruits if f.fruit.name == pick.fruit)
    assert np.allclose(clip.segments[0].robot.base_pose, row.vehicle_pose(stop))


@pytest.mark.slow
def test_a_gif_shows_the_motion_frame_by_frame(tmp_path):
    from PIL import Image

    content = scenario_content("paper_2dof", "rrt_connect_native", time_limit_s=GENEROUS_LIMIT_S)  # seeded here
    out = export_gif(content, tmp_path / "motion.gif", max_frames=4, size_px=(320, 240))
    with Image.open(out) as gif:
        assert gif.n_frames == 4 and gif.size == (320, 240)
        assert abs(gif.info["duration"] - 1000 * content.clips[0].duration / 3) <= 10  # real time (GIF: 10 ms steps)
        robot, drawn = [], np.zeros((240, 320), dtype=bool)
        for k in range(gif.n_frames):
            gif.seek(k)
            image = np.asarray(gif.convert("RGB"))
            robot.append(hue_mask(image, ROBOT_COLOUR, hue_tol_deg=8))
            drawn |= np.any(image < 250, axis=2)
    # the frames are filled (the scene once sat in a corner, half the picture empty): along one side the
    # drawing spans at least 85 % of the frame (below its title line), along the other at least half
    rows, cols = np.flatnonzero(drawn[20:].any(axis=1)), np.flatnonzero(drawn.any(axis=0))
    spans = sorted([(rows[-1] - rows[0]) / 220, (cols[-1] - cols[0]) / 320])
    assert spans[1] >= 0.85 and spans[0] >= 0.5, spans
    assert all(m.sum() > 100 for m in robot)  # the robot is drawn in every frame ...
    assert all((a != b).sum() > 150 for a, b in zip(robot, robot[1:]))  # ... and it moves between frames
    still = ViewContent("still", content.robot, content.scene,
                        (Clip("rest", (Segment("rest", content.robot, np.array([0.0, 1.0]),
                                               np.repeat(content.clips[0].start[None], 2, axis=0)),),
                              content.clips[0].start, content.clips[0].start),))
    with Image.open(export_gif(still, tmp_path / "still.gif", max_frames=3, size_px=(320, 240))) as gif:
        masks = []
        for k in range(gif.n_frames):
            gif.seek(k)
            masks.append(hue_mask(np.asarray(gif.convert("RGB")), ROBOT_COLOUR, hue_tol_deg=8))
    # a robot at rest stays put (a few edge pixels change with each frame's palette): the check can fail
    assert all((a != b).sum() < 60 for a, b in zip(masks, masks[1:]))


@pytest.mark.parametrize("argv, expect", [
    (["view", "paper_2dof", "--export", "x.png"], r"--export.*\.html"),
    (["view", "paper_2dof", "--gif", "x.html"], r"--gif.*\.gif"),
    (["view", "paper_2dof", "--trial", "a|b|0"], r"run folder"),
    (["view", "paper_2dof", "--port", "80"], r"--port"),
    (["view", "no_such_scenario"], r"no_such_scenario"),
])
def test_the_view_command_refuses_bad_input(argv, expect, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own checks
        code = exc.code
    assert code == 2 and re.search(expect, capsys.readouterr().err)
    assert not list(tmp_path.iterdir())  # nothing written


@pytest.mark.slow
def test_the_view_command_exports_a_page_and_a_gif(tmp_path, capsys):
    page, gif = tmp_path / "p.html", tmp_path / "p.gif"
    assert main(["view", "paper_2dof", "--export", str(page), "--gif", str(gif)]) == 0
    out = capsys.readouterr().out
    assert f"wrote {page}" in out and f"wrote {gif}" in out and "solved" in out
    assert page.stat().st_size > 100_000 and "__VISER_EMBED_DATA__" in page.read_text()


@pytest.mark.slow
def test_the_viewer_switches_clips_seeks_and_plays_then_stops(monkeypatch, capsys):
    """The live viewer without a browser: a harvest row's clips, the slider's range, the joint values,
    the playback thread; the commands `harvest-row --view` and `view` serve it until it is stopped."""
    import time

    from harvestbench.viewer import Viewer

    robot = hb.load_robot("rv_e2_slide")
    result = simulate_row(robot, generate_row(3, 1.6), CycleSettings(planner="rrt_connect_native", seed=3, smooth=False))
    content = row_content(result)
    with Viewer(content, port=free_port()) as viewer:
        assert viewer.url == f"http://localhost:{viewer.port}"
        viewer.select(len(content.clips) - 1)
        clip = content.clips[-1]
        assert viewer.slider.max == pytest.approx(np.ceil(clip.duration * 100) / 100)
        before = viewer.joints.content
        viewer.seek(clip.duration / 2)
        assert viewer.joints.content != before and viewer.info.content == clip.info
        ghosts = [n for n in viewer.view._clip_nodes if n.name.startswith("/ghost/")]
        assert len(ghosts) == 2 * len(robot.geometries) and all(n.visible for n in ghosts)
        viewer.view.set_visibility(ghosts=False, path=False, collision=False)
        assert not any(n.visible for n in ghosts + viewer.view.collision_nodes)
        assert not any(n.visible for n in viewer.view._clip_nodes if n.name == "/clip/tool_path")
        viewer.select(0)  # a new clip: what to show comes from the checkboxes again
        assert all(n.visible for n in viewer.view.collision_nodes)
        viewer.seek(0.0)
        viewer.play()
        deadline = time.monotonic() + 120
        while viewer.slider.value == 0.0 and time.monotonic() < deadline:
            time.sleep(0.05)
        assert viewer.slider.value > 0.0  # the playback thread moves the time on
    assert not viewer._thread.is_alive()

    served = []
    monkeypatch.setattr(Viewer, "wait", lambda self: (served.append(self.content.title), self.stop()))
    port = free_port()
    assert main(["harvest-row", "--seed", "3", "--length", "1.6", "--no-smooth", "--view", "--port", str(port)]) == 0
    assert main(["view", "paper_2dof", "--no-plan", "--port", str(port)]) == 0
    assert served == ["harvest row 3", "paper_2dof"]
    assert "viewer: open http://localhost:" in capsys.readouterr().out
    assert main(["harvest-row", "--seeds", "3-4", "--view"]) == 2  # one row only
    assert "--view shows one row" in capsys.readouterr().err
    with pytest.raises(hb.HarvestBenchError, match="--host 10.255.255.1: this machine cannot listen there"):
        Viewer(content, host="10.255.255.1", port=free_port())  # an address of another machine: refused, not a hang
    with Viewer(content, port=free_port()) as busy:  # a port already taken: said, and the next free one served
        assert main(["view", "paper_2dof", "--no-plan", "--port", str(busy.port)]) == 0
    assert f"port {busy.port} is taken; serving on" in capsys.readouterr().out


@pytest.mark.slow
def test_the_urdfs_visual_meshes_are_drawn_where_it_has_them():
    from harvestbench.viewer import Clip, Segment, ViewContent, Viewer

    panda = hb.load_robot("panda")  # example-robot-data's panda.urdf: COLLADA visual meshes beside STL collision ones
    visuals = panda.visual_geometries()
    assert len(visuals) == 11 and all(isinstance(v.shape, hb.Mesh) for v in visuals)
    assert {v.link for v in visuals} <= set(panda.link_names)
    poses = panda.visual_poses(panda.home)
    assert poses.shape == (11, 4, 4)
    link = {v.link: T for v, T in zip(visuals, poses)}["panda_link4"]
    assert np.allclose(link, panda.link_poses(panda.home)["panda_link4"])  # placed on its link
    assert hb.load_robot("rv_e2_slide").visual_geometries() == ()  # primitives only: the collision shapes are drawn
    still = Segment("rest", panda, np.zeros(1), panda.home[None, :])
    content = ViewContent("panda", panda, hb.Scene(), (Clip("home", (still,), panda.home, panda.home),))
    with Viewer(content, port=free_port(), visual=True) as viewer:
        assert len(viewer.view.visual_nodes) == 11 and viewer.show_visual.value and not viewer.show_visual.disabled
    with Viewer(content, port=free_port()) as viewer:  # off unless asked for (loading the meshes takes a second)
        assert viewer.view.visual_nodes == [] and viewer.show_visual.disabled


@pytest.mark.slow
def test_hb_view_serves_or_writes_what_it_is_given(tmp_path):
    from harvestbench.viewer import Viewer

    out = hb.view("paper_2dof", planner="rrt_connect_native", gif=tmp_path / "p.gif")
    assert out == tmp_path / "p.gif" and out.stat().st_size > 0
    viewer = hb.view("paper_2dof", planner=None, port=free_port())
    try:
        assert isinstance(viewer, Viewer) and viewer.content.clips[0].duration == 0  # not planned: at rest
    finally:
        viewer.stop()


@pytest.mark.slow
def test_a_perceived_scene_is_shown_with_its_truth_and_the_cameras_points():
    """A scenario planned on a camera's cloud: the viewer draws the true obstacles see-through beside the
    seen boxes, and the camera's returns as points; both can be hidden."""
    from harvestbench.perception import DepthCamera, DepthNoise, perceive
    from harvestbench.viewer import Viewer

    truth = hb.load_scenario("paper_2dof")
    seen = perceive(truth, DepthCamera.looking_at([0.1, -1.0, 0.4], [0.1, 0.55, 0.0], width_px=120, height_px=90),
                    DepthNoise(0.005, seed=0))
    content = scenario_content(seen, "rrt_connect_native", time_limit_s=GENEROUS_LIMIT_S)
    assert content.truth is truth.scene and content.points.shape[1] == 3 and len(content.points) > 100
    assert "planned on what a camera saw" in content.notes[-1]
    with Viewer(content, port=free_port()) as viewer:
        view = viewer.view
        assert len(view.truth_nodes) == len(truth.scene) and view.points_node is not None
        assert all(n.visible for n in view.truth_nodes) and viewer.show_truth.value and viewer.show_points.value
        viewer.show_truth.value = False
        viewer.show_points.value = False
        viewer._apply_visibility()
        assert not any(n.visible for n in view.truth_nodes) and not view.points_node.visible
