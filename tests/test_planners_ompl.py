"""OMPL planners on the shared checker: they solve the harvest problems, never fake success, and
reproduce a path from its seed in a fresh process."""

import json
import logging
import warnings
import subprocess
import sys

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.planners import OMPL_PLANNERS, PlanStatus
from harvestbench.planners._ompl import classify_ompl_outcome
from _limits import GENEROUS_LIMIT_S, subprocess_timeout_s

SCENARIOS = ("harvest_approach", "harvest_retreat", "paper_6dof")


@pytest.fixture(scope="module")
def scenarios():
    return {name: hb.load_scenario(name) for name in SCENARIOS}


@pytest.mark.parametrize("planner", ["rrt_connect", "prm", "bit_star"])
@pytest.mark.parametrize("name", SCENARIOS)
def test_main_planners_solve_the_harvest_and_paper_problems(scenarios, planner, name):
    s = scenarios[name]
    checker = s.checker()
    result = hb.make_planner(planner, s.robot, checker).plan(s.start, s.goal, time_limit_s=GENEROUS_LIMIT_S, seed=1)
    assert result.success, result.message
    assert result.path[0] == pytest.approx(s.start) and result.path[-1] == pytest.approx(s.goal)
    assert result.revalidated is True
    # an independent re-check, five times finer than planning, with the fruit when it is carried
    assert s.checker().variant(resolution=s.resolution.finer(5), padding_m=0.0).is_path_valid(result.path)
    assert result.states_checked > 0
    if name == "harvest_retreat":
        assert checker.attached is not None and checker.attached.name == "fruit_target"


@pytest.mark.slow
@pytest.mark.parametrize("planner", ["rrt_connect", "prm", "bit_star"])
def test_sampling_planners_time_out_on_no_path(planner):
    s = hb.load_scenario("no_path")
    result = hb.make_planner(planner, s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=0.5, seed=0)
    assert result.status is PlanStatus.TIMEOUT, result.message
    assert not result.success and len(result.path) == 0
    assert "cannot prove" in result.message


@pytest.mark.slow
def test_every_ompl_planner_solves_and_the_reproducible_ones_repeat_their_paths(tmp_path):
    """Each registered OMPL planner, seed 0, in fresh trial processes, twice: every one solves the 2-DOF
    problem (the limit is far above what any needs), and every planner marked reproducible gives
    the same path both times."""
    from harvestbench.benchmark import run_benchmark, spec_from_mapping

    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": [p.name for p in OMPL_PLANNERS], "runs": 1,
                              "time_limit_s": 60.0, "trajectory": False, "backend": "fast"})
    first, second = (run_benchmark(spec, tmp_path / name, workers=2).set_index("planner_label")
                     for name in ("first", "second"))
    assert (first["status"] == "solved").all(), first["message"][first["status"] != "solved"].to_dict()
    assert first["revalidated"].all() and first["seed_took_effect"].all()
    assert set(first.index[~first["reproducible"].astype(bool)]) == {"prm", "prm_star"}
    for name in first.index[first["reproducible"].astype(bool)]:
        assert first.loc[name, "path"] == second.loc[name, "path"], name
        assert first.loc[name, "iterations"] == second.loc[name, "iterations"], name


def test_reproducibility_depends_on_the_planner_and_its_options():
    s = hb.load_scenario("paper_2dof")
    ctx = s.context()
    assert hb.make_planner("rrt_connect", ctx).is_reproducible and hb.make_planner("astar", ctx).is_reproducible
    assert not hb.make_planner("prm", ctx).is_reproducible  # its roadmap grows while a thread looks for a path
    assert hb.make_planner("bit_star", ctx).is_reproducible
    assert not hb.make_planner("bit_star", ctx, stop_at_first_solution=False).is_reproducible  # uses its budget


_KPIECE_TREE = """
import json, sys
import harvestbench as hb
from harvestbench.planners._ompl_adapter import OmplProblem, ompl_modules, seed_process

seed_process(int(sys.argv[1]))   # a fresh process: the trees below are reproducible from this seed
ob, og, _ = ompl_modules()
s = hb.load_scenario("no_path")
counts = {}
for discrete in (True, False):
    checker = s.checker()
    problem = OmplProblem(checker, discrete_motions=discrete)
    ss = og.SimpleSetup(problem.si)
    ss.setStartAndGoalStates(problem.state(s.start), problem.state(s.goal))
    ss.setPlanner(og.KPIECE1(problem.si))
    ss.setup()
    ss.solve(ob.PlannerTerminationCondition(lambda: checker.states_checked >= 4000))
    data = ob.PlannerData(problem.si)
    ss.getPlannerData(data)
    vertices = [problem.configuration(data.getVertex(i).getState()) for i in range(data.numVertices())]
    # one 0.02 rad step moves the arm's 0.9 m tip at most 18 mm: a vertex closer than that to an
    # obstacle is where a blocked motion was cut, i.e. a kept partial motion
    near = sum(checker.clearance(q) < s.resolution.angle_rad * 0.9 for q in vertices)
    counts["discrete" if discrete else "delegating"] = [near, len(vertices)]
print(json.dumps(counts))
"""


@pytest.mark.slow
def test_kpiece_keeps_partial_motions_with_ompls_discrete_validator():
    """The wheel never calls a Python `checkMotion(s1, s2, lastValid)`, so with the delegating motion
    validator KPIECE never keeps the valid part of a blocked motion; with OMPL's own discrete
    validator (what the kpiece planners use) it does. Seeded, in a fresh process."""
    out = subprocess.run([sys.executable, "-c", _KPIECE_TREE, "0"], capture_output=True, text=True,
                         timeout=subprocess_timeout_s(),
                         check=True).stdout
    counts = json.loads(out.strip().splitlines()[-1])
    near, total = counts["discrete"]
    assert total > 5 and near >= 3, counts
    assert counts["delegating"][0] <= 1 and counts["delegating"][1] > 5, counts
    s = hb.load_scenario("paper_2dof")
    result = hb.make_planner("kpiece", s.context()).plan(s.start, s.goal, time_limit_s=20.0)
    assert result.details["motion_validator"] == "ompl_discrete" and result.success


def test_approximate_is_never_success():
    assert classify_ompl_outcome(False, True, "APPROXIMATE_SOLUTION", False) is PlanStatus.APPROXIMATE
    assert classify_ompl_outcome(False, True, "APPROXIMATE_SOLUTION", True) is PlanStatus.TIMEOUT
    assert classify_ompl_outcome(True, False, "EXACT_SOLUTION", False) is PlanStatus.SOLVED
    assert classify_ompl_outcome(False, False, "TIMEOUT", True) is PlanStatus.TIMEOUT
    assert classify_ompl_outcome(False, False, "INFEASIBLE", False) is PlanStatus.NO_SOLUTION
    assert classify_ompl_outcome(False, False, "CRASH", False) is PlanStatus.ERROR


@pytest.mark.slow
def test_optimising_planner_can_keep_improving_until_the_limit():
    s = hb.load_scenario("paper_2dof")
    first = hb.make_planner("bit_star", s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=GENEROUS_LIMIT_S)
    full = hb.make_planner("bit_star", s.robot, s.checker(), stop_at_first_solution=False).plan(
        s.start, s.goal, time_limit_s=1.0)
    assert first.success and full.success
    assert first.details["stop_at_first_solution"] and not full.details["stop_at_first_solution"]
    assert first.planning_time_s < GENEROUS_LIMIT_S  # it stopped at its first solution, before the limit
    assert full.planning_time_s >= 1.0               # it used its whole budget to improve


def test_options_are_validated(planar):
    checker = hb.CollisionChecker(planar, hb.Scene())
    with pytest.raises(hb.PlannerOptionError, match="unknown option.*goal_bias"):
        hb.make_planner("rrt_connect", planar, checker, goal_bias=0.1)
    with pytest.raises(hb.PlannerOptionError, match="range: expected a positive number"):
        hb.make_planner("rrt_connect", planar, checker, range=-1.0)
    with pytest.raises(hb.PlannerOptionError, match="goal_bias"):
        hb.make_planner("rrt", planar, checker, goal_bias=1.5)
    planner = hb.make_planner("rrt_connect", planar, checker, range=0.3)
    result = planner.plan(np.zeros(2), np.array([1.0, 1.0]), time_limit_s=1.0)
    assert result.details["ompl_settings"]["Range"] == pytest.approx(0.3)


def test_an_ompl_seed_that_cannot_take_effect_is_a_warning_and_a_compiled_planner_never_warns():
    s = hb.load_scenario("paper_2dof")
    ctx = s.context()
    hb.make_planner("rrt_connect", ctx).plan(s.start, s.goal, time_limit_s=1.0, seed=1)  # OMPL used in this process
    with pytest.warns(hb.planners.SeedWarning, match="seed did not take effect"):
        again = hb.make_planner("rrt_connect", ctx).plan(s.start, s.goal, time_limit_s=1.0, seed=2)
    assert not again.seed_took_effect
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        native = hb.make_planner("rrt_connect_native", ctx).plan(s.start, s.goal, time_limit_s=1.0, seed=2)
    assert native.seed_took_effect and native.success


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
    assert checker.variant(resolution=s.resolution.finer(10), padding_m=0.0).is_path_valid(simplified.path)


_CHILD = """
import json, sys, harvestbench as hb
s = hb.load_scenario("harvest_approach")
r = hb.make_planner("rrt_connect", s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=5.0, seed=int(sys.argv[1]))
print(json.dumps({"status": r.status.value, "path": r.path.tolist(), "seed_ok": r.seed_took_effect}))
"""


def _plan_in_fresh_process(seed):
    out = subprocess.run([sys.executable, "-c", _CHILD, str(seed)], capture_output=True, text=True,
                         timeout=subprocess_timeout_s(),
                         check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


@pytest.mark.slow
def test_same_seed_in_a_fresh_process_gives_the_same_path():
    a, b, c = _plan_in_fresh_process(11), _plan_in_fresh_process(11), _plan_in_fresh_process(12)
    assert a["status"] == b["status"] == "solved" and a["seed_ok"]
    assert np.array_equal(np.array(a["path"]), np.array(b["path"]))
    assert not np.array_equal(np.array(a["path"]), np.array(c["path"]))
