"""Bad input, class by class: every case gets a named error (its exact type, a message that names the
offending field or value), and none segfaults, hangs, eats the machine or prints a traceback.

Cases that once crashed or hung the process (huge numbers, input-controlled resources) run together
in one child interpreter with faulthandler on and a timeout: a crash or hang there fails the cases
that did not report, by name. The rest run in this process.
"""

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import yaml

import harvestbench as hb
from _limits import subprocess_timeout_s
from harvestbench.benchmark import BenchSpecError, load_spec
from harvestbench.cli import main

SCENARIO = """\
name: tiny
robot: planar_2r
start: [0.0, -1.0]
goal: [1.0, 1.0]
padding_m: 0.005
resolution: {angle_rad: 0.02, distance_m: 0.01}
obstacles:
  - {name: post, kind: post, shape: box, size: [0.04, 0.04, 1.0], xyz: [0.6, 0.6, 0.0]}
"""


def scenario(replace: dict[str, str] | None = None, extra: str = "") -> str:
    """The tiny scenario with some of its lines replaced (key: the line's start) and lines added."""
    lines = SCENARIO.splitlines()
    for key, line in (replace or {}).items():
        lines = [line if ln.startswith(key) else ln for ln in lines]
    return "\n".join(lines) + "\n" + extra


def obstacle(**fields) -> dict[str, str]:
    base = {"name": "post", "kind": "post", "shape": "box", "size": "[0.04, 0.04, 1.0]", "xyz": "[0.6, 0.6, 0.0]"}
    base.update(fields)
    return {"  - {name": "  - {" + ", ".join(f"{k}: {v}" for k, v in base.items()) + "}"}


def alias_bomb(levels: int = 9) -> str:
    """A YAML 'billion laughs': each anchor is a list of nine aliases of the previous one."""
    lines = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for k in range(1, levels):
        lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 9) + "]")
    return "\n".join(lines)


# ----------------------------------------------------------------------------- scenario files
SCENARIO_CASES = {
    # huge finite numbers (these segfaulted in the geometry library)
    "box size 1e300": ("huge", scenario(obstacle(size="[1.0e+300, 1.0e+300, 1.0e+300]")), r"obstacles\[0\]\.size\[0\]'.*at most"),
    "padding 1e300": ("huge", scenario({"padding_m": "padding_m: 1.0e+300"}), r"'padding_m'.*at most"),
    "obstacle at x 1e300": ("huge", scenario(obstacle(xyz="[1.0e+300, 0.55, 0]")), r"obstacles\[0\]\.xyz\[0\]'.*at most"),
    "sphere radius 1e300": ("huge", scenario(obstacle(shape="sphere", radius="1.0e+300", size=None)), r"obstacles\[0\]\.(radius|size)"),
    "cylinder length 1e300": ("huge", scenario(extra="  - {name: c, kind: stem, shape: cylinder, radius: 0.01, length: 1.0e+300}\n"),
                              r"obstacles\[1\]\.length'.*at most"),
    "rpy 1e300": ("huge", scenario(obstacle(rpy="[1.0e+300, 0, 0]")), r"obstacles\[0\]\.rpy\[0\]'.*at most"),
    "base pose 1e300": ("huge", scenario(extra="base_pose: {xyz: [1.0e+300, 0, 0]}\n"), r"base_pose\.xyz\[0\]'.*at most"),
    "attached size 1e300": ("huge", scenario(extra="attached: {name: f, shape: box, size: [1.0e+300, 1, 1]}\n"),
                            r"attached\.size\[0\]'.*at most"),
    # integers too large for a float
    "integer size 1e29": ("big_int", scenario(obstacle(size="[100000000000000000000000000000, 1, 1]")),
                          r"obstacles\[0\]\.size\[0\]'.*at most"),
    "integer beyond float": ("big_int", scenario(obstacle(xyz="[1" + "0" * 400 + ", 0, 0]")), r"obstacles\[0\]\.xyz\[0\]'"),
    "integer start": ("big_int", scenario({"start": "start: [1" + "0" * 400 + ", 0]"}), r"'start\[0\]'"),
    "integer of 5000 digits": ("big_int", scenario({"start": "start: [1" + "0" * 5000 + ", 0]"}), r"cannot be read"),
    # decoding and structure
    "binary garbage": ("decoding", b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe" * 50, r"not UTF-8"),
    "latin-1 byte": ("decoding", scenario().encode().replace(b"name: tiny", b"name: caf\xe9"), r"not UTF-8.*byte 9, line 1: 0xe9"),
    "nested 5000 deep": ("decoding", scenario(extra="description: " + "[" * 5000 + "]" * 5000 + "\n"), r"nested more than"),
    "alias bomb under name": ("decoding", alias_bomb() + "\n" + scenario({"name": "name: *a8"}), r"aliases"),
    "alias bomb under assumptions": ("decoding", alias_bomb() + "\n" + scenario(extra="assumptions: {x: *a8}\n"), r"aliases"),
    "file of 11 MB": ("decoding", scenario() + "#" + "x" * (11 * 2 ** 20) + "\n", r"larger than"),
    "empty file": ("decoding", "", r"expected a mapping"),
    "a list at the top": ("decoding", "- 1\n- 2\n", r"expected a mapping"),
    "not YAML": ("decoding", "name: [unclosed\n", r"not valid YAML"),
    "a 1 MB name": ("decoding", scenario({"name": "name: " + "n" * 2 ** 20}), r"'name'.*at most 200 characters"),
    "10001 obstacles": ("resources", scenario(extra="".join(
        f"  - {{name: p{i}, kind: post, shape: sphere, radius: 0.01}}\n" for i in range(10000))),
        r"'obstacles'.*at most 10,000 entries"),
    # resources the input controls
    "resolution 1e-9 rad": ("resources", scenario({"resolution": "resolution: {angle_rad: 1.0e-9, distance_m: 0.01}"}),
                            r"resolution\.angle_rad'.*at least"),
    "resolution 1e-9 m": ("resources", scenario({"resolution": "resolution: {angle_rad: 0.02, distance_m: 1.0e-9}"}),
                          r"resolution\.distance_m'.*at least"),
    # silently wrong results
    "resolution 10 rad": ("silent", scenario({"resolution": "resolution: {angle_rad: 10, distance_m: 0.01}"}),
                          r"resolution\.angle_rad'.*at most"),
    "resolution 5 m": ("silent", scenario({"resolution": "resolution: {angle_rad: 0.02, distance_m: 5}"}),
                       r"resolution\.distance_m'.*at most"),
    "zero box": ("silent", scenario(obstacle(size="[0, 0.04, 1.0]")), r"obstacles\[0\]\.size\[0\]'.*at least"),
    "negative radius": ("silent", scenario(obstacle(shape="sphere", radius="-0.1", size=None)), r"obstacles\[0\]\.radius'"),
    "start NaN": ("silent", scenario({"start": "start: [.nan, 0]"}), r"'start\[0\]'.*finite"),
    "rpy as text": ("silent", scenario(obstacle(rpy="[a, 0, 0]")), r"obstacles\[0\]\.rpy\[0\]'.*number"),
    "speed scale 2": ("silent", scenario(extra="speed_scale: 2\n"), r"'speed_scale'"),
    "negative padding": ("silent", scenario({"padding_m": "padding_m: -1"}), r"'padding_m'"),
}


def _drop_none(text: str) -> str:
    return text.replace(", size: None", "")


@pytest.mark.parametrize("case", [k for k, v in SCENARIO_CASES.items() if v[0] not in ("huge", "resources")])
def test_bad_scenario_files_are_named_errors(tmp_path, case):
    _, content, message = SCENARIO_CASES[case]
    path = tmp_path / "bad.yaml"
    path.write_bytes(content if isinstance(content, bytes) else _drop_none(content).encode())
    with pytest.raises(hb.ScenarioError, match=message) as err:
        hb.load_scenario(path)
    assert str(path) in str(err.value) and len(str(err.value)) < 600


# ----------------------------------------------------------------------------- specs
SPEC = {"scenarios": ["paper_2dof"], "planners": ["astar"]}
SPEC_CASES = {
    "runs 1e9": ("resources", {"runs": 1000000000}, r"'runs'.*at most"),
    "runs x planners over the trial cap": ("resources", {"runs": 10000, "planners": [
        {"planner": "astar", "label": f"a{i}"} for i in range(11)]}, r"trials.*at most"),
    "workers 1e6": ("resources", {"workers": 1000000}, r"'workers'.*at most"),
    "time limit 1e9 s": ("resources", {"time_limit_s": 1e9}, r"'time_limit_s'.*at most"),
    "row family of 1e6 m": ("resources", {"scenarios": [], "families": [{"type": "greenhouse_row", "length_m": 1e6}]},
                            r"families\[0\]\.length_m'.*at most"),
    "runs 2.5": ("silent", {"runs": 2.5}, r"'runs'.*integer"),
    "workers 0.5": ("silent", {"workers": 0.5}, r"'workers'.*integer"),
    "seed 1.7": ("silent", {"seed": 1.7}, r"'seed'.*integer"),
    "seed 1e30": ("big_int", {"seed": 10 ** 30}, r"'seed'.*at most"),
    "negative simplify": ("silent", {"simplify_s": -1}, r"'simplify_s'.*at least 0"),
    "NaN time limit": ("silent", {"time_limit_s": float("nan")}, r"'time_limit_s'.*finite"),
    "family seed 2.5": ("silent", {"scenarios": [], "families": [{"type": "greenhouse_row", "seed": 2.5}]},
                        r"families\[0\]\.seed'.*integer"),
    "memory limit 1 MB": ("silent", {"memory_limit_mb": 1}, r"'memory_limit_mb'.*at least"),
    "runs as text": ("silent", {"runs": "three"}, r"'runs'.*integer"),
    # round 3: nothing runs or counts twice
    "a scenario listed twice": ("twice", {"scenarios": ["paper_2dof", "paper_6dof", "paper_2dof"]},
                                r"'scenarios\[2\]': 'paper_2dof' .* is already in 'scenarios\[0\]'"),
    "a family listed twice": ("twice", {"scenarios": [], "families": [{"type": "greenhouse_row", "seed": 3},
                                                                      {"type": "greenhouse_row", "seed": 3}]},
                              r"'families\[1\]': 'row3-.*' .* is already in 'families\[0\]'"),
}


@pytest.mark.parametrize("case", list(SPEC_CASES))
def test_bad_specs_are_named_errors_before_anything_runs(tmp_path, case):
    _, change, message = SPEC_CASES[case]
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump({**SPEC, **change}))
    with pytest.raises(BenchSpecError, match=message):
        load_spec(path)


def test_two_scenarios_of_one_name_are_refused_and_trial_ids_are_unique(tmp_path):
    """Two files of one name in two folders would share trial ids (the report and --resume would keep
    one): refused before any trial. A '|' in a label cannot make two trials' ids collide."""
    from harvestbench.benchmark import TrialSpec

    from harvestbench._resources import scenarios_dir

    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "same.yaml").write_text((scenarios_dir() / "paper_2dof.yaml").read_text())
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump({"scenarios": ["a/same.yaml", "b/same.yaml"], "planners": ["astar"]}))
    with pytest.raises(BenchSpecError, match=r"share the scenario name 'same'"):
        load_spec(path)
    one = TrialSpec(scenario="x.yaml", planner="astar", seed=0, time_limit_s=1, label="a|b")
    two = TrialSpec(scenario="x|a.yaml", planner="astar", seed=0, time_limit_s=1, label="b")
    assert one.trial_id != two.trial_id  # 'x|a|b|0' twice without the escape


def test_an_alias_bomb_inside_a_field_names_the_field(tmp_path):
    levels = ["&l0 [0.1, 0.1, 0.1]"] + [f"&l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 8)]
    path = tmp_path / "s.yaml"
    path.write_text(scenario(obstacle(xyz="[" + ", ".join(levels) + "]")))
    with pytest.raises(hb.ScenarioError, match=r"s.yaml: field 'obstacles\[0\]\.xyz\[\d\]' \(line \d+\): the file "
                                                r"expands to more than"):
        hb.load_scenario(path)


def test_an_output_file_in_a_folder_that_cannot_be_written_is_named(capsys):
    code, _, err = _cli(["show", "paper_2dof", "--out", "/proc/x.png"], capsys)
    assert code == 2 and "--out /proc/x.png: cannot be written (its folder /proc:" in err, err


def test_an_alias_bomb_in_a_spec_is_refused(tmp_path):
    path = tmp_path / "spec.yaml"
    path.write_text(alias_bomb() + "\nscenarios: *a8\nplanners: [astar]\n")
    with pytest.raises(BenchSpecError, match="aliases"):
        load_spec(path)


# ----------------------------------------------------------------------------- robot folders
JOINT = """<joint name="j" type="{type}"><parent link="base"/><child link="link1"/><axis xyz="0 0 1"/>
  <limit lower="{lower}" upper="1" velocity="2" effort="1"/>{extra}</joint>"""


def urdf(geometry="<box size='0.1 0.1 0.1'/>", joint_type="revolute", lower="-1", extra="", joints=None) -> str:
    joint = JOINT.format(type=joint_type, lower=lower, extra=extra) if joints is None else joints
    return textwrap.dedent(f"""\
        <robot name="arm">
          <link name="base"/>
          <link name="link1"><collision><geometry>{geometry}</geometry></collision></link>
          {joint}
        </robot>""")


TWO_JOINTS = urdf(joints=JOINT.format(type="revolute", lower="-1", extra="") + """
  <link name="link2"/><joint name="k" type="revolute"><parent link="link1"/><child link="link2"/>
  <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="1"/></joint>""")
_head, _tail = TWO_JOINTS.rsplit("</joint>", 1)  # joint k's end
MIMIC = _head + '<mimic joint="nowhere" multiplier="2"/></joint>' + _tail
ROBOT_CASES = {
    "zero box": ("tracebacks", urdf("<box size='0 0.1 0.1'/>"), r"collision geometry .*link1.*size"),
    "negative sphere": ("tracebacks", urdf("<sphere radius='-0.1'/>"), r"collision geometry .*link1.*radius"),
    "no joint": ("tracebacks", urdf(joints=""), r"no movable joint"),
    "floating joint": ("misleading", urdf(joint_type="floating"), r"joint 'j' is floating.*not supported"),
    "planar joint": ("misleading", urdf(joint_type="planar"), r"joint 'j' is planar.*not supported"),
    "mimic of no joint": ("silent", MIMIC, r"joint 'k' mimics joint 'nowhere', which is not a joint of the URDF"),
    "binary URDF": ("decoding", "\x00\x01\x02garbage", r"not valid URDF"),
    "huge box": ("huge", urdf("<box size='1e300 1 1'/>"), r"collision geometry .*link1.*at most"),
    "huge joint limit": ("huge", urdf(lower="-1e300"), r"joint 'j'.*limits"),
}


@pytest.mark.parametrize("case", [k for k, v in ROBOT_CASES.items() if v[0] != "huge"])
def test_bad_robot_files_are_named_errors(tmp_path, case):
    _, text, message = ROBOT_CASES[case]
    (tmp_path / "arm.urdf").write_text(text)
    with pytest.raises(hb.RobotModelError, match=message):
        hb.load_robot(tmp_path / "arm.urdf")


def test_a_robot_config_with_an_alias_bomb_is_refused(tmp_path):
    (tmp_path / "arm.urdf").write_text(urdf())
    (tmp_path / "config.yaml").write_text(alias_bomb() + "\nurdf: arm.urdf\nassumptions: {x: *a8}\n")
    with pytest.raises(hb.RobotModelError, match="aliases"):
        hb.load_robot(tmp_path)


# ----------------------------------------------------------------------------- the Python API
def _run_with_workers(workers):
    from harvestbench.benchmark import run_benchmark, spec_from_mapping

    return run_benchmark(spec_from_mapping(SPEC), "never-written", workers=workers)


@pytest.fixture(scope="module")
def planar_context():
    return hb.load_scenario("paper_2dof").context()


@pytest.mark.parametrize("call, message", [
    (lambda c: c.planning.is_valid_batch(np.zeros((2, 3))), r"configurations of shape \(N, 2\).*\(2, 3\)"),
    (lambda c: c.planning.is_path_valid(np.zeros((3, 3))), r"shape \(N, 2\).*\(3, 3\)"),
    (lambda c: c.planning.clearance([np.nan, 0.0]), r"finite"),
    (lambda c: c.planning.is_valid([0.0, 0.0, 0.0]), r"2 finite joint values.*\(3,\)"),
    (lambda c: c.planning.is_valid([np.nan, 0.0]), r"finite"),
    (lambda c: c.planning.is_motion_valid([0.0, 0.0], [np.nan, 0.0]), r"finite"),
    (lambda c: c.planning.explain([0.0]), r"2 finite joint values"),
    (lambda c: hb.CollisionChecker(c.robot, c.scene, padding_m=1e300), r"padding_m.*at most"),
    (lambda c: hb.MotionResolution(angle_rad=1e-9), r"angle_rad.*at least"),
    (lambda c: hb.MotionResolution(angle_rad=10.0), r"angle_rad.*at most"),
    (lambda c: hb.Box((1e300, 1.0, 1.0)), r"Box.*at most"),
    (lambda c: hb.Obstacle("far", "post", hb.Sphere(0.1), hb.pose([1e300, 0, 0])), r"pose: xyz: expected at least -1000 m and at most 1000 m"),
    (lambda c: hb.Obstacle("far", "post", hb.Sphere(0.1), np.diag([1.0, 1, 1, 1]) + np.eye(4, k=3) * 1e300),
     r"far.*position.*at most"),
    # the library takes the limits of a scenario file (issue 27)
    (lambda c: hb.Cylinder(0.1, 5000.0), r"Cylinder.*expected at least 0.0001 m and at most 1000 m"),
    (lambda c: hb.pose([0, 0, 0], [90.0, 0, 0]), r"pose: rpy: expected at least -12.5664 rad and at most 12.5664 rad"),
    (lambda c: hb.simplify_path(c, np.zeros((3, 5))), r"shape \(N, 2\)"),
    (lambda c: hb.make_planner("astar", c).plan([0.0, 0.0], [1.0, 1.0], time_limit_s=float("nan")), r"time_limit_s"),
    # numbers only: a numeric string, a boolean or a complex number is not a joint value (round 3)
    (lambda c: c.planning.is_valid(["0.1", "0.2"]), r"real numbers, got str '0.1'"),
    (lambda c: c.planning.is_valid([True, 0.0]), r"real numbers, got bool True"),
    (lambda c: c.planning.is_valid([0.5j, 0.0]), r"real numbers, got complex"),
    (lambda c: c.planning.is_valid(np.array(["0", "0"])), r"real numbers, got an array of <U1"),
    (lambda c: c.planning.is_valid_batch([[0.0, 0.0], [False, 0.0]]), r"real numbers, got bool False"),
    (lambda c: hb.make_planner("astar", c).plan(["0", "0"], [1.0, 1.0]), r"start must be real numbers"),
    (lambda c: hb.time_parametrize(c, [[0.0, 0.0], ["1", 1.0]]), r"path must be real numbers"),
    (lambda c: c.robot.tcp_pose([0.0, True]), r"configuration must be real numbers"),
    (lambda c: _run_with_workers(0), r"workers must be an integer from 1"),
    (lambda c: _run_with_workers(True), r"workers must be an integer from 1"),
])
def test_bad_arguments_to_the_api_are_value_errors_that_say_what(planar_context, call, message, tmp_path,
                                                                monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError, match=message) as err:
        call(planar_context)
    assert isinstance(err.value, hb.HarvestBenchError)  # the command line reports them as errors
    assert not (tmp_path / "never-written").exists()  # refused before anything is written


def test_a_motion_to_far_outside_the_limits_is_invalid_without_stepping(planar_context):
    checker = planar_context.planning.variant()
    assert checker.is_motion_valid(np.zeros(2), np.array([1e6, 0.0])) is False
    assert checker.states_checked <= 1  # the limits were looked at first, not 1e8 steps


# ----------------------------------------------------------------------------- the command line
def _cli(argv, capsys):
    code = main(argv)
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return code, out, err


@pytest.mark.parametrize("argv, message", [
    (["harvest-row", "--seeds", "0,1,0"], r"seed 0 is listed twice"),
    (["harvest-row", "--seeds", "0-3,2"], r"seed 2 is listed twice"),
    (["harvest-row", "--camera-noise", "-1"], r"--camera-noise.*lengths in \[0, 0.2\] m"),
    (["harvest-row", "--camera-padding", "0,0"], r"--camera-padding.*listed twice"),
    (["harvest-row", "--leaves", "2.5"], r"--leaves"),
    (["plan", "paper_2dof", "--time-limit", "0"], r"--time-limit.*positive"),
    (["plan", "paper_2dof", "--time-limit", "-1"], r"--time-limit.*positive"),
    (["plan", "paper_2dof", "--time-limit", "nan"], r"--time-limit.*positive"),
    (["cycle", "--time-limit", "0"], r"--time-limit.*positive"),
    (["harvest-row", "--time-limit", "nan"], r"--time-limit.*positive"),
    (["harvest-row", "--length", "0"], r"--length.*positive"),
    (["harvest-row", "--length", "1e6"], r"--length.*at most"),
    (["check-speed", "paper_2dof", "--samples", "0"], r"--samples.*positive"),
    (["bench", "--simplify", "-1"], r"--simplify.*at least 0"),
    (["bench", "--runs", "2.5"], r"--runs.*integer"),
    (["paper", "fig7", "--resolution-deg", "0"], r"--resolution-deg.*positive"),
    (["bench", "--memory-limit", "10"], r"--memory-limit.*at least 1024"),
])
def test_bad_flags_are_errors_not_tracebacks(argv, message, capsys):
    with pytest.raises(SystemExit) as stop:  # argparse rejects a bad value itself
        _cli(argv, capsys)
    err = capsys.readouterr().err
    assert stop.value.code == 2, err
    assert __import__("re").search(message, err), err


@pytest.mark.parametrize("argv, message", [
    (["bench", "--planner", "rrt_connect", "--option", "range=abc"], r"range: expected a number, got 'abc'"),
    (["plan", "paper_2dof", "--planner", "rrt_connect", "--option", "range=-1"], r"range: expected a positive number"),
    (["plan", "paper_2dof", "--planner", "bit_star", "--option", "stop_at_first_solution=maybe"],
     r"stop_at_first_solution: expected true or false, got 'maybe'"),
    (["plan", "paper_2dof", "--planner", "astar", "--option", "resolution_deg=[unclosed"],
     r"resolution_deg: expected a number"),
    (["bench", "--planner", "astar", "--option", "novel=1"], r"novel fit none of the selected planners"),
])
def test_bad_planner_options_are_errors_that_name_them(argv, message, capsys, tmp_path):
    code, _, err = _cli(argv + (["--out", str(tmp_path / "run")] if argv[0] == "bench" else []), capsys)
    assert code == 2 and __import__("re").search(message, err), err


@pytest.mark.parametrize("argv, message", [
    (["harvest-row", "--camera", "--waterfall"], r"--camera takes --seeds"),
    (["harvest-row", "--leaves", "2", "--waterfall"], r"--leaves runs with one row, or with --camera"),
    (["harvest-row", "--camera", "--view"], r"--view does not show a row planned on the camera"),
    (["harvest-row", "--look-after-cut", "--camera-noise", "0.01"], r"--camera-noise, --look-after-cut: with --camera only"),
    (["harvest-row", "--leaves", "2", "--seeds", "0-1"], r"--leaves runs with one row, or with --camera"),
])
def test_flags_that_do_not_go_together_are_errors_that_say_why(argv, message, capsys):
    code, _, err = _cli(argv, capsys)
    assert code == 2 and __import__("re").search(message, err), err


def test_a_resume_without_its_run_folder_says_so_and_makes_no_folder(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = _cli(["bench", "--resume"], capsys)
    assert code == 2 and "--resume continues a run: give its folder with --out RUN_DIR" in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command", ["bench", "harvest-row", "show", "paper"])
def test_an_output_path_that_cannot_be_written_is_an_error(tmp_path, capsys, command):
    existing = tmp_path / "a_file"
    existing.write_text("x")
    for out in (existing, "/proc/harvestbench-no-such-dir/out"):
        args = {"bench": ["bench", "--scenario", "paper_2dof", "--planner", "astar", "--runs", "1"],
                "harvest-row": ["harvest-row", "--length", "0.8"], "show": ["show", "paper_2dof"],
                "paper": ["paper", "fig7"]}[command]
        target = str(out) if command != "show" else f"{out}/x.png"
        code, _, err = _cli(args + ["--out", target], capsys)
        assert code == 2 and "--out" in err and ("cannot" in err or "not a folder" in err), err


# ----------------------------------------------------------------------------- crash- and hang-prone cases
_ISOLATED = r'''
import json, sys, faulthandler, time
faulthandler.enable()
import numpy as np
import harvestbench as hb
from harvestbench.benchmark import load_spec
cases = json.loads(sys.stdin.read())
for case in cases:
    print(json.dumps({"start": case["id"]}), flush=True)
    t0 = time.perf_counter()
    try:
        if case["kind"] == "scenario":
            s = hb.load_scenario(case["path"])
            s.checker().is_valid(s.start)          # where the geometry library used to crash
            outcome = ("accepted", "")
        elif case["kind"] == "robot":
            r = hb.load_robot(case["path"])
            hb.CollisionChecker(r, hb.Scene()).is_valid(r.home)
            outcome = ("accepted", "")
        else:
            spec = load_spec(case["path"])
            outcome = ("accepted", str(len(spec.trials())))
    except Exception as exc:
        outcome = (type(exc).__name__, str(exc)[:400])
    print(json.dumps({"id": case["id"], "error": outcome[0], "message": outcome[1],
                      "seconds": time.perf_counter() - t0}), flush=True)
'''


@pytest.fixture(scope="module")
def isolated(tmp_path_factory):
    """Run every crash- or hang-prone case in one child interpreter; {case id: its report}."""
    folder = tmp_path_factory.mktemp("isolated")
    cases = []
    for table, kind in ((SCENARIO_CASES, "scenario"), (ROBOT_CASES, "robot"), (SPEC_CASES, "spec")):
        for name, (cls, content, _) in table.items():
            if cls not in ("huge", "resources", "big_int"):
                continue
            path = folder / f"{kind}-{len(cases)}.{'urdf' if kind == 'robot' else 'yaml'}"
            if kind == "spec":
                content = yaml.safe_dump({**SPEC, **content})
            path.write_bytes(content if isinstance(content, bytes) else _drop_none(content).encode())
            cases.append({"id": f"{kind}: {name}", "kind": kind, "path": str(path)})
    try:
        done = subprocess.run([sys.executable, "-X", "faulthandler", "-c", _ISOLATED], input=json.dumps(cases),
                              capture_output=True, text=True, timeout=subprocess_timeout_s())
        stdout, stderr = done.stdout, done.stderr
    except subprocess.TimeoutExpired as exc:
        stdout, stderr = (exc.stdout or b"").decode(), "timed out (a hang)"
    reports = {}
    for line in stdout.splitlines():
        if line.startswith("{"):
            item = json.loads(line)
            if "id" in item:
                reports[item["id"]] = item
    return reports, stderr


ISOLATED_IDS = ([f"scenario: {k}" for k, v in SCENARIO_CASES.items() if v[0] in ("huge", "resources", "big_int")]
                + [f"robot: {k}" for k, v in ROBOT_CASES.items() if v[0] == "huge"]
                + [f"spec: {k}" for k, v in SPEC_CASES.items() if v[0] in ("huge", "resources", "big_int")])


@pytest.mark.slow
@pytest.mark.parametrize("case", ISOLATED_IDS)
def test_crash_and_hang_prone_inputs_are_named_errors(isolated, case):
    reports, stderr = isolated
    assert case in reports, f"the child crashed or hung before reporting this case: {stderr[-800:]}"
    report = reports[case]
    kind, name = case.split(": ", 1)
    table = {"scenario": SCENARIO_CASES, "robot": ROBOT_CASES, "spec": SPEC_CASES}[kind]
    expected = {"scenario": "ScenarioError", "robot": "RobotModelError", "spec": "BenchSpecError"}[kind]
    assert report["error"] == expected, report
    assert __import__("re").search(table[name][2], report["message"]), report


# ----------------------------------------------------------------------------- more that a user may try
class _ReturnsGarbage(hb.BasePlanner):
    name = "garbage"

    class Options:
        pass

    def _solve(self, start, goal, deadline, seed):
        return hb.SolveOutcome(hb.PlanStatus.SOLVED, [[0.0, 1.0, 2.0], [np.nan, 0.0, 1.0]], 1, "")


class _ReturnsNothing(_ReturnsGarbage):
    def _solve(self, start, goal, deadline, seed):
        return "a path"


def test_a_planner_that_returns_garbage_gets_a_status_not_a_crash(planar_context):
    start, goal = np.zeros(2), np.array([0.5, 0.5])
    garbage = _ReturnsGarbage(planar_context).plan(start, goal)
    assert garbage.status is hb.PlanStatus.INVALID_PATH and "(N, 2)" in garbage.message
    nothing = _ReturnsNothing(planar_context).plan(start, goal)
    assert nothing.status is hb.PlanStatus.ERROR and "not a SolveOutcome" in nothing.message


@pytest.mark.parametrize("name", ["../escape", "a/b", ".hidden", "x y"])
def test_a_spec_name_cannot_leave_the_runs_folder(tmp_path, name):
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump({**SPEC, "name": name}))
    with pytest.raises(BenchSpecError, match=r"'name'.*letters, digits"):
        load_spec(path)


def test_a_plugin_that_exits_is_an_import_error(tmp_path):
    (tmp_path / "exits.py").write_text("import sys\nsys.exit(3)\n")
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump({**SPEC, "imports": ["exits.py"]}))
    with pytest.raises(BenchSpecError, match=r"imports\[0\].*cannot import 'exits.py'.*SystemExit"):
        load_spec(path)


def test_a_report_of_hand_edited_rows_names_and_excludes_them(tmp_path):
    from harvestbench.benchmark import RunStore, build_report, spec_from_mapping
    from harvestbench.benchmark._trial import base_row

    spec = spec_from_mapping(dict(SPEC, runs=2))
    store = RunStore(tmp_path / "run")
    store.start(spec, resume=False)
    for k, trial in enumerate(spec.trials()):
        row = base_row(trial)
        row.update(status="solved", success=True if k else "yes", planning_time_s="fast" if k else 0.1)
        store.append(row)
    report = build_report(tmp_path / "run")
    assert "wrong type" in report.warning  # success "yes" is not a row harvestbench wrote: named, left out
    assert "a planning time that is not a number ('fast')" in report.warning  # nor a planning time "fast"
    assert report.trials.empty and report.summary.empty


INCONSISTENT_ROWS = {
    "timeout counted as success": (dict(status="timeout", success=True), "success true with status 'timeout'"),
    "unknown status": (dict(status="kinda", success=False), "an unknown status 'kinda'"),
    "NaN planning time of a solved trial": (dict(planning_time_s=float("nan")), "a solved trial without a planning time"),
    "negative planning time": (dict(planning_time_s=-0.5), "a planning time of -0.5 s"),
    "infinite planning time": (dict(planning_time_s=float("inf")), "a planning time of inf s"),
    "a scenario the spec does not have": (dict(scenario="paper_6dof", trial_id="paper_6dof|astar|1"),
                                          "which the run's spec does not have"),
    "an id that is not its trial": (dict(trial_id="paper_2dof|astar|7"), "that is not its scenario, planner label and seed"),
    "a seed the spec does not have": (dict(seed=5, trial_id="paper_2dof|astar|5"), "which the run's spec does not have"),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(INCONSISTENT_ROWS))
def test_the_report_names_excludes_and_counts_an_inconsistent_row(tmp_path, case):
    from harvestbench.benchmark import RunStore, build_report, spec_from_mapping
    from harvestbench.benchmark._trial import base_row

    edit, reason = INCONSISTENT_ROWS[case]
    spec = spec_from_mapping(dict(SPEC, runs=2))
    store = RunStore(tmp_path / "run")
    store.start(spec, resume=False)
    good, bad = (base_row(t) for t in spec.trials())
    good.update(status="solved", success=True, planning_time_s=0.01)
    bad.update(status="solved", success=True, planning_time_s=0.02)
    bad.update(edit)
    store.append(good)
    store.append(bad)
    report = build_report(tmp_path / "run", figures=False, arena=False)
    assert "1 line(s)" in report.warning and "line 2 (" in report.warning and reason in report.warning, report.warning
    assert len(report.trials) == 1 and report.summary["runs"].iloc[0] == 1
    assert report.markdown.startswith("**WARNING: 1 line(s)")  # the table says so


# ----------------------------------------------------------------------------- a second round (fresh cases)
ROBOT_CASES_2 = {
    "box with two sizes": (urdf("<box size='0.5 0.05'/>"), r"<box size>: expected 3 finite numbers"),
    "sphere without radius": (urdf("<sphere/>"), r"<sphere radius>: expected 1 finite numbers"),
    "cylinder without length": (urdf("<cylinder radius='0.05'/>"), r"<cylinder length>: expected 1"),
    "NaN collision origin": (urdf("<box size='0.1 0.1 0.1'/>").replace("<collision>", "<collision><origin xyz='nan 0 0'/>"),
                             r"<origin xyz>: expected 3 finite numbers"),
    "zero axis": (urdf().replace('<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>'), r"<axis xyz> must be a unit vector"),
    "huge axis": (urdf().replace('<axis xyz="0 0 1"/>', '<axis xyz="0 0 1e300"/>'), r"<axis xyz> must be a unit vector"),
    "joint inside a transmission": (urdf().replace("</robot>", "<transmission name='t'><joint name='x'/></transmission></robot>"),
                                    None),
    "600 boxes": (urdf("".join("<box size='0.1 0.1 0.1'/>" for _ in range(1))).replace(
        "<link name=\"link1\">", "<link name=\"link1\">" + "<collision><geometry><box size='0.1 0.1 0.1'/></geometry></collision>" * 600),
        r"601 collision shapes; at most 256"),
    "tiny acceleration": (urdf().replace('velocity="2"', 'velocity="1e-300"'), r"velocity limit in \[0.001"),
}


@pytest.mark.parametrize("case", list(ROBOT_CASES_2))
def test_robot_files_that_would_load_wrong_are_refused(tmp_path, case):
    text, message = ROBOT_CASES_2[case]
    (tmp_path / "arm.urdf").write_text(text)
    if message is None:  # fine: a <transmission>'s joint is not a joint of the robot
        assert hb.load_robot(tmp_path / "arm.urdf").dof == 1
        return
    with pytest.raises(hb.RobotModelError, match=message):
        hb.load_robot(tmp_path / "arm.urdf")


def test_a_locked_joint_outside_its_limits_is_refused(tmp_path):
    (tmp_path / "arm.urdf").write_text(TWO_JOINTS)
    (tmp_path / "config.yaml").write_text("urdf: arm.urdf\nlocked_joints: {k: 100.0}\n")
    with pytest.raises(hb.RobotModelError, match=r"locked_joints.k.*outside the joint's limits"):
        hb.load_robot(tmp_path)


def test_a_relative_robot_folder_is_found_from_the_scenario_and_from_here(tmp_path, monkeypatch):
    folder = tmp_path / "myrobot"
    folder.mkdir()
    (folder / "arm.urdf").write_text(urdf())
    (tmp_path / "s.yaml").write_text("robot: myrobot\nstart: [0]\ngoal: [0.5]\n")
    monkeypatch.chdir(tmp_path)
    assert hb.load_scenario("s.yaml").robot.dof == 1
    assert hb.load_robot("./myrobot").dof == 1


@pytest.mark.parametrize("extra, message", [
    ("configurations: {start: [1, 1]}\n", r"configurations.start.*not start, goal or home"),
    ("configurations: {null: [1, 1]}\n", r"configurations.None"),
    ("speed_scale: 1.0e-4\n", r"'speed_scale'.*at least 0.01"),
])
def test_more_scenario_fields_that_would_mislead(tmp_path, extra, message):
    path = tmp_path / "s.yaml"
    path.write_text(scenario(extra=extra))
    with pytest.raises(hb.ScenarioError, match=message):
        hb.load_scenario(path)


def test_numbers_without_a_dot_are_numbers(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(scenario({"padding_m": "padding_m: 5e-3"}))
    assert hb.load_scenario(path).padding_m == 0.005


@pytest.mark.parametrize("argv, message", [
    (["bench", "--scenario", ","], r"--scenario: expected one or more names"),
    (["cycle", "--approach", "paper_2dof", "--retreat", "harvest_retreat"], r"move different robots"),
    (["show", "paper_2dof", "--out", "x.xyz"], r"--out x.xyz: expected a file name ending in .png"),
    (["plan", "a" * 300], r"scenario file does not exist"),
    (["report", "/tmp/" + "b" * 300], r"not a benchmark run"),
    (["bench", "/dev/zero"], r"not a file"),
    (["bench", "--scheduler", "not a url", "--scenario", "paper_2dof", "--planner", "astar", "--runs", "1"],
     r"--scheduler 'not a url': cannot reach"),
    (["plan", "paper_2dof", "--planner", "bit_star", "--option", "samples_per_batch=4294967297"], r"at most 1,000,000"),
])
def test_more_command_lines_that_must_be_errors(argv, message, capsys, tmp_path):
    if argv[0] == "bench" and "--out" not in argv:
        argv = argv + ["--out", str(tmp_path / "run")]
    code, _, err = _cli(argv, capsys)
    assert code == 2 and __import__("re").search(message, err), err


def test_more_api_arguments_that_must_be_named_errors(planar_context):
    c = planar_context
    calls = [
        (lambda: hb.Box((0.1, 0.1)), r"3 side lengths"),
        (lambda: hb.Obstacle("x", "post", "sphere"), r"shape must be a Box"),
        (lambda: hb.CollisionChecker(c.robot, c.scene, resolution=(0.1, 0.1)), r"resolution must be a MotionResolution"),
        (lambda: hb.CollisionChecker("planar_2r", c.scene), r"expected a Robot and a Scene"),
        (lambda: hb.Scene(["abc"]), r"expected Obstacle objects"),
        (lambda: c.replace(resolution="x"), r"resolution must be a MotionResolution"),
        (lambda: c.planning.is_path_valid(np.zeros((2, 2)), resolution="fine"), r"resolution must be a MotionResolution"),
        (lambda: hb.make_planner("astar", c).plan([0.0, 0.0], [1.0, 1.0], time_limit_s=True), r"time_limit_s"),
        (lambda: hb.simplify_path(c, np.zeros((3, 2)), time_limit_s=-1), r"time_limit_s"),
    ]
    from harvestbench.harvest import CycleSettings, generate_row, solve_ik
    calls += [
        (lambda: generate_row(0, stem_spacing_m="ab"), r"stem_spacing_m"),
        (lambda: solve_ik(c.robot, c.planning, np.eye(4), rng="x"), r"rng must be"),
        (lambda: CycleSettings(smooth="no"), r"smooth: expected true or false"),
        (lambda: CycleSettings(backend="gpu"), r"backend"),
        (lambda: CycleSettings(planner="nope"), r"unknown planner 'nope'"),
    ]
    for call, message in calls:
        with pytest.raises(hb.HarvestBenchError, match=message):
            call()


def test_a_straight_colliding_path_is_not_called_revalidated_by_simplify_path():
    s = hb.load_scenario("paper_2dof")
    result = hb.simplify_path(s.context(), np.array([s.start, s.goal]))  # the straight line hits a stem
    assert not result.revalidated


def test_rows_with_wrong_types_are_named_by_the_report(tmp_path):
    from harvestbench.benchmark import RunStore, build_report, spec_from_mapping
    from harvestbench.benchmark._trial import base_row

    spec = spec_from_mapping(dict(SPEC, runs=3))
    store = RunStore(tmp_path / "run")
    store.start(spec, resume=False)
    rows = []
    for trial in spec.trials():
        row = base_row(trial)
        row.update(status="solved", success=True, planning_time_s=0.1)
        rows.append(row)
    rows[1]["scenario"] = None
    rows[2]["planning_time_s"] = 10 ** 400  # an integer too large for a float
    for row in rows:
        store.append(row)
    report = build_report(tmp_path / "run", figures=False, arena=False)
    assert "2 line(s)" in report.warning and "wrong type" in report.warning and "out of range" in report.warning
    assert report.summary["runs"].iloc[0] == 1  # the huge time is no row harvestbench wrote: left out, not a crash
