"""The pick cycle on what the vehicle's camera sees (issue 29): fruits localised from the cloud, the
crop as the cloud's boxes, the legs moved in the true row; and the row generator's fruit-zone leaves."""

import dataclasses

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.harvest import CycleSettings, Fruit, generate_row, simulate_row
from harvestbench.harvest._seen import (GRASP_CAPTURE_ALONG_M, MIN_FRUIT_RETURNS, check_in_truth, grasp_error,
                                        localise_fruit, perceive_row, truth_table, vehicle_camera)
from harvestbench.perception import KNOWN_KINDS, DepthCamera, DepthNoise

#: a short row with a fruit behind its stem and an easy one (seed 5, 1.6 m: 2 fruits, 2 stops)
ROW_SEED, ROW_LENGTH_M = 5, 1.6


@pytest.fixture(scope="module")
def robot():
    return hb.load_robot("rv_e2_slide")


@pytest.fixture(scope="module")
def row():
    return generate_row(ROW_SEED, length_m=ROW_LENGTH_M)


@pytest.mark.parametrize("sigma, across_mm, along_mm", [(0.0, 2.0, 2.0), (0.005, 6.0, 8.0)])
def test_a_hanging_fruit_is_localised_from_the_returns_of_its_visible_half(sigma, across_mm, along_mm):
    truth = Fruit("f", np.array([0.1, 0.6, 1.3]), length=0.3, diameter=0.045)
    camera = DepthCamera.looking_at([-0.5, -0.2, 1.9], truth.centre, width_px=320, height_px=240, fov_deg=60)
    image = camera.capture(hb.Scene([truth.obstacle()]), DepthNoise(sigma, seed=3) if sigma else None)
    estimate = localise_fruit("f", image.points(), camera.pose[:3, 3])
    across, along = grasp_error(estimate, truth)
    assert across < across_mm / 1000 and along < along_mm / 1000
    assert abs(estimate.diameter - truth.diameter) < 0.01


def test_a_perceived_row_keeps_the_known_obstacles_and_sees_the_crop(row):
    seen = perceive_row(row)
    assert set(seen.views) == {item.stop for item in row.fruits}
    for stop, view in seen.views.items():
        truth, scene = row.scene_at(stop), seen.scene_at(stop)
        known = {o.name: o for o in truth if o.kind in KNOWN_KINDS}
        assert {o.name for o in scene if o.kind in KNOWN_KINDS} == set(known)
        for o in scene:
            if o.name in known:
                assert np.array_equal(o.pose, known[o.name].pose) and o.shape == known[o.name].shape
        assert not any(o.kind in ("stem", "leaf") for o in scene)  # the crop only as seen
        assert sum(o.name.startswith("seen/") for o in scene) > 10 and len(view.points) > 1000
        # every return of the crop lies in a box of the cloud (its point's ball included)
        boxes = [o for o in scene if o.name.startswith("seen/")]
        lo = np.array([o.pose[:3, 3] - np.asarray(o.shape.size) / 2 for o in boxes])
        hi = np.array([o.pose[:3, 3] + np.asarray(o.shape.size) / 2 for o in boxes])
        inside = np.any(np.all((view.points[:, None] >= lo - 1e-9) & (view.points[:, None] <= hi + 1e-9), axis=2),
                        axis=1)
        assert inside.all()
        camera = vehicle_camera(row, stop)
        image = camera.capture(truth)
        for name, returns in view.missed.items():
            assert returns < MIN_FRUIT_RETURNS
        for name, fruit in view.fruits.items():
            true = next(o for o in truth if o.name == name)
            assert np.count_nonzero(image.hits == list(truth).index(true)) >= MIN_FRUIT_RETURNS
    detected = {item.fruit.name for item in seen.fruits}
    assert detected | {item.fruit.name for item in seen.missed} == {item.fruit.name for item in row.fruits}
    for item in seen.fruits:  # no noise: each estimate within a few millimetres of its fruit
        true = next(i.fruit for i in row.fruits if i.fruit.name == item.fruit.name)
        assert max(grasp_error(item.fruit, true)) < 0.005


def test_a_row_planned_without_seeing_its_stems_collides_in_truth_and_with_them_does_not(row, robot):
    seen = perceive_row(row, DepthNoise(0.005, seed=0))
    truths = check_in_truth(simulate_row(robot, seen, CycleSettings()), robot)
    assert [t.outcome for t in truths] == ["harvested"] * len(row.fruits)
    blind = {stop: dataclasses.replace(view, obstacles=tuple(o for o in view.obstacles if o.kind == "fruit"))
             for stop, view in seen.views.items()}
    result = simulate_row(robot, dataclasses.replace(seen, views=blind), CycleSettings())
    assert all(p.success for p in result.picks)  # planned, on a scene without the stems ...
    truths = check_in_truth(result, robot)
    assert any(t.outcome == "collides in truth" and "stem" in t.first_contact for t in truths)  # ... they hit one
    table = truth_table(result, truths)
    assert len(table) == len(row.fruits) and set(table["true_outcome"]) <= {"collides in truth", "harvested"}


def test_a_grasp_planned_on_a_fruit_seen_too_low_misses_the_true_fruit(row, robot):
    seen = perceive_row(row)
    item = seen.fruits[-1]
    shifted = dataclasses.replace(item.fruit, peduncle=item.fruit.peduncle - [0.0, 0.0, 2 * GRASP_CAPTURE_ALONG_M])
    views = dict(seen.views)
    view = views[item.stop]
    views[item.stop] = dataclasses.replace(view, obstacles=tuple(shifted.obstacle() if o.name == item.fruit.name else o
                                                                 for o in view.obstacles))
    wrong = dataclasses.replace(seen, fruits=seen.fruits[:-1] + (dataclasses.replace(item, fruit=shifted),), views=views)
    result = simulate_row(robot, wrong, CycleSettings())
    assert result.picks[-1].success
    truth = check_in_truth(result, robot)[-1]
    assert truth.outcome == "grasp misses the fruit" and truth.grasp_error_m[1] == pytest.approx(0.04, abs=0.006)


def test_fruit_zone_leaves_add_to_the_same_row():
    plain, leafy = generate_row(3, length_m=3.2), generate_row(3, length_m=3.2, fruit_zone_leaves=3)
    assert [o.name for o in generate_row(3, length_m=3.2, fruit_zone_leaves=0).crop] == [o.name for o in plain.crop]
    extra = [o for o in leafy.crop if "_zone_" in o.name]
    stems = [o for o in plain.crop if o.kind == "stem"]
    assert len(extra) == 3 * len(stems) and all(o.kind == "leaf" for o in extra)
    assert [o.name for o in leafy.crop if "_zone_" not in o.name] == [o.name for o in plain.crop]
    assert [i.fruit.name for i in leafy.fruits] == [i.fruit.name for i in plain.fruits]
    heights = np.array([o.pose[2, 3] for o in extra])
    assert heights.min() >= 0.8 and heights.max() <= 1.7
    with pytest.raises(hb.InputError, match="fruit_zone_leaves"):
        generate_row(3, fruit_zone_leaves=-1)


def test_the_camera_table_has_a_row_per_fruit_noise_and_padding_and_adds_up(robot):
    from harvestbench.harvest._seen import camera_rows, camera_summary

    calls = []
    rows = camera_rows(robot, [ROW_SEED], ROW_LENGTH_M, [0.0, 0.02], [0.0, 0.01], CycleSettings(),
                       progress=lambda i, n: calls.append((i, n)))
    again = camera_rows(robot, [ROW_SEED], ROW_LENGTH_M, [0.0, 0.02], [0.0, 0.01], CycleSettings())
    assert rows.drop(columns=["cycle_time_s"]).equals(again.drop(columns=["cycle_time_s"]))  # seeded: the same
    assert calls[-1] == (4, 4) and len(rows) == 4 * 2  # 2 noises x 2 paddings x 2 fruits
    assert set(map(tuple, rows[["noise_at_1m_m", "padding_m"]].drop_duplicates().values)) == \
        {(0.0, 0.0), (0.0, 0.01), (0.02, 0.0), (0.02, 0.01)}
    table = camera_summary(rows)
    assert len(table) == 4 and (table["fruits"] == 2).all()
    assert (table["truly_harvested"] + table["collide_in_truth"] + table["grasps_missed"] == table["planned_harvested"]).all()
    for r in table.itertuples():
        cell = rows[(rows["noise_at_1m_m"] == r.noise_at_1m_m) & (rows["padding_m"] == r.padding_m)]
        assert r.truly_harvested == (cell["true_outcome"] == "harvested").sum()
        if r.planned_harvested:
            assert r.collision_rate_low <= r.collision_rate <= r.collision_rate_high
        else:  # nothing planned: no rate
            assert np.isnan(r.collision_rate) and np.isnan(r.median_cycle_s)


def test_looking_again_after_the_cut_sees_the_stem_the_fruit_hid(robot):
    """Row 1's fruit_3 hides a stretch of its stem from the vehicle's camera: the retreat planned on the
    view before the cut touches that stem in the true row; planned on the camera's second look, after
    the cut, it does not."""
    row = generate_row(1, length_m=3.2)
    outcomes = {}
    for again in (False, True):
        seen = perceive_row(row, look_after_cut=again)
        only = dataclasses.replace(seen, fruits=tuple(i for i in seen.fruits if i.fruit.name == "fruit_3"))
        result = simulate_row(robot, only, CycleSettings(seed=1))
        assert result.picks[0].success
        outcomes[again] = check_in_truth(result, robot)[0]
        if again:
            assert (1, "fruit_3") in only.after_cut and only.scene_after_cut(1, "fruit_3") is not None
    assert outcomes[False].outcome == "collides in truth" and "retreat" in outcomes[False].first_contact
    assert "stem" in outcomes[False].first_contact
    assert outcomes[True].outcome == "harvested"


def test_the_retreat_carries_the_true_fruit_where_the_gripper_closed_on_the_estimate():
    """The gripper closes on the estimate's grasp point: the true fruit (its own size) hangs in it with
    its axis through the tool (the fingers centre it) and its height where it really is."""
    from harvestbench.harvest._fruit import approach_direction
    from harvestbench.harvest._seen import carried_in_truth

    truth = Fruit("f", np.array([0.50, 0.60, 1.30]), length=0.31, diameter=0.046)
    estimate = Fruit("f", np.array([0.503, 0.598, 1.315]), length=0.27, diameter=0.038)
    held = carried_in_truth(estimate, truth, ("gripper",))
    assert held.shape.length == truth.length and held.shape.radius == truth.diameter / 2
    tool = estimate.grasp_pose(approach_direction(0.0))
    centre = (tool @ held.pose)[:3, 3]
    assert np.allclose(centre[:2], estimate.peduncle[:2]) and centre[2] == pytest.approx(truth.centre[2], abs=1e-12)


def test_the_returns_of_a_fruit_too_little_seen_stay_in_the_cloud(row):
    """A fruit with fewer returns than a detector needs is not localised, but what the camera saw of it
    is an obstacle still (the cloud's boxes)."""
    strict = perceive_row(row, min_returns=10**6)  # no fruit is detected
    assert not strict.fruits
    for stop, view in strict.views.items():
        truth = row.scene_at(stop)
        image = vehicle_camera(row, stop).capture(truth)
        fruit_points = image.points(only=np.array([k for k, o in enumerate(truth) if o.kind == "fruit"]))
        assert len(fruit_points) > 0
        boxes = [o for o in strict.scene_at(stop) if o.name.startswith("seen/")]
        lo = np.array([o.pose[:3, 3] - np.asarray(o.shape.size) / 2 for o in boxes])
        hi = np.array([o.pose[:3, 3] + np.asarray(o.shape.size) / 2 for o in boxes])
        inside = np.any(np.all((fruit_points[:, None] >= lo - 1e-9) & (fruit_points[:, None] <= hi + 1e-9), axis=2),
                        axis=1)
        assert inside.all()
