"""OMPL planners on the shared checker: they solve the harvest problems, never fake success, and
reproduce a path from its seed in a fresh process."""

import json
import logging
import subprocess
import sys

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.planners import OMPL_PLANNERS, PlanStatus
from harvestbench.planners._ompl import classify_ompl_outcome

SCENARIOS = ("harvest_approach", "harvest_retreat", "paper_6dof")


@pytest.fixture(scope="module")
def scenarios():
    return {name: hb.load_scenario(name) for name in SCENARIOS}


@pytest.mark.parametrize("planner", ["rrt_connect", "prm", "bit_star"])
@pytest.mark.parametrize("name", SCENARIOS)
def test_main_planners_solve_the_harvest_and_paper_problems(scenarios, planner, name):
    s = scenarios[name]
    checker = s.checker()
    result = hb.make_planner(planner, s.robot, checker).plan(s.start, s.goal, time_limit_s=5.0, seed=1)
    assert result.success, result.message
    assert result.planning_time_s < 5.0
    assert result.path[0] == pytest.approx(s.start) and result.path[-1] == pytest.approx(s.goal)
    assert result.revalidated is True
    # an independent re-check, five times finer than planning, with the fruit when it is carried
    assert s.checker().with_resolution(s.resolution.finer(5)).with_padding(0.0).is_path_valid(result.path)
    assert result.states_checked > 0
    if name == "harvest_retreat":
        assert checker.attached is not None and checker.attached.name == "fruit_target"


@pytest.mark.parametrize("planner", ["rrt_connect", "prm", "bit_star"])
def test_sampling_planners_time_out_on_no_path(planner):
    s = hb.load_scenario("no_path")
    result = hb.make_planner(planner, s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=0.5, seed=0)
    assert result.status is PlanStatus.TIMEOUT, result.message
    assert not result.success and len(result.path) == 0
    assert "cannot prove" in result.message


@pytest.mark.parametrize("spec", OMPL_PLANNERS, ids=lambda s: s.name)
def test_every_registered_ompl_planner_runs_through_the_interface(spec):
    s = hb.load_scenario("paper_2dof")
    result = hb.make_planner(spec.name, s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=1.0, seed=0)
    assert result.status in (PlanStatus.SOLVED, PlanStatus.TIMEOUT, PlanStatus.APPROXIMATE), result.message
    if result.success:
        assert result.revalidated
    assert result.details["ompl_status"]


def test_approximate_is_never_success():
    assert classify_ompl_outcome(False, True, "APPROXIMATE_SOLUTION", False) is PlanStatus.APPROXIMATE
    assert classify_ompl_outcome(False, True, "APPROXIMATE_SOLUTION", True) is PlanStatus.TIMEOUT
    assert classify_ompl_outcome(True, False, "EXACT_SOLUTION", False) is PlanStatus.SOLVED
    assert classify_ompl_outcome(False, False, "TIMEOUT", True) is PlanStatus.TIMEOUT
    assert classify_ompl_outcome(False, False, "INFEASIBLE", False) is PlanStatus.NO_SOLUTION
    assert classify_ompl_outcome(False, False, "CRASH", False) is PlanStatus.ERROR


def test_optimising_planner_can_keep_improving_until_the_limit():
    s = hb.load_scenario("paper_2dof")
    first = hb.make_planner("bit_star", s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=20.0)
    full = hb.make_planner("bit_star", s.robot, s.checker(), stop_at_first_solution=False).plan(
        s.start, s.goal, time_limit_s=0.6)
    assert first.success and full.success
    assert first.details["stop_at_first_solution"] and not full.details["stop_at_first_solution"]
    assert first.planning_time_s < 20.0   # it stopped at its first solution, long before the limit
    assert full.planning_time_s >= 0.6    # it used its whole budget to improve


def test_options_are_validated(planar):
    checker = hb.CollisionChecker(planar, hb.Scene())
    with pytest.raises(hb.PlannerOptionError, match="unknown option.*goal_bias"):
        hb.make_planner("rrt_connect", planar, checker, goal_bias=0.1)
    with pytest.raises(hb.PlannerOptionError, match="range must be positive"):
        hb.make_planner("rrt_connect", planar, checker, range=-1.0)
    with pytest.raises(hb.PlannerOptionError, match="goal_bias"):
        hb.make_planner("rrt", planar, checker, goal_bias=1.5)
    planner = hb.make_planner("rrt_connect", planar, checker, range=0.3)
    result = planner.plan(np.zeros(2), np.array([1.0, 1.0]), time_limit_s=1.0)
    assert result.details["ompl_settings"]["Range"] == pytest.approx(0.3)


def test_ompl_output_goes_to_logging_not_the_console(caplog, capfd):
    s = hb.load_scenario("paper_2dof")
    with caplog.at_level(logging.DEBUG, logger="harvestbench.ompl"):
        hb.make_planner("rrt_connect", s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=1.0)
    assert any(r.name == "harvestbench.ompl" for r in caplog.records)
    out, err = capfd.readouterr()
    assert "Info:" not in out and "Info:" not in err


def test_simplification_is_a_separate_reported_step():
    s = hb.load_scenario("paper_2dof")
    checker = s.checker()
    result = hb.make_planner("astar", s.robot, checker).plan(s.start, s.goal)
    simplified = hb.simplify_path(checker, result.path, time_limit_s=0.5)
    assert simplified.revalidated
    assert simplified.length <= simplified.raw_length == pytest.approx(result.path_length)
    assert simplified.path[0] == pytest.approx(s.start) and simplified.path[-1] == pytest.approx(s.goal)
    assert simplified.time_s > 0 and simplified.states_checked > 0
    assert checker.with_resolution(s.resolution.finer(10)).with_padding(0.0).is_path_valid(simplified.path)


_CHILD = """
import json, sys, harvestbench as hb
s = hb.load_scenario("harvest_approach")
r = hb.make_planner("rrt_connect", s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=5.0, seed=int(sys.argv[1]))
print(json.dumps({"status": r.status.value, "path": r.path.tolist(), "seed_ok": r.details["seed_took_effect"]}))
"""


def _plan_in_fresh_process(seed):
    out = subprocess.run([sys.executable, "-c", _CHILD, str(seed)], capture_output=True, text=True, timeout=120,
                         check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_same_seed_in_a_fresh_process_gives_the_same_path():
    a, b, c = _plan_in_fresh_process(11), _plan_in_fresh_process(11), _plan_in_fresh_process(12)
    assert a["status"] == b["status"] == "solved" and a["seed_ok"]
    assert np.array_equal(np.array(a["path"]), np.array(b["path"]))
    assert not np.array_equal(np.array(a["path"]), np.array(c["path"]))
