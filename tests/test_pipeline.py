"""The solve pipeline: a problem, a planner, steps in order; a user's own step; the trial row of it."""

import time

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.benchmark import ROW_COLUMNS, TrialSpec
from harvestbench.benchmark._trial import base_row


def _problem(seed: int = 0, time_limit_s: float = 5.0) -> hb.Problem:
    return hb.Problem.of_scenario(hb.load_scenario("paper_2dof"), "fast", time_limit_s, seed)


class Densify:
    """A user's step: a waypoint every 0.1 rad of the path (what a smoother of one's own would look like)."""

    name = "densify"

    def __call__(self, solution: hb.Solution) -> hb.Solution:
        t0 = time.perf_counter()
        dense = hb.trajectory.densify(solution.path, 0.1)
        return solution.then(hb.StepRecord(self.name, time.perf_counter() - t0, dense))


def test_steps_run_in_order_and_each_hands_its_path_on():
    solution = hb.solve(_problem(), "rrt_connect_native", [hb.Simplify(0.5, method="native"), Densify(),
                                                          hb.TimeParametrize()])
    assert [s.name for s in solution.steps] == ["simplify", "densify", "trajectory"]
    simplified, dense = solution.steps[0].path, solution.steps[1].path
    assert np.array_equal(simplified, solution.simplification.path) and len(dense) > len(simplified)
    assert np.array_equal(solution.path, dense) and np.array_equal(solution.trajectory.path, dense)
    assert solution.success and isinstance(Densify(), hb.Step)
    assert solution.compute_time_s == pytest.approx(sum(s.time_s for s in solution.steps))
    assert solution.total_time_s == pytest.approx(solution.plan.planning_time_s + solution.compute_time_s
                                                  + solution.trajectory.duration)
    row = solution.record()
    assert row["trajectory_path"] == dense.tolist()  # a step after simplification changed the path
    assert row["trajectory_compute_time_s"] == pytest.approx(solution.steps[1].time_s + solution.steps[2].time_s)


def test_a_solution_record_fills_the_trial_row_and_only_its_columns():
    solution = hb.solve(_problem(), "rrt_connect_native", hb.pipeline.post_planning_steps(0.5, smooth=True))
    record = solution.record()
    assert set(record) <= set(ROW_COLUMNS)
    row = base_row(TrialSpec(scenario="paper_2dof", planner="rrt_connect_native", seed=0, time_limit_s=5.0)) | record
    assert list(row) == list(ROW_COLUMNS)
    assert row["status"] == "solved" and row["trajectory_status"] == "ok" and row["path_length_simplified"] > 0
    assert row["trajectory_path"] == solution.smoothing.path.tolist() == solution.trajectory.path.tolist()


def test_steps_do_not_run_on_a_failed_plan():
    problem = _problem()
    bad = hb.Problem(problem.context, problem.start, np.array([10.0, 10.0]), 1.0, 0)  # outside the limits
    solution = hb.solve(bad, "rrt_connect_native", [hb.TimeParametrize()])
    assert solution.plan.status is hb.PlanStatus.INVALID_GOAL and solution.steps == ()
    assert not solution.success and solution.total_time_s is None and "trajectory_status" not in solution.record()


def test_time_parametrize_only_parametrises():
    with pytest.raises(TypeError):
        hb.time_parametrize(_problem().context, np.zeros((2, 2)), smooth=True)


def test_step_budgets_are_checked_when_made():
    with pytest.raises(hb.InputError, match="Smooth: time_limit_s"):
        hb.Smooth(0.0)
    with pytest.raises(hb.InputError, match="options go with a planner name"):
        problem = _problem()
        hb.solve(problem, hb.make_planner("rrt_connect_native", problem.context), options={"range": 1.0})


def test_a_reused_context_counts_each_plans_own_check_time_and_a_short_path_is_not_shortcut():
    problem = _problem()
    problem.context.planning.is_valid(problem.start)  # earlier checks on the same context
    first = hb.solve(problem, "rrt_connect_native")
    second = hb.solve(problem, "rrt_connect_native")
    assert 0 <= second.check_time_s < problem.context.planning.check_time_s
    assert first.check_time_s + second.check_time_s <= problem.context.planning.check_time_s
    straight = hb.Problem(problem.context, problem.start, problem.start + 0.01, 5.0, 0)  # a direct motion
    solution = hb.solve(straight, "rrt_connect_native", [hb.Smooth(), hb.TimeParametrize()])
    assert len(solution.plan.path) == 2 and solution.smoothing is None and solution.steps[0].time_s == 0.0
    assert solution.record()["trajectory_path"] == solution.plan.path.tolist()


def test_a_planner_made_for_another_context_is_refused():
    problem = _problem()
    other = hb.make_planner("rrt_connect_native", _problem().context)
    with pytest.raises(hb.InputError, match="another context"):
        hb.solve(problem, other)


_FIRST_AND_SECOND = """
import json, time, warnings
warnings.simplefilter("ignore")
import harvestbench as hb
from harvestbench.harvest import CycleSettings, ROW_ROBOT, generate_row, prepare_pick

out = {}
problem = hb.Problem.of_scenario(hb.load_scenario("harvest_approach"), "fast", 300.0, 1)
for planner in ("rrt_connect", "rrt_connect_native"):
    for k in range(2):
        s = hb.solve(problem, planner, [hb.Simplify(0.5), hb.TimeParametrize()])
        out.setdefault(planner + " planning", []).append(s.plan.planning_time_s)
        for step in s.steps:
            out.setdefault(planner + " " + step.name, []).append(step.time_s)
row = generate_row(seed=0)
robot = hb.load_robot(ROW_ROBOT)
for k in range(2):
    out.setdefault("ik", []).append(prepare_pick(robot, row, row.fruits[2], CycleSettings()).ik_time_s)
print(json.dumps(out))
"""


def test_a_stages_first_timing_in_a_fresh_process_is_its_second_within_a_small_factor():
    """One-time costs of a process (importing toppra: 1-3 s, OMPL, loading the compiled kernels) are paid
    before any clock runs (`harvestbench._warm.warm_up`): planning, simplification, the trajectory and the
    pick's IK time the same the first time as the second, within 3x and 50 ms (the cold import alone was
    28x the trajectory's own 40 ms)."""
    import json
    import subprocess
    import sys

    from _limits import subprocess_timeout_s

    done = subprocess.run([sys.executable, "-c", _FIRST_AND_SECOND], capture_output=True, text=True, check=True,
                          timeout=subprocess_timeout_s(120.0))
    timings = json.loads(done.stdout.strip().splitlines()[-1])
    assert {"rrt_connect trajectory", "rrt_connect simplify", "rrt_connect_native planning", "ik"} <= set(timings)
    for stage, (first, second) in timings.items():
        assert first <= 3.0 * second + 0.05, (stage, first, second)
