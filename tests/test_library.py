"""harvestbench as a library: a planner from a test file joins the registry and the benchmark, a URDF
from a temporary folder loads and plans, and every documented example runs as written."""

import subprocess
import sys
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

import harvestbench as hb
from _limits import subprocess_timeout_s
from harvestbench.benchmark import run_benchmark, spec_from_mapping, summarize

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "docs" / "examples").glob("*.py"))


@dataclass(frozen=True)
class _LineOptions:
    steps: int = 1


class _StraightLine(hb.BasePlanner):
    """Only the straight joint-space line (fails when it collides)."""

    name = "test_straight_line"
    Options = _LineOptions

    def _solve(self, start, goal, deadline, seed):
        if self.checker.is_motion_valid(start, goal):
            return hb.SolveOutcome(hb.PlanStatus.SOLVED, np.array([start, goal]), 1, "straight")
        return hb.SolveOutcome(hb.PlanStatus.NO_SOLUTION, None, 1, "the straight line collides")


@pytest.fixture
def straight_line():
    hb.register_planner("test_straight_line", _StraightLine)
    yield
    hb.unregister_planner("test_straight_line")


@pytest.mark.slow
def test_a_planner_from_a_test_file_runs_in_the_benchmark(tmp_path, straight_line):
    assert "test_straight_line" in hb.available_planners()
    spec = spec_from_mapping({"scenarios": ["paper_2dof", "paper_6dof"],
                              "planners": ["test_straight_line", "rrt_connect"], "runs": 2, "time_limit_s": 3.0})
    trials = run_benchmark(spec, tmp_path / "run", workers=2)
    table = summarize(trials).set_index(["scenario", "planner_label"])
    assert ("paper_2dof", "test_straight_line") in table.index and ("paper_6dof", "rrt_connect") in table.index
    mine = trials[trials["planner_label"] == "test_straight_line"]
    assert (mine["status"] == "no_solution").all()  # both straight lines collide, by design of the scenarios
    assert mine["states_checked"].gt(0).all() and mine["revalidated"].isna().all()
    with pytest.raises(ValueError, match="already registered"):
        hb.register_planner("test_straight_line", _StraightLine)


@pytest.mark.slow
def test_a_user_planner_runs_in_the_harvest_task(straight_line):
    from harvestbench.harvest import CycleSettings, generate_row, pick_fruit

    row = generate_row(2, 1.6)
    item = next(f for f in row.fruits if f.category == "easy")
    pick = pick_fruit(hb.load_robot("rv_e2_slide"), row, item, CycleSettings(planner="test_straight_line"))
    assert pick.legs and pick.legs[0].plan.planner == "test_straight_line"


URDF = """\
<robot name="tmp_arm">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.05 0.05"/></geometry></collision></link>
  <link name="tip"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1.5" effort="1"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
</robot>
"""


def test_a_urdf_from_a_temporary_folder_loads_and_plans(tmp_path):
    (tmp_path / "tmp_arm.urdf").write_text(URDF)
    robot = hb.load_robot(tmp_path)
    assert robot.dof == 1 and robot.tcp_frame == "tip" and robot.tool_links == ("arm", "tip")
    assert robot.tcp_pose(np.zeros(1))[:3, 3] == pytest.approx([0.5, 0.0, 0.1])
    scene = hb.Scene([hb.Obstacle("post", "post", hb.Box((0.05, 0.05, 1.0)), hb.pose([0.0, 0.4, 0.5]))])
    for backend in ("fcl", "fast"):
        checker = hb.CollisionChecker(robot, scene, backend=backend)
        blocked = hb.make_planner("astar", robot, checker).plan(np.array([0.0]), np.array([2.5]))
        assert blocked.status is hb.PlanStatus.NO_SOLUTION  # the post at 90 degrees blocks the only way
        free = hb.make_planner("rrt_connect", robot, checker).plan(np.array([0.0]), np.array([1.2]), time_limit_s=2.0)
        assert free.success and free.revalidated


TETRAHEDRON_STL = """solid t
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 0.1 0
  vertex 0.1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 0.1 0 0
  vertex 0 0 0.1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 0.1
  vertex 0 0.1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 0.1 0 0
  vertex 0 0.1 0
  vertex 0 0 0.1
 endloop
endfacet
endsolid t
"""


def test_a_mesh_collision_shape_loads_as_a_mesh_on_both_backends(tmp_path):
    (tmp_path / "b.stl").write_text(TETRAHEDRON_STL)
    (tmp_path / "mesh.urdf").write_text(textwrap.dedent(f"""\
        <robot name="m"><link name="a"/><link name="b"><collision><geometry><mesh filename="{tmp_path / 'b.stl'}"/></geometry>
        </collision></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>"""))
    robot = hb.load_robot(tmp_path / "mesh.urdf")
    mesh = robot.geometries[0].shape
    assert isinstance(mesh, hb.Mesh) and mesh.vertices.shape == (4, 3) and mesh.triangles.shape == (4, 3)
    inside = hb.Scene([hb.Obstacle("touch", "other", hb.Sphere(0.02), hb.pose([0.03, 0.03, 0.03]))])
    apart = hb.Scene([hb.Obstacle("far", "other", hb.Sphere(0.02), hb.pose([0.3, 0.3, 0.3]))])
    for backend in ("fcl", "fast"):
        assert not hb.CollisionChecker(robot, inside, backend=backend).is_valid(np.zeros(1))
        assert hb.CollisionChecker(robot, apart, backend=backend).is_valid(np.zeros(1))
    (tmp_path / "missing.urdf").write_text((tmp_path / "mesh.urdf").read_text().replace("b.stl", "nothing.stl"))
    with pytest.raises(hb.RobotModelError, match="mesh filename.*is not a file"):
        hb.load_robot(tmp_path / "missing.urdf")


def test_the_public_api_is_typed_and_explicit():
    assert (Path(hb.__file__).parent / "py.typed").exists()
    for name in hb.__all__:
        assert hasattr(hb, name), name


@pytest.mark.slow
@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_every_documented_example_runs_as_written(example):
    done = subprocess.run([sys.executable, str(example)], capture_output=True, text=True, timeout=subprocess_timeout_s())
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip()


PLUGIN = """\
from dataclasses import dataclass
import numpy as np
import harvestbench as hb


@dataclass(frozen=True)
class Options:
    pass


class Line(hb.BasePlanner):
    name = "plugin_line"
    Options = Options

    def _solve(self, start, goal, deadline, seed):
        ok = self.checker.is_motion_valid(start, goal)
        return hb.SolveOutcome(hb.PlanStatus.SOLVED if ok else hb.PlanStatus.NO_SOLUTION,
                               np.array([start, goal]) if ok else None, 1, "line")


hb.register_planner("plugin_line", Line, replace=True)
"""


def test_a_plugin_file_brings_its_planner_into_harvestbench_bench(tmp_path, capsys):
    from harvestbench.cli import main
    from harvestbench.benchmark import RunStore

    (tmp_path / "plugin.py").write_text(PLUGIN)
    try:
        code = main(["bench", "--import", str(tmp_path / "plugin.py"), "--scenario", "paper_2dof",
                     "--planner", "plugin_line,rrt_connect", "--runs", "1", "--no-trajectory", "--no-report",
                     "--out", str(tmp_path / "run")])
        assert code == 0
        labels = {r["planner_label"] for r in RunStore(tmp_path / "run").rows()}
        assert labels == {"plugin_line", "rrt_connect"}
        spec = tmp_path / "spec.yaml"
        spec.write_text("imports: [plugin.py]\nscenarios: [paper_2dof]\nplanners: [plugin_line]\nruns: 1\n"
                        "trajectory: false\n")
        from harvestbench.benchmark import load_spec

        assert load_spec(spec).imports == (str(tmp_path / "plugin.py"),)
        assert main(["bench", str(tmp_path / "nope.yaml")]) == 2
    finally:
        hb.unregister_planner("plugin_line")


PLUGIN_ONCE = PLUGIN.replace('"plugin_line", Line, replace=True', '"plugin_once", Line')


def test_a_spec_plugin_registers_its_planner_once_however_often_the_spec_is_read(tmp_path, capsys):
    from harvestbench.benchmark import RunStore, load_spec
    from harvestbench.cli import main

    (tmp_path / "plugin.py").write_text(PLUGIN_ONCE)  # registers without replace=True
    spec = tmp_path / "spec.yaml"
    spec.write_text("imports: [plugin.py]\nscenarios: [paper_2dof]\nplanners: [plugin_once]\nruns: 1\n"
                    "trajectory: false\n")
    try:
        assert load_spec(spec).with_overrides(runs=2).runs == 2
        assert main(["bench", str(spec), "--no-report", "--out", str(tmp_path / "run")]) == 0
        assert [r["status"] for r in RunStore(tmp_path / "run").rows()] == ["no_solution"]  # the line collides
    finally:
        hb.unregister_planner("plugin_once")


class _Refuses(_StraightLine):
    name = "refuses"

    def _solve(self, start, goal, deadline, seed):
        return hb.SolveOutcome(hb.PlanStatus.NO_SOLUTION, None, 0, "replaced by the caller")


def test_a_planner_the_caller_replaced_is_the_one_its_trials_run(tmp_path):
    from harvestbench.planners._registry import planner_entry, restore_entry

    builtin = planner_entry("astar")
    hb.register_planner("astar", _Refuses, replace=True)
    try:
        spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["astar"], "runs": 1, "trajectory": False})
        row = run_benchmark(spec, tmp_path / "run").iloc[0]
        assert row["status"] == "no_solution" and row["message"] == "replaced by the caller"
    finally:
        restore_entry(builtin)
    assert planner_entry("astar").builtin


def test_a_first_compile_is_announced_on_the_progress_logger(tmp_path, caplog):
    """Before a compiled module's first compile in a process, a note says that it compiles where numba
    has nothing cached for it (the CLI shows these notes at every verbosity), and none where it has."""
    import logging

    from harvestbench._numba_cache import drop_stale_cache_once, has_cache
    from harvestbench._warm import progress

    assert progress.propagate and not progress.handlers  # (the CLI's main puts its handler back off)
    module = tmp_path / "kernels_of_mine.py"
    module.write_text("x = 1\n")
    assert not has_cache(str(module))
    with caplog.at_level(logging.INFO, logger="harvestbench.progress"):
        drop_stale_cache_once(str(module), str(module), what="my kernels")
    assert {r.getMessage().split(" (")[0] for r in caplog.records} == {"compiling my kernels"}
    (tmp_path / "__pycache__").mkdir()
    (tmp_path / "__pycache__" / "kernels_of_mine.f-1.py311.nbi").write_bytes(b"")
    caplog.clear()
    with caplog.at_level(logging.INFO, logger="harvestbench.progress"):
        drop_stale_cache_once(str(module), str(module), what="my kernels, cached")
    assert has_cache(str(module)) and not caplog.records
