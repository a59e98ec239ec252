"""The planning context: one policy (padding, shortcut margin, fine re-validation), built once, shared
by planners, simplification and the trajectory stage."""

import warnings

import numpy as np
import pytest

import harvestbench as hb


@pytest.fixture(scope="module")
def scenario():
    return hb.load_scenario("paper_2dof")


def test_the_three_checkers_follow_the_policy(scenario):
    ctx = scenario.context()
    assert ctx.planning.padding_m == scenario.padding_m and ctx.planning.resolution == scenario.resolution
    assert ctx.shortcut.padding_m == pytest.approx(scenario.padding_m + ctx.shortcut_clearance_m)
    assert ctx.validation.padding_m == 0.0
    assert ctx.validation.resolution.angle_rad == pytest.approx(scenario.resolution.angle_rad / ctx.revalidation_factor)
    assert ctx.planning is ctx.planning and ctx.validation is ctx.validation  # built once
    assert ctx.shortcut.backend == ctx.validation.backend == ctx.backend
    fast = ctx.replace(backend="fast")
    assert fast.planning is not ctx.planning and fast.validation.backend == "fast"


def test_a_planner_counts_on_the_checker_it_was_given(scenario):
    checker = scenario.checker()
    result = hb.make_planner("astar", scenario.robot, checker).plan(scenario.start, scenario.goal)
    assert result.success and checker.states_checked == result.states_checked > 0


def test_a_robot_that_is_not_the_checkers_is_refused(scenario):
    checker = scenario.checker()
    other = hb.load_robot("rv_e2")
    with pytest.raises(hb.ContextError, match="built for robot 'planar_2r'.*not for robot 'rv_e2'"):
        hb.make_planner("rrt_connect", other, checker)
    moved = scenario.robot.with_base_pose(hb.pose([0.5, 0.0, 0.0]))
    with pytest.raises(hb.ContextError, match="another base pose"):
        hb.time_parametrize(moved, np.array([scenario.start, scenario.goal]), checker)
    with pytest.raises(hb.ContextError, match="needs its collision checker"):
        hb.make_planner("astar", scenario.robot)


def test_validate_path_says_what_fails(scenario):
    ctx = scenario.context()
    straight = np.array([scenario.start, scenario.goal])   # collides with a stem, by design
    check = ctx.validate_path(straight, scenario.start, scenario.goal)
    assert not check.valid and "segment 0 collides" in check.problem and "stem" in check.problem
    assert check.states_checked > 0
    assert "begin at the start" in ctx.validate_path(straight[::-1], scenario.start).problem
    assert "shape" in ctx.validate_path(np.zeros((2, 3))).problem
    result = hb.make_planner("astar", ctx).plan(scenario.start, scenario.goal)
    assert ctx.validate_path(result.path, scenario.start, scenario.goal).valid


@pytest.mark.parametrize("bad, message", [
    ({"padding_m": -0.1}, "padding_m"), ({"speed_scale": 0.0}, "speed_scale"), ({"backend": "gpu"}, "backend 'gpu'"),
    ({"revalidation_factor": 0.5}, "revalidation_factor"), ({"padding_m": float("nan")}, "padding_m"),
])
def test_bad_settings_are_refused_by_name(scenario, bad, message):
    with pytest.raises(hb.ContextError, match=message):
        scenario.context().replace(**bad)


def test_seeds_are_non_negative_integers(scenario):
    planner = hb.make_planner("astar", scenario.context())
    for seed in (-1, 1.5, True, "3"):
        with pytest.raises(ValueError, match="non-negative integers"):
            planner.plan(scenario.start, scenario.goal, seed=seed)
    draws = [hb.PlanningContext.rng(seed).random(4) for seed in (0, 0, 1)]
    assert np.array_equal(draws[0], draws[1]) and not np.array_equal(draws[0], draws[2])  # the seed alone decides
    for seed in (-1, 1.5, True):
        with pytest.raises(ValueError, match="non-negative integers"):
            hb.PlanningContext.rng(seed)


def test_a_planning_context_is_the_one_argument_shape_and_the_old_ones_are_deprecated(scenario):
    checker = scenario.checker()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the context form warns of nothing
        hb.make_planner("astar", scenario.context())
    with pytest.warns(DeprecationWarning, match="a robot and its checker in place of a PlanningContext"):
        hb.make_planner("astar", scenario.robot, checker)
    with pytest.warns(DeprecationWarning, match="a CollisionChecker in place of a PlanningContext"):
        hb.simplify_path(checker, np.array([scenario.start, scenario.start]))
