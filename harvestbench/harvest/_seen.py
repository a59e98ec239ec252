"""The pick cycle on what the vehicle's camera sees: fruits localised from a noisy cloud, the crop as
the cloud's boxes, every leg re-checked in the true row.

At each vehicle stop the camera on the vehicle's mast (the study's wide-angle camera) ray-casts the
true row (`perception.DepthCamera`, seeded `DepthNoise`). The known obstacles (vehicle, rails, crate)
stay exact; the stems and leaves become the cloud's boxes; each fruit the camera returns enough pixels
of is localised from its own noisy points (a detector's labels are taken as given: every pixel knows
the obstacle it hit) and enters the scene as that estimate; a fruit with too few returns (hidden by
stems, leaves or other fruits) is missed for picking, its returns staying in the cloud. The cycle then plans on this perceived row
(`simulate_row`), and `check_in_truth` moves each harvested fruit's legs in the true row: a leg that
touches a true obstacle, or a grasp too far from the true fruit to close on it, is what the camera's
error cost.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._context import PlanningContext
from .._errors import InputError
from .._limits import require
from .._scene import Obstacle, Scene
from ..perception import KNOWN_KINDS, DepthCamera, DepthNoise, PointCloud
from ..perception._perceived import plan_states
from ._cycle import RowResult
from ._fruit import GRASP_BELOW_PEDUNCLE_M, Fruit
from ._row import ROW_OFFSET_M, GreenhouseRow, RowFruit

#: the vehicle's camera in the vehicle frame (the camera box of `VEHICLE_PARTS`, its front face) and the
#: point it looks at (the fruit zone at the stop, on the stem line) [m]
CAMERA_EYE_VEHICLE_M = (-0.62, -0.14, 1.90)
CAMERA_TARGET_VEHICLE_M = (0.0, ROW_OFFSET_M, 1.15)
#: its pixels and horizontal field of view (a wide-angle camera; assumption: the study names none)
CAMERA_PX = (320, 240)
CAMERA_FOV_DEG = 90.0
#: a fruit with fewer returns than this is not detected (assumption: a detector needs about this many)
MIN_FRUIT_RETURNS = 20
#: the estimates a cucumber's size is kept within [m] (the domain's 0.26-0.34 m and 40-50 mm, widened)
FRUIT_LENGTH_RANGE_M = (0.20, 0.40)
FRUIT_DIAMETER_RANGE_M = (0.035, 0.055)
#: the gripper closes on the true fruit where its estimate is within these of it [m] (assumption: the
#: fingers open about 25 mm wider than the fruit; the cut tolerates 20 mm along the stalk)
GRASP_CAPTURE_M = 0.012
GRASP_CAPTURE_ALONG_M = 0.020
#: the outcome in truth of a fruit whose pick the plan gave up (unreachable, colliding, ...)
NOT_PICKED = "not picked"


def vehicle_camera(row: GreenhouseRow, stop: int, px: tuple[int, int] = CAMERA_PX,
                   fov_deg: float = CAMERA_FOV_DEG) -> DepthCamera:
    """The vehicle's camera at `stop`, looking at the fruit zone across the row."""
    T = row.vehicle_pose(stop)
    eye = T[:3, :3] @ np.asarray(CAMERA_EYE_VEHICLE_M) + T[:3, 3]
    target = T[:3, :3] @ np.asarray(CAMERA_TARGET_VEHICLE_M) + T[:3, 3]
    return DepthCamera.looking_at(eye, target, width_px=px[0], height_px=px[1], fov_deg=fov_deg)


def localise_fruit(name: str, points: np.ndarray, eye: np.ndarray) -> Fruit:
    """A hanging fruit estimated from its returns `points` (K, 3) [m] seen from `eye` (3,).

    Its top (the peduncle) at the returns' 95th percentile of height (robust to depth noise: on three
    6.4 m rows the highest return is 8.5 / 17.9 / 39.1 mm off the true top at 5 / 10 / 20 mm noise at
    1 m, the 95th percentile 3.3 / 5.2 / 7.9 mm, medians); its length and diameter the 5th-95th
    percentile spans of height and of the across-view coordinate divided by 0.9 (the pixels sample the
    fruit's outline about evenly, so the span holds 90 % of it; on four 6.4 m rows, medians +7.5 mm
    and -1.0 mm at 0 mm noise, +23.6 and -1.1 mm at 20 mm: the span over 0.9 errs long, the safe side
    for an obstacle and a load), within the cucumber's ranges; its axis behind the visible surface's
    centroid by pi / 4 of the radius (the mean depth of a cylinder's visible half as a camera samples
    it)."""
    points = np.asarray(points, dtype=float)
    centroid = points.mean(axis=0)
    view = centroid[:2] - np.asarray(eye, dtype=float)[:2]
    view /= max(np.linalg.norm(view), 1e-9)
    across = np.array([-view[1], view[0]])
    width = np.subtract(*np.percentile(points[:, :2] @ across, [95, 5])) / 0.9
    diameter = float(np.clip(width, *FRUIT_DIAMETER_RANGE_M))
    axis_xy = centroid[:2] + view * (np.pi / 4) * diameter / 2
    bottom, top = (float(v) for v in np.percentile(points[:, 2], [5, 95]))
    length = float(np.clip((top - bottom) / 0.9, *FRUIT_LENGTH_RANGE_M))
    return Fruit(name, np.array([axis_xy[0], axis_xy[1], top]), length=round(length, 4), diameter=round(diameter, 4))


@dataclass(frozen=True, eq=False)
class StopView:
    """What the camera saw at one stop: the crop's boxes, the fruits localised and the ones missed
    ({name: returns}), and the cloud's points (N, 3) [m]."""

    obstacles: tuple[Obstacle, ...]
    fruits: dict[str, Fruit]
    missed: dict[str, int]
    points: np.ndarray


@dataclass(frozen=True, eq=False)
class PerceivedRow(GreenhouseRow):
    """A row as the vehicle's camera saw it at each stop (`views`), with the true row kept (`truth`):
    `fruits` are the detected fruits as localised, each at its true fruit's stop; `scene_at(stop)` is
    the known obstacles and what the camera saw at that stop."""

    truth: GreenhouseRow | None = None
    views: dict[int, StopView] = field(default_factory=dict)
    settings: dict[str, Any] = field(default_factory=dict)
    #: with `look_after_cut`, each stop's view again once a fruit is cut ({(stop, fruit): StopView}, filled
    #: as the cycle asks for them)
    after_cut: dict[tuple[int, str], StopView] = field(default_factory=dict)

    def scene_at(self, stop: int, without: tuple[str, ...] = ()) -> Scene:
        return self._scene(stop, self.views[stop], without)

    def _scene(self, stop: int, view: StopView, without: tuple[str, ...] = ()) -> Scene:
        known = [o for o in super().scene_at(stop) if o.kind in KNOWN_KINDS]  # the crop's rails, the vehicle
        return Scene(known + [o for o in view.obstacles if o.name not in without])

    def scene_after_cut(self, stop: int, fruit: str) -> Scene | None:
        """With `settings['look_after_cut']`: the camera's view at `stop` once `fruit` is cut (the true
        row without that fruit: what it hid is seen now; fruits cut before it stay, as the cycle keeps
        them), for the retreat and the way home; else None (the view before the cut, without the
        fruit). The second look's time is not charged to the cycle."""
        if not self.settings.get("look_after_cut"):
            return None
        if (stop, fruit) not in self.after_cut:
            k = next(i for i, item in enumerate(self.truth.fruits) if item.fruit.name == fruit)
            self.after_cut[(stop, fruit)] = _view(self.truth, stop, self.settings, seed_offset=1000 * (k + 1),
                                                  without=(fruit,))
        return self._scene(stop, self.after_cut[(stop, fruit)])

    @property
    def missed(self) -> list[RowFruit]:
        """The true row's fruits that were not detected at the stop that serves them."""
        if self.truth is None:
            return []
        found = {item.fruit.name for item in self.fruits}
        return [item for item in self.truth.fruits if item.fruit.name not in found]


def perceive_row(row: GreenhouseRow, noise: DepthNoise | None = None, padding_m: float = 0.0,
                 point_radius_m: float = 0.005, voxel_m: float = 0.02, px: tuple[int, int] = CAMERA_PX,
                 fov_deg: float = CAMERA_FOV_DEG, min_returns: int = MIN_FRUIT_RETURNS,
                 look_after_cut: bool = False) -> PerceivedRow:
    """`row` as the vehicle's camera sees it at each stop that serves a fruit (`vehicle_camera`; each
    stop's noise seeded by `noise.seed` and the stop): each fruit with at least `min_returns` returns
    localised (`localise_fruit`) and an obstacle as estimated (the stop's own ones to pick), every other
    return of the crop (stems, leaves, fruits too little seen to localise) a cloud's boxes grown by
    `padding_m` [m] (on top of the cycle's own padding).
    `look_after_cut`: the camera looks again once a fruit is cut, and the retreat and the way home are
    planned on that view (`PerceivedRow.scene_after_cut`)."""
    require("perceive_row: padding_m", padding_m, 0.0, 0.5, unit="m")
    require("perceive_row: min_returns", min_returns, 1, 10**6, integer=True)
    settings = {"noise_at_1m_m": 0.0 if noise is None else noise.sigma_at_1m_m, "padding_m": padding_m,
                "dropout": 0.0 if noise is None else noise.dropout, "noise_seed": None if noise is None else noise.seed,
                "exponent": 2.0 if noise is None else noise.exponent, "point_radius_m": point_radius_m,
                "camera_px": list(px), "fov_deg": fov_deg, "min_returns": min_returns, "voxel_m": voxel_m,
                "look_after_cut": bool(look_after_cut)}
    views: dict[int, StopView] = {}
    items: list[RowFruit] = []
    for stop in sorted({item.stop for item in row.fruits}):
        views[stop] = view = _view(row, stop, settings)
        items += [RowFruit(view.fruits[item.fruit.name], item.category, stop) for item in row.fruits
                  if item.stop == stop and item.fruit.name in view.fruits]
    return PerceivedRow(row.seed, row.length_m, row.crop, tuple(items), row.stops, row.parameters, truth=row,
                        views=views, settings=settings)


def _view(row: GreenhouseRow, stop: int, settings: dict[str, Any], seed_offset: int = 0,
          without: tuple[str, ...] = ()) -> StopView:
    """What the vehicle's camera sees of the true `row` (less the obstacles named in `without`) at `stop`
    with `perceive_row`'s `settings`, its noise seeded by (the noise seed, stop, `seed_offset`) mixed
    (`numpy.random.SeedSequence`: rows seeded 0, 1, ... share no stop's noise)."""
    truth = row.scene_at(stop, without=without)
    camera = vehicle_camera(row, stop, tuple(settings["camera_px"]), settings["fov_deg"])
    noise = None
    if settings["noise_seed"] is not None:
        mixed = int(np.random.SeedSequence([settings["noise_seed"], stop, seed_offset]).generate_state(1)[0])
        noise = DepthNoise(settings["noise_at_1m_m"], settings["exponent"], settings["dropout"], mixed)
    image = camera.capture(truth, noise)
    names = np.array([o.name for o in truth])
    kinds = np.array([o.kind for o in truth])
    hit = image.hits[image.hits >= 0]
    counts = dict(zip(*np.unique(names[hit], return_counts=True))) if len(hit) else {}
    fruits, missed = {}, {}
    for k in np.flatnonzero(kinds == "fruit"):
        name, returns = str(names[k]), int(counts.get(names[k], 0))
        if returns >= settings["min_returns"]:
            fruits[name] = localise_fruit(name, image.points(only=np.array([k])), camera.pose[:3, 3])
        else:
            missed[name] = returns
    # the rest of the crop as seen: stems, leaves and the fruits too little seen to localise
    crop = np.flatnonzero(~np.isin(kinds, KNOWN_KINDS) & ~np.isin(names, list(fruits)))
    points = image.points(only=crop)
    seen = (PointCloud(points, settings["point_radius_m"], settings["voxel_m"])
            .obstacles("seen", "other", grow_m=settings["padding_m"]) if len(points) else [])
    return StopView(tuple(seen) + tuple(f.obstacle() for f in fruits.values()), fruits, missed, points)


@dataclass(frozen=True)
class TruthOfPick:
    """What one pick planned on the perceived row does in the true row: `outcome` ('harvested', 'collides
    in truth', 'grasp misses the fruit', or `NOT_PICKED` where the plan gave it up: the reason is the
    pick's planned outcome),
    `first_contact` (the first true contact of its legs, in words), `grasp_error_m` (the estimate's
    distance from the true fruit across its axis and along it [m])."""

    fruit: str
    outcome: str
    first_contact: str
    grasp_error_m: tuple[float, float]


def grasp_error(estimate: Fruit, truth: Fruit) -> tuple[float, float]:
    """(across, along) [m]: how far the estimated grasp point is from the true one, horizontally and
    vertically (the fruits hang straight down)."""
    a = estimate.peduncle + estimate.axis * GRASP_BELOW_PEDUNCLE_M
    b = truth.peduncle + truth.axis * GRASP_BELOW_PEDUNCLE_M
    return float(np.hypot(*(a[:2] - b[:2]))), float(abs(a[2] - b[2]))


def carried_in_truth(estimate: Fruit, truth: Fruit, touch_links: tuple[str, ...]):
    """The true fruit as the gripper holds it after closing on `estimate`: `truth.held` (its own size),
    moved along the fruit's axis (the tool's x, pointing down it) by how far the estimated top is above
    the true one; across, the closing fingers centre it."""
    held = truth.held(touch_links)
    T = held.pose.copy()
    T[0, 3] += float(estimate.peduncle[2] - truth.peduncle[2])
    return dataclasses.replace(held, pose=T)


def check_in_truth(result: RowResult, robot) -> list[TruthOfPick]:
    """Each pick of `result` (planned on a `PerceivedRow`) moved in the true row with python-fcl: every
    leg's checked path at the re-validation resolution and its trajectory's samples against the true
    scene of that leg (the true target an obstacle on the approach; not on the grasp, the retreat and
    the way home; the fruits truly harvested before it gone). The retreat carries the true fruit (its
    own length and diameter), centred across by the fingers and held along its axis where the gripper
    closed (`carried_in_truth`), where the grasp was within `GRASP_CAPTURE_M` / `GRASP_CAPTURE_ALONG_M`
    of the true fruit; a grasp farther off misses it (the retreat then carries nothing)."""
    row = result.row
    if not isinstance(row, PerceivedRow) or row.truth is None:
        raise InputError("check_in_truth: the result of a row planned on perception (perceive_row) is needed")
    true_fruits = {item.fruit.name: item for item in row.truth.fruits}
    out, gone = [], []
    for pick, item in zip(result.picks, row.fruits):
        true_item = true_fruits[pick.fruit]
        error = grasp_error(item.fruit, true_item.fruit)
        if not pick.success:  # not picked: nothing moved toward it in the true row
            out.append(TruthOfPick(pick.fruit, NOT_PICKED, "", error))
            continue
        base = robot.with_base_pose(row.truth.vehicle_pose(item.stop))
        captured = error[0] <= GRASP_CAPTURE_M and error[1] <= GRASP_CAPTURE_ALONG_M
        contact = ""
        for leg in pick.legs:
            without = tuple(gone) + (() if leg.name == "approach" else (pick.fruit,))
            truth = row.truth.scene_at(item.stop, without=without)
            attached = leg.context.attached
            if attached is not None:
                attached = carried_in_truth(item.fruit, true_item.fruit, attached.touch_links) if captured else None
            context = PlanningContext(base, truth, attached, resolution=leg.context.resolution, backend="fcl")
            fcl = context.validation
            states = plan_states(fcl, leg.trajectory.path, leg.trajectory.positions)
            valid = fcl.is_valid_batch(states)
            if not valid.all():
                contact = f"{leg.name}: {fcl.explain(states[int(np.argmin(valid))])}"[:300]
                break
        if contact:
            outcome = "collides in truth"
        elif not captured:
            outcome = "grasp misses the fruit"
        else:
            outcome = "harvested"
            gone.append(pick.fruit)
        out.append(TruthOfPick(pick.fruit, outcome, contact, error))
    return out


def truth_table(result: RowResult, truths: list[TruthOfPick]):
    """pandas DataFrame: one row per true fruit of the row, detected or not: category, detected, returns
    (where missed), planned outcome, outcome in truth, first true contact, grasp error [m]."""
    import pandas as pd

    row = result.row
    by_name = {t.fruit: t for t in truths}
    planned = {p.fruit: p for p in result.picks}
    records = []
    for item in row.truth.fruits:
        name = item.fruit.name
        t = by_name.get(name)
        records.append({
            "fruit": name, "category": item.category, "detected": t is not None,
            "returns_when_missed": row.views[item.stop].missed.get(name) if t is None else None,
            "planned_outcome": str(planned[name].outcome) if name in planned else "not detected",
            "true_outcome": t.outcome if t is not None else "not detected",
            "true_first_contact": t.first_contact if t is not None else "",
            "grasp_error_across_m": t.grasp_error_m[0] if t is not None else None,
            "grasp_error_along_m": t.grasp_error_m[1] if t is not None else None})
    return pd.DataFrame(records)



def camera_rows(robot, seeds: list[int], length_m: float, noises_m: list[float], paddings_m: list[float],
                settings, fruit_zone_leaves: int = 0, dropout: float = 0.0, look_after_cut: bool = False,
                progress=None):
    """pandas DataFrame, one row per true fruit of each seeded row (`generate_row(seed, length_m,
    fruit_zone_leaves=...)`) perceived with each depth noise at 1 m (`noises_m` [m], the camera's noise
    seeded by the row's seed) and planned with each padding (`paddings_m` [m]) then moved in truth:
    `truth_table`'s columns with seed, noise_at_1m_m, padding_m and cycle_time_s. `settings` (a
    `CycleSettings`) is seeded by the row's seed; `look_after_cut` as in `perceive_row`; `progress(i, n)`
    after each (row, noise, padding)."""
    import pandas as pd

    from ._cycle import simulate_row
    from ._row import generate_row

    parts, done, total = [], 0, len(seeds) * len(noises_m) * len(paddings_m)
    for seed in seeds:
        row = generate_row(seed, length_m=length_m, fruit_zone_leaves=fruit_zone_leaves)
        for noise in noises_m:
            for padding in paddings_m:
                seen = perceive_row(row, DepthNoise(noise, dropout=dropout, seed=seed), padding_m=padding,
                                    look_after_cut=look_after_cut)
                result = simulate_row(robot, seen, dataclasses.replace(settings, seed=seed))
                table = truth_table(result, check_in_truth(result, robot))
                cycle = {p.fruit: p.cycle_time_s for p in result.picks}
                table["cycle_time_s"] = [cycle.get(name) for name in table["fruit"]]
                table.insert(0, "padding_m", padding)
                table.insert(0, "noise_at_1m_m", noise)
                table.insert(0, "seed", seed)
                parts.append(table)
                done += 1
                if progress is not None:
                    progress(done, total)
    return pd.concat(parts, ignore_index=True)


def camera_summary(rows):
    """Per (noise, padding) of `camera_rows`' table: fruits, detected, planned and truly harvested, the
    moves that collide in truth (count, share of the fruits planned to harvest, its 95 % Wilson
    interval), grasps that miss, and the median cycle of the truly harvested fruits [s]."""
    import pandas as pd

    from ..benchmark._stats import wilson_interval

    out = []
    for (noise, padding), g in rows.groupby(["noise_at_1m_m", "padding_m"], sort=True):
        planned = int((g["planned_outcome"] == "harvested").sum())
        collide = int((g["true_outcome"] == "collides in truth").sum())
        low, high = wilson_interval(collide, planned) if planned else (float("nan"), float("nan"))
        truly = g[g["true_outcome"] == "harvested"]
        out.append({"noise_at_1m_m": noise, "padding_m": padding, "fruits": len(g), "detected": int(g["detected"].sum()),
                    "planned_harvested": planned, "truly_harvested": len(truly), "collide_in_truth": collide,
                    "collision_rate": collide / planned if planned else float("nan"),
                    "collision_rate_low": low, "collision_rate_high": high,
                    "grasps_missed": int((g["true_outcome"] == "grasp misses the fruit").sum()),
                    "median_cycle_s": float(truly["cycle_time_s"].median()) if len(truly) else float("nan")})
    return pd.DataFrame(out)
