"""Grid A*: optimal on its grid (against brute-force Dijkstra), complete, faithful to the paper."""

import heapq
import math

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.planners import PlanStatus


def dijkstra_cost(checker, grid, source, target):
    """Brute force over the same grid: every node and orthogonal edge checked with the same checker."""
    valid = {}

    def ok(node):
        if node not in valid:
            valid[node] = checker.is_valid(grid.configuration(node))
        return valid[node]

    dist = {source: 0.0}
    heap = [(0.0, source)]
    while heap:
        d, n = heapq.heappop(heap)
        if n == target:
            return d
        if d > dist[n]:
            continue
        for j in range(grid.dof):
            for step in (-1, 1):
                m = n[:j] + (n[j] + step,) + n[j + 1:]
                if not 0 <= m[j] < grid.shape[j] or not ok(m):
                    continue
                if not checker.is_motion_valid(grid.configuration(n), grid.configuration(m)):
                    continue
                if d + grid.unit < dist.get(m, math.inf):
                    dist[m] = d + grid.unit
                    heapq.heappush(heap, (d + grid.unit, m))
    return None


def random_posts(seed, count=5):
    rng = np.random.default_rng(seed)
    return hb.Scene([hb.Obstacle(f"post_{i}", "post", hb.Box((0.06, 0.06, 1.0)),
                                 hb.pose([*rng.uniform(-0.8, 0.8, 2), 0.0])) for i in range(count)])


@pytest.mark.parametrize("seed", range(6))
def test_astar_cost_equals_dijkstra_on_small_grids(planar, seed):
    checker = hb.CollisionChecker(planar, random_posts(seed), resolution=hb.MotionResolution(0.05))
    rng = np.random.default_rng(100 + seed)
    free = [q for q in planar.random_configurations(200, rng) if checker.is_valid(q)]
    start, goal = free[0], free[1]
    costs = {}
    for direction in ("forward", "backward"):
        planner = hb.make_planner("astar", planar, checker, resolution_deg=20.0, direction=direction)
        result = planner.plan(start, goal, time_limit_s=30.0)
        assert result.status in (PlanStatus.SOLVED, PlanStatus.NO_SOLUTION), result.message
        costs[direction] = result.details.get("cost")
        if result.success:
            grid = planner.grid
            assert result.details["cost"] == pytest.approx(
                dijkstra_cost(checker, grid, result.details["start_node"], result.details["goal_node"]))
    assert (costs["forward"] is None) == (costs["backward"] is None)
    if costs["forward"] is not None:
        assert costs["forward"] == pytest.approx(costs["backward"])


def test_paper_2dof_forward_and_backward_as_in_the_paper():
    s = hb.load_scenario("paper_2dof")
    results = {d: hb.make_planner("astar", s.robot, s.checker(), direction=d).plan(s.start, s.goal)
               for d in ("forward", "backward")}
    fine = s.checker().variant(resolution=s.resolution.finer(10), padding_m=0.0)
    for r in results.values():
        assert r.success and r.revalidated
        assert r.path[0] == pytest.approx(s.start) and r.path[-1] == pytest.approx(s.goal)
        assert fine.is_path_valid(r.path)
        # orthogonal expansion: inner waypoints differ from their neighbours in one joint only
        inner = np.diff(r.path[1:-1], axis=0)
        assert np.all(np.count_nonzero(np.abs(inner) > 1e-12, axis=1) == 1)
        assert r.planning_time_s > 0 and r.states_checked > 0
    assert results["backward"].iterations < results["forward"].iterations
    assert results["forward"].details["cost"] == pytest.approx(results["backward"].details["cost"])


def test_no_path_ends_in_no_solution_with_a_message():
    s = hb.load_scenario("no_path")
    result = hb.make_planner("astar", s.robot, s.checker(), resolution_deg=10.0).plan(s.start, s.goal)
    assert result.status is PlanStatus.NO_SOLUTION
    assert "OPEN is empty" in result.message and str(result.iterations) in result.message
    assert len(result.path) == 0 and result.iterations > 0


def test_start_in_collision_names_the_contact(planar):
    scene = hb.Scene([hb.Obstacle("stem_x", "stem", hb.Box((0.04, 0.04, 1.0)), hb.pose([0.7, 0.0, 0.0]))])
    planner = hb.make_planner("astar", planar, hb.CollisionChecker(planar, scene))
    result = planner.plan(np.zeros(2), np.radians([90, 0]))
    assert result.status is PlanStatus.INVALID_START
    assert "link2" in result.message and "stem_x" in result.message
    result = planner.plan(np.radians([90, 0]), np.zeros(2))
    assert result.status is PlanStatus.INVALID_GOAL and "stem_x" in result.message


def test_time_and_iteration_limits_end_in_timeout():
    s = hb.load_scenario("paper_6dof")
    result = hb.make_planner("astar", s.robot, s.checker(), max_iterations=20).plan(s.start, s.goal)
    assert result.status is PlanStatus.TIMEOUT and result.iterations == 20
    result = hb.make_planner("astar", s.robot, s.checker()).plan(s.start, s.goal, time_limit_s=0.3)
    assert result.status is PlanStatus.TIMEOUT and "time limit" in result.message
    assert result.planning_time_s >= 0.3 and result.iterations > 0


def test_grid_box_bounds_the_search(planar):
    checker = hb.CollisionChecker(planar, hb.Scene())
    planner = hb.make_planner("astar", planar, checker, resolution_deg=10.0,
                              grid_lower=(-0.5, -0.5), grid_upper=(0.5, 0.5))
    assert planner.grid.shape == (6, 6)
    result = planner.plan(np.array([-0.4, -0.4]), np.array([0.4, 0.4]))
    assert result.success
    assert np.all(np.abs(result.path) <= 0.5 + 1e-9)
    with pytest.raises(hb.PlannerOptionError, match="inside the joint limits"):
        hb.make_planner("astar", planar, checker, grid_lower=(-9.0, -0.5), grid_upper=(0.5, 0.5))


def test_evaluated_nodes_are_handed_back(planar):
    s = hb.load_scenario("paper_2dof")
    result = hb.make_planner("astar", s.robot, s.checker()).plan(s.start, s.goal)
    expanded = result.details["expanded"]
    assert expanded.shape == (result.iterations, 2)
    assert len(result.details["rejected"]) > 0
