"""The one planner interface: registry, options, result type, re-validation."""

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.planners import BasePlanner, PlanStatus, SolveOutcome


def test_available_planners_lists_astar_with_its_options():
    planners = hb.available_planners()
    assert "astar" in planners
    assert planners["astar"]["options"]["resolution_deg"] == 5.0
    assert planners["astar"]["options"]["direction"] == "forward"


def test_unknown_planner_and_option_are_errors_that_name_them(planar):
    checker = hb.CollisionChecker(planar, hb.Scene())
    with pytest.raises(hb.PlannerOptionError, match="unknown planner 'rrt_magic'"):
        hb.make_planner("rrt_magic", planar, checker)
    with pytest.raises(hb.PlannerOptionError, match="unknown option.*resoluton_deg"):
        hb.make_planner("astar", planar, checker, resoluton_deg=5.0)
    with pytest.raises(hb.PlannerOptionError, match="direction"):
        hb.make_planner("astar", planar, checker, direction="sideways")


def test_result_fields(planar):
    checker = hb.CollisionChecker(planar, hb.Scene())
    result = hb.make_planner("astar", planar, checker).plan(np.zeros(2), np.array([0.3, 0.2]), seed=7)
    assert isinstance(result, hb.PlanResult) and result.success
    assert result.path.shape[1] == 2 and result.path_length > 0
    assert result.planner == "astar" and result.seed == 7 and result.revalidated is True
    assert isinstance(result.message, str) and result.iterations > 0


class _CornerCutter(BasePlanner):
    """Returns the straight line whatever it hits (to test re-validation)."""

    name = "corner_cutter"

    class Options:
        pass

    def _solve(self, start, goal, deadline, seed):
        return SolveOutcome(PlanStatus.SOLVED, np.array([start, goal]), 1, "straight line")


def test_a_path_that_fails_revalidation_is_never_a_success():
    s = hb.load_scenario("paper_2dof")
    result = _CornerCutter(s.context()).plan(s.start, s.goal)
    assert result.status is PlanStatus.INVALID_PATH and not result.success
    assert result.revalidated is False and "stem" in result.message


def test_bad_configuration_shape_is_an_exception(planar):
    planner = hb.make_planner("astar", planar, hb.CollisionChecker(planar, hb.Scene()))
    with pytest.raises(ValueError, match="2 finite joint values"):
        planner.plan(np.zeros(3), np.zeros(2))
