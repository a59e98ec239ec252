"""The compiled planners: RRT-Connect end to end, and grid A* against the Python reference and Dijkstra."""

import heapq
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import harvestbench as hb
from _limits import subprocess_timeout_s
from harvestbench import InputError

SOLVABLE = ["paper_2dof", "paper_6dof", "harvest_approach", "harvest_retreat", "panda_shelf", "cans_top_grasp"]


# --------------------------------------------------------------------------- rrt_connect_native
@pytest.mark.parametrize("name", SOLVABLE)
def test_native_rrt_connect_solves_with_paths_that_pass_the_fine_recheck(name):
    s = hb.load_scenario(name)
    ctx = s.context()
    planner = hb.make_planner("rrt_connect_native", ctx)
    for seed in range(3):
        r = planner.plan(s.start, s.goal, time_limit_s=10, seed=seed)
        assert r.status is hb.PlanStatus.SOLVED, r.message
        assert r.revalidated and np.allclose(r.path[0], s.start) and np.allclose(r.path[-1], s.goal)
        assert ctx.validate_path(r.path, s.start, s.goal).valid
        assert r.states_checked > 0 and (r.iterations >= 1 or r.details["direct"])  # direct: start -> goal is free


@pytest.mark.slow
def test_native_rrt_connect_has_the_outcome_class_of_ompl_rrt_connect():
    for name in SOLVABLE + ["no_path"]:
        s = hb.load_scenario(name)
        ctx = s.context()
        limit = 0.5 if name == "no_path" else 10.0
        outcomes = {hb.make_planner(p, ctx).plan(s.start, s.goal, time_limit_s=limit, seed=1).status
                    for p in ("rrt_connect", "rrt_connect_native")}
        assert len(outcomes) == 1, (name, outcomes)


def test_native_rrt_connect_times_out_where_no_path_exists():
    s = hb.load_scenario("no_path")
    planner = hb.make_planner("rrt_connect_native", s.context(), max_iterations=3000)
    r = planner.plan(s.start, s.goal, time_limit_s=60, seed=0)
    assert r.status is hb.PlanStatus.TIMEOUT and len(r.path) == 0
    assert r.iterations == 3000 and "iteration limit" in r.message
    r = hb.make_planner("rrt_connect_native", s.context()).plan(s.start, s.goal, time_limit_s=0.2, seed=0)
    assert r.status is hb.PlanStatus.TIMEOUT and "time limit" in r.message and r.planning_time_s >= 0.2


def _native_paths(name: str, seeds) -> list[list[list[float]]]:
    s = hb.load_scenario(name)
    planner = hb.make_planner("rrt_connect_native", s.context())
    return [planner.plan(s.start, s.goal, time_limit_s=10, seed=seed).path.tolist() for seed in seeds]


@pytest.mark.slow
def test_native_rrt_connect_is_reproducible_from_its_seed_in_any_process():
    here = _native_paths("harvest_approach", [0, 1, 2, 0])
    assert here[0] == here[3] and here[0] != here[1] != here[2]
    code = ("import json, sys; sys.path.insert(0, %r); from test_native_planners import _native_paths; "
            "print(json.dumps(_native_paths('harvest_approach', [2, 1, 0])))") % str(__import__('pathlib').Path(__file__).parent)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         timeout=subprocess_timeout_s()).stdout
    import json
    assert json.loads(out.strip().splitlines()[-1]) == here[2::-1]


_NO_FIRST_USE_IN_PLAN = """
import sys
import numba, numpy as np
import harvestbench as hb
from harvestbench.benchmark._mbm import load_mbm

def compiled():
    found = {}
    for name, module in list(sys.modules.items()):
        if name.startswith("harvestbench"):
            for attr, value in vars(module).items():
                if isinstance(value, numba.core.registry.CPUDispatcher):
                    found[f"{name}.{attr}"] = len(value.signatures)
    return found

s = load_mbm(1)["box_panda"][0].scenario
context = s.context(backend="fast")
context.validation
planner = hb.make_planner(sys.argv[1], context)
before = compiled()
result = planner.plan(s.start, s.goal, time_limit_s=float(sys.argv[2]), seed=3)
after = compiled()
print(result.status.value, sorted(k for k in after if after[k] != before.get(k, 0)))
"""


@pytest.mark.slow
@pytest.mark.parametrize("name, limit_s", [("rrt_connect_native", 5.0), ("rrt_connect_portfolio", 5.0),
                                           ("astar_native", 0.5)])
def test_a_compiled_planner_compiles_or_loads_nothing_inside_plan(name, limit_s):
    """Loading a compiled function from numba's cache costs milliseconds, compiling it seconds: a
    planner does it when it is made, never inside the timed `plan` (in a fresh process, as a benchmark
    trial runs; a function first used inside `plan` once made every trial's median 7 ms instead of 0.6)."""
    out = subprocess.run([sys.executable, "-c", _NO_FIRST_USE_IN_PLAN, name, str(limit_s)], capture_output=True,
                         text=True, check=True, timeout=subprocess_timeout_s()).stdout.split(None, 1)
    assert out[1].strip() == "[]", out


_STALE_CACHE = """
import os, sys
from pathlib import Path
stale = Path(sys.argv[1])
stale.write_bytes(b"")
os.utime(stale, (0, 0))  # older than every collision kernel: stale by `drop_stale_cache`'s measure
import harvestbench as hb
import harvestbench.planners
kept_at_import = stale.exists()
s = hb.load_scenario("paper_2dof")
hb.make_planner("rrt_connect_native", s.context())
print(kept_at_import, stale.exists())
"""


@pytest.mark.slow
def test_a_stale_compiled_planner_cache_goes_before_its_first_compile_not_at_import():
    cache = Path(hb.planners.__file__).parent / "__pycache__"
    cache.mkdir(exist_ok=True)
    stale = cache / "_native_rrt.test_stale-0.py311.nbi"
    try:
        out = subprocess.run([sys.executable, "-c", _STALE_CACHE, str(stale)], capture_output=True, text=True,
                             check=True, timeout=subprocess_timeout_s()).stdout.split()
    finally:
        stale.unlink(missing_ok=True)
    assert out == ["True", "False"]


def test_native_planners_refuse_the_python_fcl_backend():
    s = hb.load_scenario("paper_2dof")
    for name in ("rrt_connect_native", "astar_native"):
        with pytest.raises(InputError, match="fast backend"):
            hb.make_planner(name, s.context(backend="fcl"))


def test_native_rrt_connect_options_are_checked():
    s = hb.load_scenario("paper_2dof")
    for bad in ({"range": 0}, {"range": float("nan")}, {"max_iterations": 0}, {"max_iterations": 1.5}):
        with pytest.raises(Exception, match="range|max_iterations"):
            hb.make_planner("rrt_connect_native", s.context(), **bad)
    assert hb.make_planner("rrt_connect_native", s.context(), range=0.3).range == 0.3


# --------------------------------------------------------------------------- astar_native
def _compare(ctx, start, goal, **options):
    a = hb.make_planner("astar", ctx, **options).plan(start, goal, time_limit_s=120)
    b = hb.make_planner("astar_native", ctx, **options).plan(start, goal, time_limit_s=120)
    assert a.status == b.status, (a.message, b.message)
    assert a.iterations == b.iterations and a.states_checked == b.states_checked
    assert a.details.get("cost") == b.details.get("cost")
    assert np.array_equal(a.path, b.path)
    if options.get("record_nodes", True):
        for key in ("expanded", "rejected"):
            assert np.array_equal(a.details[key], b.details[key]), key
    return a, b


@pytest.mark.parametrize("direction", ["forward", "backward"])
def test_compiled_astar_is_the_python_astar_step_for_step_on_figure_7(direction):
    s = hb.load_scenario("paper_2dof")
    a, b = _compare(s.context(), s.start, s.goal, direction=direction)
    assert b.iterations == {"forward": 149, "backward": 107}[direction]
    assert b.states_checked == {"forward": 1702, "backward": 1321}[direction]
    assert b.details["faithful"] and b.revalidated


def _random_problem(seed: int):
    """A small random problem: even seeds the 2-DOF arm among 5 random boxes on a 12 deg grid over
    its whole joint space (900 nodes); odd seeds the 6-DOF arm with 3 joints free on a 7 x 7 x 7 grid
    of 15 deg around home, among up to 4 boxes that leave start and goal free."""
    rng = np.random.default_rng(seed)
    if seed % 2 == 0:
        robot = hb.load_robot("planar_2r")
        boxes = [hb.Obstacle(f"box{i}", "other", hb.Box(tuple(rng.uniform(0.05, 0.2, 3))),
                             hb.pose(np.r_[rng.uniform(-0.9, 0.9, 2), 0.0], [0, 0, rng.uniform(-1, 1)]))
                 for i in range(5)]
        checker = hb.CollisionChecker(robot, hb.Scene(boxes), resolution=hb.MotionResolution(0.05, 0.01))
        free = [q for q in robot.random_configurations(200, rng) if checker.is_valid(q)]
        return hb.PlanningContext.from_checker(checker), free[0], free[1], dict(resolution_deg=12.0)
    robot = hb.load_robot("rv_e2")
    step = np.radians(15.0)
    lower, upper = robot.home - 1e-3, robot.home + 1e-3
    free = [0, 1, 3]  # waist, shoulder, forearm roll
    lower[free], upper[free] = robot.home[free] - 3 * step, robot.home[free] + 3 * step
    start, goal = robot.home.copy(), robot.home.copy()
    start[free], goal[free] = lower[free] + 1e-3, upper[free] - 1e-3
    boxes = []
    for _ in range(40):
        box = hb.Obstacle(f"box{len(boxes)}", "other", hb.Box(tuple(rng.uniform(0.05, 0.25, 3))),
                          hb.pose(rng.uniform([-0.7, -0.7, 0.0], [0.7, 0.7, 1.0]), rng.uniform(-1, 1, 3)))
        trial = hb.CollisionChecker(robot, hb.Scene(boxes + [box]))
        if trial.is_valid(start) and trial.is_valid(goal):
            boxes.append(box)
        if len(boxes) == 4:
            break
    checker = hb.CollisionChecker(robot, hb.Scene(boxes), resolution=hb.MotionResolution(0.05, 0.01))
    return (hb.PlanningContext.from_checker(checker), start, goal,
            dict(resolution_deg=15.0, grid_lower=tuple(lower), grid_upper=tuple(upper)))


@pytest.mark.parametrize("seed", range(8))
def test_compiled_astar_matches_python_astar_on_small_random_problems(seed):
    ctx, start, goal, grid = _random_problem(seed)
    for direction in ("forward", "backward"):
        _compare(ctx, start, goal, direction=direction, **grid)


def _dijkstra_cost(planner, start_node, goal_node) -> float:
    """The optimal grid cost by Dijkstra over the grid's nodes and edges, checked one by one."""
    grid, checker = planner.grid, planner.checker
    dist, heap, done = {start_node: 0.0}, [(0.0, start_node)], set()
    while heap:
        d, n = heapq.heappop(heap)
        if n in done:
            continue
        done.add(n)
        if n == goal_node:
            return d
        q = grid.configuration(n)
        for m in grid.successors(n):
            p = grid.configuration(m)
            if m not in done and checker.is_valid(p) and checker.is_motion_valid(q, p) and d + grid.unit < dist.get(m, np.inf):
                dist[m] = d + grid.unit
                heapq.heappush(heap, (dist[m], m))
    return np.inf


@pytest.mark.parametrize("seed", range(4))
def test_compiled_astar_options_against_dijkstra(seed):
    """Faithful, Manhattan and bidirectional A* find the optimal grid cost; weighted A* stays within
    its bound."""
    ctx, start, goal, grid = _random_problem(seed + 10)
    reference = hb.make_planner("astar_native", ctx, **grid)
    first = reference.plan(start, goal, time_limit_s=120)
    if first.status is hb.PlanStatus.NO_SOLUTION:
        optimum = np.inf
    else:
        optimum = _dijkstra_cost(reference, first.details["start_node"], first.details["goal_node"])
    for options in ({}, {"heuristic": "manhattan"}, {"bidirectional": True}, {"bidirectional": True, "heuristic": "manhattan"},
                    {"weight": 3.0}):
        r = hb.make_planner("astar_native", ctx, **grid, **options).plan(start, goal, time_limit_s=120)
        if optimum == np.inf:
            assert r.status is hb.PlanStatus.NO_SOLUTION, options
            continue
        assert r.status is hb.PlanStatus.SOLVED and r.revalidated, (options, r.message)
        bound = options.get("weight", 1.0)
        assert optimum - 1e-9 <= r.details["cost"] <= bound * optimum + 1e-9, (options, r.details["cost"], optimum)
        assert r.details["faithful"] == (options == {})


def test_compiled_astar_says_no_solution_where_none_exists():
    s = hb.load_scenario("no_path")
    for options in ({}, {"bidirectional": True}, {"heuristic": "manhattan"}):
        r = hb.make_planner("astar_native", s.context(), resolution_deg=10.0, **options).plan(
            s.start, s.goal, time_limit_s=60)
        assert r.status is hb.PlanStatus.NO_SOLUTION, (options, r.message)


def test_manhattan_astar_solves_the_six_and_seven_dof_problems_optimally_in_few_iterations():
    """The Manhattan distance is the exact cost-to-go of an orthogonal grid without obstacles: the
    paper's 6-DOF example and the 7-DOF approach need fewer than 1,000 expansions (not time-bound)."""
    for name in ("paper_6dof", "harvest_approach"):
        s = hb.load_scenario(name)
        r = hb.make_planner("astar_native", s.context(), heuristic="manhattan", max_iterations=1000,
                            record_nodes=False).plan(s.start, s.goal, time_limit_s=120)
        assert r.status is hb.PlanStatus.SOLVED and r.revalidated, r.message
        assert r.details["cost_bound"] == 1.0 and not r.details["faithful"]


def test_compiled_astar_options_are_checked():
    s = hb.load_scenario("paper_2dof")
    for bad in ({"heuristic": "octile"}, {"weight": 0.5}, {"weight": float("inf")}, {"bidirectional": "yes"}):
        with pytest.raises(Exception, match="heuristic|weight|bidirectional"):
            hb.make_planner("astar_native", s.context(), **bad)


def test_example2_shows_the_paper_s_astar_and_the_improved_ones_side_by_side():
    from harvestbench._paper_examples import EXAMPLE2_VARIANTS, example2_variants

    beyond = [v for v in EXAMPLE2_VARIANTS if v[0].startswith("beyond the paper") and "weighted" not in v[0]]
    rows = example2_variants(time_limit_s=30.0, variants=beyond)
    assert [label for label, _ in rows] == [v[0] for v in beyond]
    costs = {r.details["cost"] for _, r in rows if r.success}
    assert len(rows) == 2 and all(r.success for _, r in rows) and len(costs) == 1


@pytest.mark.parametrize("name", ["harvest_approach", "panda_shelf"])
def test_native_shortcuts_shorten_paths_that_stay_valid_and_repeat_from_the_seed(name):
    s = hb.load_scenario(name)
    ctx = s.context()
    r = hb.make_planner("rrt_connect_native", ctx).plan(s.start, s.goal, time_limit_s=10, seed=4)
    first = hb.simplify_path(ctx, r.path, seed=1, method="native")
    again = hb.simplify_path(ctx, r.path, seed=1, method="native")
    assert first.revalidated and first.length <= first.raw_length and np.array_equal(first.path, again.path)
    assert np.array_equal(first.path[0], r.path[0]) and np.array_equal(first.path[-1], r.path[-1])
    assert ctx.validate_path(first.path, s.start, s.goal).valid and first.states_checked > 0
    with pytest.raises(InputError, match="fast backend"):
        hb.simplify_path(s.context(backend="fcl"), r.path, method="native")


def test_native_planner_edge_cases():
    """Trees that must grow (a tiny range on the Panda shelf) give the path of big trees; bidirectional
    A* from a node to itself costs nothing; an obstacle cannot be a mesh."""
    s = hb.load_scenario("panda_shelf")
    from harvestbench.planners import _native_rrt

    planner = hb.make_planner("rrt_connect_native", s.context(), range=0.3)
    small = planner.plan(s.start, s.goal, time_limit_s=30, seed=1)
    default = _native_rrt.INITIAL_NODES
    try:
        _native_rrt.INITIAL_NODES = 8
        grown = planner.plan(s.start, s.goal, time_limit_s=30, seed=1)
    finally:
        _native_rrt.INITIAL_NODES = default
    assert small.success and np.array_equal(small.path, grown.path) and small.iterations == grown.iterations
    p2 = hb.load_scenario("paper_2dof")
    r = hb.make_planner("astar_native", p2.context(), bidirectional=True).plan(p2.start, p2.start)
    assert r.success and r.details["cost"] == 0.0
    mesh = hb.Mesh([[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0]], [[0, 1, 2]])
    with pytest.raises(InputError, match="meshes only as robot links"):
        hb.Obstacle("m", "other", mesh)


def test_compiled_astar_reports_the_time_its_kernel_took():
    s = hb.load_scenario("paper_2dof")
    result = hb.make_planner("astar_native", s.context(backend="fast")).plan(s.start, s.goal, time_limit_s=5.0)
    assert result.success and 0.0 < result.details["kernel_time_s"] <= result.planning_time_s
