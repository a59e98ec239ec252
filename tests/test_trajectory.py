"""Time parametrisation: at rest at both ends, within limits, collision-free, never a false success."""

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.planners import path_length
from harvestbench.trajectory import (LIMIT_TOLERANCE, TrajectoryError, TrajectoryStatus, plot_trajectory,
                                     time_parametrize)


@pytest.fixture(scope="module")
def approach():
    return hb.load_scenario("harvest_approach")


def _assert_executable(robot, checker, traj, start, goal):
    assert traj.success, traj.message
    assert traj.positions[0] == pytest.approx(start) and traj.positions[-1] == pytest.approx(goal)
    assert np.abs(traj.velocities[0]).max() < 1e-6 and np.abs(traj.velocities[-1]).max() < 1e-6
    assert traj.max_velocity_fraction <= 1 + LIMIT_TOLERANCE
    assert traj.max_acceleration_fraction <= 1 + LIMIT_TOLERANCE
    assert np.all(np.abs(traj.velocities) <= robot.velocity * (1 + LIMIT_TOLERANCE))
    assert np.all(traj.positions >= robot.lower - 1e-9) and np.all(traj.positions <= robot.upper + 1e-9)
    assert traj.collision_free is True
    assert checker.variant(resolution=checker.resolution.finer(5), padding_m=0.0).is_path_valid(traj.positions)
    assert np.all(np.diff(traj.times) > 0) and traj.duration == pytest.approx(traj.times[-1])


@pytest.mark.parametrize("planner", ["rrt_connect", "prm", "bit_star"])
def test_trajectory_from_each_planner_on_the_approach(approach, planner):
    checker = approach.checker()
    result = hb.make_planner(planner, approach.robot, checker).plan(approach.start, approach.goal, seed=2)
    assert result.success
    traj = time_parametrize(approach.robot, result.path, checker)
    _assert_executable(approach.robot, checker, traj, approach.start, approach.goal)
    assert traj.method == "toppra_spline"


def test_trajectory_from_the_astar_grid_path():
    s = hb.load_scenario("paper_2dof")
    checker = s.checker()
    result = hb.make_planner("astar", s.robot, checker).plan(s.start, s.goal)
    traj = time_parametrize(s.robot, result.path, checker)
    _assert_executable(s.robot, checker, traj, s.start, s.goal)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_smoothing_never_lengthens_or_invalidates(seed):
    s = hb.load_scenario("paper_2dof")
    checker = s.checker()
    solution = hb.solve(hb.Problem(hb.PlanningContext.from_checker(checker), s.start, s.goal, seed=seed), "astar",
                        [hb.Smooth(0.3), hb.TimeParametrize()])
    result, traj = solution.plan, solution.trajectory
    assert np.array_equal(traj.path, solution.smoothing.path) and solution.smoothing.revalidated
    assert path_length(traj.path) <= result.path_length + 1e-9
    assert checker.variant(resolution=checker.resolution.finer(8), padding_m=0.0).is_path_valid(traj.path)
    _assert_executable(s.robot, checker, traj, s.start, s.goal)
    plain = time_parametrize(s.robot, result.path, checker)
    assert traj.duration <= plain.duration + 1e-6


def test_slower_retreat_scales_the_limits():
    s = hb.load_scenario("paper_2dof")
    path = np.array([s.start, s.start + [0.3, -0.2]])
    fast = time_parametrize(s.robot, path)
    slow = time_parametrize(s.robot, path, velocity_scale=0.5, acceleration_scale=0.5)
    assert slow.duration > fast.duration
    assert np.all(np.abs(slow.velocities) <= 0.5 * s.robot.velocity * (1 + LIMIT_TOLERANCE))
    assert fast.collision_free is None  # no checker given


def test_degenerate_paths(planar):
    q = np.array([0.2, -0.4])
    checker = hb.CollisionChecker(planar, hb.Scene())
    single = time_parametrize(planar, np.array([q, q, q]), checker)  # zero length
    assert single.success and single.duration == 0.0 and single.method == "rest"
    assert single.sample(1.0)[0] == pytest.approx(q)
    two = time_parametrize(planar, np.array([q, q + 0.5]), checker)
    assert two.success and two.duration > 0
    repeated = time_parametrize(planar, np.array([q, q, q + 0.5, q + 0.5, q + [0.5, 0.0]]), checker)
    assert repeated.success and len(repeated.path) == 3
    qt, qdt, _ = repeated.sample(repeated.duration / 2)
    assert qt.shape == (2,) and qdt.shape == (2,)
    with pytest.raises(TrajectoryError, match="shape"):
        time_parametrize(planar, np.zeros((3, 5)))
    with pytest.raises(TrajectoryError, match="NaN"):
        time_parametrize(planar, np.array([q, [np.nan, 0.0]]))
    with pytest.raises(TrajectoryError, match="velocity_scale"):
        time_parametrize(planar, np.array([q, q + 0.1]), velocity_scale=1.5)


def test_polyline_method_follows_the_path_exactly(planar):
    path = np.array([[0.0, 0.0], [0.5, 0.0], [0.5, 0.5]])
    traj = time_parametrize(planar, path, method="polyline")
    assert traj.success and traj.method == "polyline"
    corner_time = traj.times[np.argmin(np.linalg.norm(traj.positions - path[1], axis=1))]
    q, qd, _ = traj.sample(corner_time)
    assert q == pytest.approx(path[1], abs=1e-3) and np.abs(qd).max() < 0.05  # stops at the corner
    on_polyline = [min(abs(p[1]) if p[0] < 0.5 - 1e-9 else abs(p[0] - 0.5), 1.0) for p in traj.positions]
    assert max(on_polyline) < 1e-9


def test_a_colliding_path_is_never_a_success():
    s = hb.load_scenario("paper_2dof")
    checker = s.checker()
    traj = time_parametrize(s.robot, np.array([s.start, s.goal]), checker)  # the straight line hits a stem
    assert traj.status is TrajectoryStatus.COLLISION and not traj.success
    assert traj.collision_free is False


def test_trajectory_figure(tmp_path, planar):
    traj = time_parametrize(planar, np.array([[0.0, 0.0], [0.5, 0.3]]))
    out = plot_trajectory(planar, traj, tmp_path / "traj.png")
    assert out.read_bytes()[:4] == b"\x89PNG"
