"""Scenario files: every shipped one loads as designed; bad input names the file and the field."""

import textwrap
from pathlib import Path

import numpy as np
import pytest

import harvestbench as hb
from harvestbench import ScenarioError
from harvestbench._resources import scenarios_dir

SHIPPED = sorted(p.stem for p in scenarios_dir().glob("*.yaml"))


def test_the_required_scenarios_are_shipped():
    assert {"paper_2dof", "paper_6dof", "harvest_approach", "harvest_retreat", "no_path"} <= set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scenario_loads_and_is_valid_as_designed(name):
    s = hb.load_scenario(name)
    checker = s.checker()
    assert s.start.shape == s.goal.shape == (s.robot.dof,)
    assert s.robot.within_limits(s.start) and s.robot.within_limits(s.goal)
    assert checker.is_valid(s.start) == s.expected.get("start_valid", True), checker.explain(s.start)
    assert checker.is_valid(s.goal) == s.expected.get("goal_valid", True), checker.explain(s.goal)
    if "straight_line_valid" in s.expected:
        assert checker.is_motion_valid(s.start, s.goal) == s.expected["straight_line_valid"]


def test_paper_2dof_straight_line_collides_with_a_stem():
    s = hb.load_scenario("paper_2dof")
    checker = s.checker()
    assert not checker.is_motion_valid(s.start, s.goal)
    ok, t = checker.last_valid_on_motion(s.start, s.goal)
    blocked = s.start + (t + 0.02) * (s.goal - s.start)
    assert not ok and any(c.second.startswith("stem") for c in checker.contacts(blocked))


def test_harvest_scenarios_share_the_greenhouse_and_retreat_carries_the_fruit():
    approach, retreat = hb.load_scenario("harvest_approach"), hb.load_scenario("harvest_retreat")
    kinds = {o.kind for o in approach.scene}
    assert {"pipe", "vehicle", "camera", "stem", "leaf", "crate", "fruit"} <= kinds
    assert "fruit_target" in [o.name for o in approach.scene]
    assert "fruit_target" not in [o.name for o in retreat.scene]  # it is in the gripper now
    assert retreat.attached is not None and retreat.attached.shape.length == pytest.approx(0.30)
    assert retreat.start == pytest.approx(approach.configuration("grasp"))


def test_no_path_goal_is_cut_off_from_the_start():
    """A full 2-degree scan of the C-space: start and goal lie in different free components."""
    from scipy import ndimage

    s = hb.load_scenario("no_path")
    checker = s.checker()
    a = np.radians(np.arange(-180, 181, 2.0))
    b = np.radians(np.arange(-170, 171, 2.0))
    free = checker.is_valid_batch(np.array([[x, y] for x in a for y in b])).reshape(len(a), len(b))
    labels, _ = ndimage.label(free)

    def cell(q):
        return np.argmin(abs(a - q[0])), np.argmin(abs(b - q[1]))

    assert labels[cell(s.start)] != labels[cell(s.goal)]
    assert labels[cell(s.start)] and labels[cell(s.goal)]


def _write(tmp_path, body):
    path = tmp_path / "bad.yaml"
    path.write_text(textwrap.dedent(body))
    return path


GOOD = """\
    name: tiny
    robot: planar_2r
    start: [0.0, 0.0]
    goal: [0.5, 0.5]
    obstacles:
      - {name: post, kind: stem, shape: box, size: [0.04, 0.04, 1.0], xyz: [0.0, 0.6, 0.0]}
"""


def test_minimal_scenario_loads(tmp_path):
    s = hb.load_scenario(_write(tmp_path, GOOD))
    assert s.name == "tiny" and len(s.scene) == 1 and s.attached is None
    assert s.resolution == hb.MotionResolution()


@pytest.mark.parametrize("edit, field", [
    (lambda t: t + "colour: red\n", "'colour'"),                                         # unknown key
    (lambda t: t.replace("name: post,", "name: post, sise: [1, 1, 1],"), "obstacles[0].sise"),
    (lambda t: t.replace("start: [0.0, 0.0]", "start: fast"), "'start'"),                 # wrong type
    (lambda t: t.replace("goal: [0.5, 0.5]", "goal: [0.5, 0.5, 0.5]"), "'goal'"),         # wrong length
    (lambda t: t.replace("goal: [0.5, 0.5]", "goal: [0.5, 3.1]"), "'goal[1]'"),           # outside limits
    (lambda t: t.replace("start: [0.0, 0.0]\n", ""), "'start': missing"),                 # missing field
    (lambda t: t.replace("robot: planar_2r", "robot: planar_3r"), "'robot'"),            # unknown robot
    (lambda t: t.replace("kind: stem", "kind: tree"), "obstacles[0].kind"),
    (lambda t: t.replace("size: [0.04, 0.04, 1.0]", "size: [0.04, -0.04, 1.0]"), "obstacles[0].size[1]"),
    (lambda t: t.replace("xyz: [0.0, 0.6, 0.0]", "xyz: [0.0, 0.6]"), "obstacles[0].xyz"),
    (lambda t: t + "resolution: {angle_rad: 0.01, distance: 0.01}\n", "resolution.distance"),
    (lambda t: t + "attached: {name: f, shape: sphere, radius: 0.02, touch_links: [hand]}\n",
     "attached.touch_links[0]"),
    (lambda t: t + "  - {name: post, kind: stem, shape: sphere, radius: 0.1}\n", "obstacles[1].name"),
    (lambda t: t + "start: [0.1, 0.1]\n", "'start' is given twice"),
    (lambda t: t + "padding_m: -0.01\n", "'padding_m'"),
    (lambda t: t + "speed_scale: 1.5\n", "'speed_scale'"),
])
def test_bad_input_names_the_file_and_field(tmp_path, edit, field):
    path = _write(tmp_path, edit(textwrap.dedent(GOOD)))
    with pytest.raises(ScenarioError) as info:
        hb.load_scenario(path)
    message = str(info.value)
    assert str(path) in message
    assert field in message


def test_not_yaml_and_missing_file(tmp_path):
    with pytest.raises(ScenarioError, match="not valid YAML"):
        hb.load_scenario(_write(tmp_path, "name: [unclosed\n"))
    with pytest.raises(ScenarioError, match="does not exist"):
        hb.load_scenario(tmp_path / "nowhere.yaml")


def test_degrees_and_named_configurations(tmp_path):
    text = textwrap.dedent(GOOD).replace("start: [0.0, 0.0]", "start: park").replace(
        "goal: [0.5, 0.5]", "goal: [90, -45]") + "joint_units: deg\nconfigurations:\n  park: [10, 20]\n"
    s = hb.load_scenario(_write(tmp_path, text))
    assert s.goal == pytest.approx(np.radians([90, -45]))
    assert s.start == pytest.approx(np.radians([10, 20]))
    assert s.configuration("park") == pytest.approx(s.start)


def test_the_scenario_format_lists_every_shipped_scenario_and_every_field():
    readme = (Path(__file__).resolve().parents[1] / "scenarios" / "README.md").read_text()
    for path in scenarios_dir().glob("*.yaml"):
        assert f"| `{path.name}` |" in readme, path.name
    for field in ("padding_m", "speed_scale", "resolution", "attached", "locked_joints", "base_pose"):
        assert f"| `{field}` | " in readme, field
