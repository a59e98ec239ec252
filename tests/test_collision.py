"""The shared checker against constructed cases with known answers."""

import numpy as np
import pytest

import harvestbench as hb

CUBE = hb.Box((0.02, 0.02, 0.02))


def _cube_at(y):
    return hb.Scene([hb.Obstacle("cube", "other", CUBE, hb.pose([0.7, y, 0.0]))])


def test_link_just_outside_and_just_inside_a_box(planar):
    # at q = 0 link2 spans x 0.5..0.9 and y -0.02..0.02; the cube's near face is at y - 0.01
    q = np.zeros(2)
    outside = hb.CollisionChecker(planar, _cube_at(0.02 + 0.01 + 0.001))
    inside = hb.CollisionChecker(planar, _cube_at(0.02 + 0.01 - 0.001))
    assert outside.is_valid(q)
    assert outside.clearance(q) == pytest.approx(0.001, abs=1e-6)
    assert not inside.is_valid(q)
    assert inside.contacts(q) == [hb.Contact("link2", "cube", "obstacle")]
    assert inside.clearance(q) == 0.0
    assert "link2 touches obstacle cube" in inside.explain(q)


def test_self_collision_when_the_elbow_folds(rv_e2):
    checker = hb.CollisionChecker(rv_e2, hb.Scene())
    assert checker.is_valid(np.radians([0, 0, 90, 0, 90, 0]))
    folded = np.radians([0, 0, 160, 0, 0, 0])
    assert not checker.is_valid(folded)
    assert hb.Contact("upper_arm", "forearm", "self") in checker.contacts(folded)


def test_adjacent_links_are_never_pairs(rv_e2):
    links = [(rv_e2.geometries[i].link, rv_e2.geometries[j].link) for i, j in rv_e2.self_collision_pairs]
    assert ("upper_arm", "elbow") not in links and ("waist", "upper_arm") not in links
    assert ("upper_arm", "forearm") in links


def _fruit(touch=("flange",)):
    # 300 mm cucumber hanging on from the tool point along the tool axis
    return hb.AttachedObject("cucumber", hb.Cylinder(0.021, 0.30), hb.pose([0, 0, 0.15]), touch_links=touch)


def test_attached_fruit_collides_where_the_bare_gripper_does_not(rv_e2):
    q = np.radians([0, 0, 90, 0, 90, 0])  # tool points down, tool point at z = 0.385
    crate = hb.Scene([hb.Obstacle("crate", "crate", hb.Box((0.1, 0.1, 0.1)), hb.pose([0.27, 0, 0.10]))])
    bare = hb.CollisionChecker(rv_e2, crate)
    carrying = hb.CollisionChecker(rv_e2, crate, attached=_fruit())
    assert bare.is_valid(q)
    assert not carrying.is_valid(q)
    assert carrying.contacts(q) == [hb.Contact("cucumber", "crate", "attached")]


def test_attached_object_checked_against_links_it_may_not_touch(rv_e2):
    q = np.radians([0, 0, 90, 0, 90, 0])
    held = hb.CollisionChecker(rv_e2, hb.Scene(), attached=_fruit())
    assert held.is_valid(q)  # the gripper (link flange) holds it
    loose = hb.CollisionChecker(rv_e2, hb.Scene(), attached=_fruit(touch=()))
    assert not loose.is_valid(q)
    assert hb.Contact("flange", "cucumber", "attached") in loose.contacts(q)


def test_joint_limits_make_a_state_invalid(planar):
    checker = hb.CollisionChecker(planar, hb.Scene())
    q = np.array([0.0, 3.1])
    assert not checker.is_valid(q)
    assert "joint theta2" in checker.explain(q) and "upper limit" in checker.explain(q)


def test_motion_through_an_obstacle_is_invalid(planar):
    checker = hb.CollisionChecker(planar, _cube_at(0.0))
    q1, q2 = np.radians([-30, 0]), np.radians([30, 0])
    assert checker.is_valid(q1) and checker.is_valid(q2)
    assert not checker.is_motion_valid(q1, q2)
    ok, t = checker.last_valid_on_motion(q1, q2)
    assert not ok and 0.3 < t < 0.5
    assert checker.is_motion_valid(q1, np.radians([-30, 40]))


def test_motion_steps_follow_the_resolution(rv_e2_slide):
    checker = hb.CollisionChecker(rv_e2_slide, hb.Scene(), resolution=hb.MotionResolution(0.02, 0.01))
    q = rv_e2_slide.home
    assert checker.motion_steps(q, q) == 1
    dq = np.zeros(7)
    dq[1] = 0.1            # 0.1 rad at 0.02 rad per step
    assert checker.motion_steps(q, q + dq) == 5
    dq[0] = 0.08           # 0.08 m at 0.01 m per step dominates
    assert checker.motion_steps(q, q + dq) == 8


def test_batch_agrees_with_single_checks_and_counts(rv_e2_slide, rng):
    s = hb.load_scenario("harvest_approach")
    checker = s.checker()
    Q = rv_e2_slide.random_configurations(300, rng)
    single = [checker.is_valid(q) for q in Q]
    checker.reset_counters()
    batch = checker.is_valid_batch(Q)
    assert batch.tolist() == single
    assert 0 < batch.sum() < len(Q)
    assert checker.states_checked == 300 and checker.check_time_s > 0


def test_motion_check_counts_every_state(planar):
    checker = hb.CollisionChecker(planar, hb.Scene())
    q1, q2 = np.zeros(2), np.array([0.1, 0.0])
    assert checker.is_motion_valid(q1, q2)
    n = checker.motion_steps(q1, q2)
    assert checker.states_checked == n and checker.motions_checked == 1


def test_path_valid_at_a_finer_resolution(planar):
    checker = hb.CollisionChecker(planar, _cube_at(0.0))
    path = np.radians([[-30, 0], [-30, -90], [30, -90]])
    assert checker.is_path_valid(path)
    assert checker.is_path_valid(path, resolution=checker.resolution.finer(10))
    assert not checker.is_path_valid(np.radians([[-30, 0], [30, 0]]))


def test_scene_rejects_duplicate_names_and_unknown_kinds():
    with pytest.raises(ValueError, match="unique"):
        hb.Scene([hb.Obstacle("a", "stem", CUBE), hb.Obstacle("a", "leaf", CUBE)])
    with pytest.raises(ValueError, match="kind 'tree'"):
        hb.Obstacle("a", "tree", CUBE)


def test_padding_keeps_a_clearance(planar):
    q = np.zeros(2)
    near = _cube_at(0.02 + 0.01 + 0.003)  # 3 mm from link2
    assert hb.CollisionChecker(planar, near).is_valid(q)
    padded = hb.CollisionChecker(planar, near, padding_m=0.005)
    assert not padded.is_valid(q)
    assert padded.variant(padding_m=0.0).is_valid(q)
    assert padded.variant(resolution=hb.MotionResolution(0.001)).padding_m == 0.005
    with pytest.raises(ValueError, match="padding_m"):
        hb.CollisionChecker(planar, near, padding_m=-1.0)


def test_inflated_shapes_contain_the_original():
    from harvestbench._geometry import inflate

    assert inflate(hb.Box((0.1, 0.2, 0.3)), 0.01).size == pytest.approx((0.12, 0.22, 0.32))
    assert inflate(hb.Cylinder(0.1, 1.0), 0.01) == hb.Cylinder(0.11, 1.02)
    assert inflate(hb.Sphere(0.1), 0.01) == hb.Sphere(0.11)
    assert inflate(hb.Capsule(0.1, 0.5), 0.01) == hb.Capsule(0.11, 0.5)
