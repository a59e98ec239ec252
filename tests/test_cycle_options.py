"""The time-aware cycle's options: each keeps every leg checked, pipelining changes only the timing,
the time-aware IK choice is never slower than the margin choice and never colliding."""

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.harvest import CycleSettings, generate_row, prepare_pick, simulate_row, summarize_rows
from harvestbench.harvest._problem import straight_motion_time

ROBOT = "rv_e2_slide"
#: rows with two reachable fruits at one vehicle stop (seed, length [m])
CHAINED_ROW = (3, 1.6)


def test_the_straight_motion_time_is_the_trapezoid_or_triangle_of_the_slowest_joint():
    robot = hb.load_robot(ROBOT)
    a = robot.home.copy()
    v, acc = robot.velocity[1], robot.acceleration[1]
    for d in (0.1 * v * v / acc, 3.0 * v * v / acc):
        b = a.copy()
        b[1] += d
        expected = 2 * np.sqrt(d / acc) if d < v * v / acc else d / v + v / acc
        assert straight_motion_time(robot, a, b) == pytest.approx(expected)
        assert straight_motion_time(robot, a, b, 0.5) > straight_motion_time(robot, a, b)
    assert straight_motion_time(robot, a, a) == 0.0


def _settings(**changes):
    # the compiled RRT-Connect: seeded by the plan's seed in this process (OMPL's seed takes effect once)
    return CycleSettings(**{"planner": "rrt_connect_native", "seed": 3, "smooth": True, **changes})


@pytest.mark.slow
def test_chaining_goes_from_the_crate_to_the_next_fruit_and_home_before_the_vehicle_moves():
    robot = hb.load_robot(ROBOT)
    row = generate_row(*CHAINED_ROW)
    result = simulate_row(robot, row, _settings(chain_fruits=True))
    first, second = result.picks
    assert first.success and second.success, (first.reason, second.reason)
    assert [leg.name for leg in first.legs] == ["approach", "grasp", "retreat"]  # stays over the crate
    assert [leg.name for leg in second.legs] == ["approach", "grasp", "retreat", "home"]  # last at its stop
    assert np.array_equal(second.legs[0].plan.path[0], first.configurations["drop"])
    for pick in result.picks:
        for leg in pick.legs:
            assert leg.success and leg.trajectory.collision_free
            assert leg.context.validation.is_path_valid(leg.trajectory.positions), (pick.fruit, leg.name)
    plain = simulate_row(robot, row, _settings())
    assert sum(p.trajectory_duration_s for p in result.picks) < sum(p.trajectory_duration_s for p in plain.picks)


@pytest.mark.slow
def test_pipelined_and_sequential_cycles_move_the_same():
    """Smoothed with the seeded compiled shortcuts (the default): the same plans, trajectories and
    motions; only the accounting of the computation differs."""
    robot = hb.load_robot(ROBOT)
    row = generate_row(*CHAINED_ROW)
    sequential = simulate_row(robot, row, _settings(chain_fruits=True))
    pipelined = simulate_row(robot, row, _settings(chain_fruits=True, pipeline=True))
    for a, b in zip(sequential.picks, pipelined.picks):
        assert (a.fruit, a.outcome, [leg.name for leg in a.legs]) == (b.fruit, b.outcome, [leg.name for leg in b.legs])
        for la, lb in zip(a.legs, b.legs):
            assert np.array_equal(la.trajectory.positions, lb.trajectory.positions)
            assert la.duration_s == lb.duration_s
        assert b.exposed_compute_time_s + b.hidden_compute_time_s == pytest.approx(b.compute_time_s)
        assert a.hidden_compute_time_s == 0.0 and a.ik_hidden_s == 0.0
        assert b.exposed_compute_time_s <= b.compute_time_s and b.hidden_compute_time_s > 0
    # the second fruit's IK ran while the first fruit's retreat moved
    assert pipelined.picks[1].ik_hidden_s == pytest.approx(min(pipelined.picks[1].ik_time_s,
                                                               pipelined.picks[0].legs[-1].duration_s))
    from harvestbench.harvest import cycle_parts

    for pick in sequential.picks + pipelined.picks:  # the parts of a cycle add up to it
        assert sum(cycle_parts(pick).values()) == pytest.approx(pick.cycle_time_s)
    # a twice as fast arm: the motions halve, the cycle loses half its motion (and may hide less)
    for pick in pipelined.picks:
        assert pick.cycle_time_at(1.0) == pytest.approx(pick.cycle_time_s)
        faster = pick.cycle_time_at(2.0)
        assert faster >= pick.cycle_time_s - pick.trajectory_duration_s / 2 - 1e-12
        assert faster <= pick.cycle_time_s - pick.trajectory_duration_s / 2 + pick.hidden_compute_time_s + pick.ik_hidden_s + 1e-12


@pytest.mark.slow
@pytest.mark.parametrize("seed, length", [(2, 3.2), (7, 1.6), (8, 3.2)])
def test_the_time_aware_ik_choice_is_valid_and_never_slower_than_the_margin_choice(seed, length):
    robot = hb.load_robot(ROBOT)
    row = generate_row(seed, length)
    compared = 0
    for item in row.fruits:
        margin = prepare_pick(robot, row, item, CycleSettings(seed=seed))
        quick = prepare_pick(robot, row, item, CycleSettings(seed=seed, ik_choice="time"))
        assert margin.ready == quick.ready, item.fruit.name  # the same fruits can be picked
        if not quick.ready:
            continue
        compared += 1
        c = quick.configurations
        placed = quick.robot
        for name, context in (("pregrasp", "full"), ("grasp", "carrying"), ("drop", "carrying")):
            assert placed.within_limits(c[name]) and quick.contexts[context].planning.is_valid(c[name]), name

        def estimate(problem):
            k = problem.configurations
            return (straight_motion_time(placed, k["start"], k["pregrasp"])
                    + straight_motion_time(placed, k["grasp"], k["drop"], problem.settings.carry_scale))
        assert estimate(quick) <= estimate(margin) + 1e-12
    assert compared >= 2


@pytest.mark.slow
def test_a_summary_across_rows_counts_the_reachable_fruits():
    from harvestbench.harvest import simulate_rows

    robot = hb.load_robot(ROBOT)
    results = simulate_rows(robot, [3, 6], 1.6, _settings())
    summary = summarize_rows(results)
    fruits = [f for seed in (3, 6) for f in generate_row(seed, 1.6).fruits]
    assert summary.rows == 2 and summary.fruits == len(fruits)
    assert summary.reachable == sum(f.category != "unreachable" for f in fruits)
    assert summary.harvested == sum(p.success for r in results for p in r.picks)
    assert len(summary.failures) == summary.reachable - summary.harvested
    cycles = [p.cycle_time_s for r in results for p in r.picks if p.success]
    assert summary.cycle_median_s == pytest.approx(np.median(cycles))
    picks = [p for r in results for p in r.picks if p.success]
    assert sum(summary.parts_s.values()) == pytest.approx(np.mean([p.cycle_time_s for p in picks]))


def test_an_arm_k_times_as_fast_moves_a_path_in_1_over_k_of_the_time():
    """The speed sweep's premise: velocity limits x k and acceleration limits x k^2 scale a time-optimal
    trajectory's duration by 1 / k (checked at k = 1/2, what TOPPRA's scales allow)."""
    s = hb.load_scenario("harvest_approach")
    context = s.context()
    path = hb.make_planner("rrt_connect_native", context).plan(s.start, s.goal, seed=1).path
    full = hb.time_parametrize(context, path)
    half = hb.time_parametrize(context, path, velocity_scale=0.5, acceleration_scale=0.25)
    assert full.success and half.success
    assert half.duration == pytest.approx(2 * full.duration, rel=0.02)


@pytest.mark.slow
def test_harvest_row_over_seeds_with_the_waterfall_and_the_speed_sweep(tmp_path, capsys):
    from harvestbench.cli import main

    assert main(["harvest-row", "--seeds", "3,6", "--length", "1.6", "--all-options", "--planner",
                 "rrt_connect_native", "--speed-sweep", "0.5,1,2", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "harvested among reachable fruits" in out and "| 2x |" in out and "options on: smoothing" in out
    assert (tmp_path / "breakdown.png").is_file() and (tmp_path / "fruits.csv").is_file()
    assert main(["harvest-row", "--seeds", "3", "--length", "1.6", "--planner", "rrt_connect_native",
                 "--no-smooth", "--waterfall", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert out.count("| + ") == 4 and (tmp_path / "waterfall.png").is_file()
