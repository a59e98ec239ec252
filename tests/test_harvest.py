"""The harvest task: tool poses from a fruit, collision-free IK, the pick cycle, seeded rows."""

import json
import subprocess
import sys

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.harvest import (CycleSettings, Fruit, HarvestOutcome, IKStatus, generate_row, holding_links,
                                  pick_fruit, solve_ik)
from harvestbench.harvest._ik import ORIENTATION_TOLERANCE_RAD, POSITION_TOLERANCE_M
from harvestbench.harvest._row import FRUIT_ZONE_M
from _limits import GENEROUS_LIMIT_S, subprocess_timeout_s


def test_grasp_and_pregrasp_poses():
    fruit = Fruit("f", [0.3, 0.6, 1.2])
    grasp = fruit.grasp_pose()
    assert grasp[:3, 2] == pytest.approx([0, 1, 0])     # approach from the path into the row
    assert grasp[:3, 0] == pytest.approx([0, 0, -1])    # tool x runs down the fruit
    assert grasp[:3, 3] == pytest.approx([0.3, 0.6, 1.17])
    assert np.linalg.det(grasp[:3, :3]) == pytest.approx(1.0)
    pre = fruit.pregrasp_pose()
    assert pre[:3, 3] == pytest.approx([0.3, 0.48, 1.17])
    assert fruit.obstacle().pose[:3, 3] == pytest.approx(fruit.centre)


def test_ik_reaches_the_pose_within_tolerance_limits_and_free_of_collision():
    s = hb.load_scenario("harvest_approach")
    checker, robot = s.checker(), s.robot
    target = Fruit("fruit_target", [0.26, 0.66, 1.20]).pregrasp_pose()
    result = solve_ik(robot, checker, target, robot.home)
    assert result.status is IKStatus.SOLVED, result.message
    T = robot.tcp_pose(result.q)
    assert np.linalg.norm(T[:3, 3] - target[:3, 3]) <= POSITION_TOLERANCE_M
    assert result.position_error_m <= POSITION_TOLERANCE_M
    assert result.orientation_error_rad <= ORIENTATION_TOLERANCE_RAD
    assert robot.within_limits(result.q) and checker.is_valid(result.q)
    assert all(checker.is_valid(q) for q in result.solutions)


@pytest.mark.slow
def test_ik_says_why_it_fails():
    s = hb.load_scenario("harvest_approach")
    far = solve_ik(s.robot, s.checker(), hb.pose([0.3, 1.8, 1.2]), s.robot.home)
    assert far.status is IKStatus.UNREACHABLE and "out of reach" in far.message
    # a pose inside a crate: reachable, but every solution puts the gripper in it
    crate = hb.Scene([hb.Obstacle("crate_x", "crate", hb.Box((0.4, 0.4, 0.4)), hb.pose([0.3, 0.45, 1.1]))])
    boxed = solve_ik(s.robot, hb.CollisionChecker(s.robot, crate), hb.pose([0.3, 0.45, 1.1]), s.robot.home)
    assert boxed.status is IKStatus.COLLIDING
    assert "crate_x" in boxed.message and any(c.second == "crate_x" for c in boxed.contacts)


def _same_problem(scenario, context, start, goal):
    """The scenario of a benchmark family and a leg of the pick cycle describe the same problem."""
    c = scenario.context()
    assert np.array_equal(scenario.start, start) and np.array_equal(scenario.goal, goal)
    assert [o.name for o in c.scene] == [o.name for o in context.scene]
    assert all(np.array_equal(a.pose, b.pose) and a.shape == b.shape for a, b in zip(c.scene, context.scene))
    assert (c.attached is None) == (context.attached is None)
    if c.attached is not None:
        assert c.attached.name == context.attached.name and np.array_equal(c.attached.pose, context.attached.pose)
    assert np.array_equal(c.robot.base_pose, context.robot.base_pose) and c.robot.source == context.robot.source
    assert (c.resolution, c.padding_m, c.speed_scale) == (context.resolution, context.padding_m, context.speed_scale)


@pytest.mark.slow
def test_a_pick_cycle_completes_and_every_leg_is_checked():
    from harvestbench.benchmark import ScenarioResolver
    from harvestbench.benchmark._families import row_reference

    robot = hb.load_robot("rv_e2_slide")
    row = generate_row(2, 1.6)
    item = next(f for f in row.fruits if f.category == "easy")
    pick = pick_fruit(robot, row, item, CycleSettings(seed=2))
    assert pick.success, pick.reason
    assert [leg.name for leg in pick.legs] == ["approach", "grasp", "retreat", "home"]
    for leg in pick.legs:
        assert leg.success and leg.trajectory.collision_free
        exact = leg.context.validation
        assert exact.variant(resolution=exact.resolution.finer(1.25)).is_path_valid(leg.trajectory.positions), leg.name
    retreat = pick.legs[2]
    assert retreat.context.attached is not None and retreat.context.attached.name == item.fruit.name
    assert retreat.context.speed_scale == CycleSettings().carry_scale
    assert item.fruit.name not in [o.name for o in retreat.context.scene]
    assert pick.legs[0].context.attached is None and item.fruit.name in [o.name for o in pick.legs[0].context.scene]
    assert pick.cycle_time_s > pick.trajectory_duration_s > 0
    record = pick.record()
    assert pick.outcome is HarvestOutcome.HARVESTED  # an enum whose value is the row's word
    assert json.dumps(record["outcome"]) == '"harvested"' and record["cycle_time_s"] == pytest.approx(pick.cycle_time_s)
    # the benchmark's row family holds exactly the problems this cycle moved through
    for leg in (pick.legs[0], pick.legs[2], pick.legs[3]):
        family = ScenarioResolver().resolve(row_reference(2, 1.6, item.fruit.name, leg.name))
        _same_problem(family, leg.context, leg.plan.path[0], leg.plan.path[-1])
    assert np.array_equal(pick.legs[2].plan.path[0], pick.legs[1].trajectory.positions[-1])  # the line's end


def test_the_carried_fruit_makes_the_planner_go_around():
    s = hb.load_scenario("harvest_retreat")
    with_fruit, bare = s.checker(), s.checker(with_attached=False)
    # an obstacle where the straight retreat carries the fruit but the bare arm never goes
    straight = [s.start + t * (s.goal - s.start) for t in np.linspace(0, 1, 41)]
    placed = None
    for q in straight[10:31]:
        centre = (s.robot.tcp_pose(q) @ s.attached.pose)[:3, 3]
        scene = s.scene.with_obstacles(hb.Obstacle("bar", "other", hb.Sphere(0.03), hb.pose(centre)))
        if hb.CollisionChecker(s.robot, scene, resolution=s.resolution).is_motion_valid(s.start, s.goal):
            placed = scene
            break
    assert placed is not None
    carrying = hb.CollisionChecker(s.robot, placed, s.attached, resolution=s.resolution, padding_m=s.padding_m)
    assert not carrying.is_motion_valid(s.start, s.goal)  # only the fruit would hit it
    result = hb.make_planner("rrt_connect", s.robot, carrying).plan(s.start, s.goal, seed=3)
    assert result.success and result.revalidated
    assert hb.PlanningContext.from_checker(carrying).validation.is_path_valid(result.path)
    assert len(result.path) > 2  # it went around
    assert bare.robot is s.robot and with_fruit.attached is s.attached


def test_holding_links_are_the_gripper():
    assert holding_links(hb.load_robot("rv_e2_slide")) == ("flange",)


def test_row_generation_is_seeded():
    a, b, c = generate_row(7, 2.4), generate_row(7, 2.4), generate_row(8, 2.4)
    assert [o.name for o in a.crop] == [o.name for o in b.crop]
    assert all(np.array_equal(x.pose, y.pose) for x, y in zip(a.crop, b.crop))
    assert [f.fruit.name for f in a.fruits] == [f.fruit.name for f in b.fruits]
    assert [o.name for o in a.crop] != [o.name for o in c.crop] or any(
        not np.array_equal(x.pose, y.pose) for x, y in zip(a.crop, c.crop))
    kinds = {o.kind for o in a.crop}
    assert {"stem", "leaf", "pipe"} <= kinds
    assert abs(a.stops[0] - 0.4) < 1e-9


@pytest.mark.slow
def test_generated_fruits_hang_in_the_fruit_zone():
    low, high = FRUIT_ZONE_M
    for seed in range(200):
        for f in generate_row(seed, 3.2).fruits:
            assert f.category in ("easy", "behind_stem", "unreachable")
            top, bottom = f.fruit.peduncle[2], f.fruit.peduncle[2] - f.fruit.length
            if f.category != "unreachable":  # reachable fruits hang in the zone
                assert low - 1e-9 <= bottom and top <= high + 1e-9, (seed, f.fruit.name, bottom, top)
            elif top < 2.0:  # deep in the row: in the zone too, only too far away
                assert low - 1e-9 <= bottom, (seed, f.fruit.name, bottom)


_CHILD = """
import json, harvestbench as hb
from harvestbench.harvest import CycleSettings, generate_row, simulate_row
result = simulate_row(hb.load_robot("rv_e2_slide"), generate_row(2, 1.6), CycleSettings(seed=0, backend="fast"))
table = result.table()
print(json.dumps({"rows": len(table), "fruits": [p.fruit for p in result.picks], "outcomes": table["outcome"].tolist(),
                  "durations": [round(p.trajectory_duration_s, 9) for p in result.picks],
                  "summary": {k: v for k, v in result.summary().items() if k in ("fruits", "harvested")}}))
"""


def _row_summary() -> dict:
    namespace: dict = {}
    exec(_CHILD.replace("print(json.dumps(", "out = (("), namespace)
    return json.loads(json.dumps(namespace["out"]))


@pytest.mark.slow
def test_a_rows_legs_depend_on_its_own_seed_in_any_process():
    """The harvest task's default planner (the compiled RRT-Connect) plans each leg from its own seed:
    a row gives the same motions in a fresh process and in this one after other planning (OMPL's
    planners share one random stream per process, so a row's legs would depend on everything before)."""
    s = hb.load_scenario("harvest_approach")
    for seed in (5, 6):  # other planning first, in this process, OMPL's random stream moved on
        ctx = s.context()
        result = hb.make_planner("rrt_connect", ctx).plan(s.start, s.goal, time_limit_s=GENEROUS_LIMIT_S, seed=seed)
        hb.simplify_path(ctx, result.path, seed=seed)
    assert CycleSettings().planner == "rrt_connect_native"
    fresh = json.loads(subprocess.run([sys.executable, "-c", _CHILD], capture_output=True, text=True, check=True,
                                      timeout=subprocess_timeout_s()).stdout.strip().splitlines()[-1])
    assert _row_summary() == fresh


@pytest.mark.slow
def test_row_simulation_is_reproducible_with_one_row_per_fruit():
    runs = [json.loads(subprocess.run([sys.executable, "-c", _CHILD], capture_output=True, text=True, check=True,
                                      timeout=subprocess_timeout_s()).stdout.strip().splitlines()[-1]) for _ in range(2)]
    assert runs[0] == runs[1]
    row = generate_row(2, 1.6)
    assert runs[0]["rows"] == len(row.fruits) == runs[0]["summary"]["fruits"]
    assert runs[0]["fruits"] == [f.fruit.name for f in row.fruits]
    assert "harvested" in runs[0]["outcomes"] and "unreachable" in runs[0]["outcomes"]
