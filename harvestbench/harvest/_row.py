"""Seeded greenhouse rows: stems along the rail, leaves, fruits (easy, behind stems, out of reach).

All numbers follow the domain notes (assumptions marked): stems about one per 0.3-0.7 m, 12 mm
thick (assumption), 4 m high; fruits hang in the 0.5-1.8 m zone above the rail (the ones meant to
be reachable below 1.55 m, see `REACHABLE_PEDUNCLE_M`), a de-leafed fruit zone with a few leaves left low; the vehicle stops every `stop_spacing_m` and its
slide (+-0.5 m) reaches the fruits around each stop.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._errors import InputError
from .._geometry import Box, Cylinder, pose
from .._limits import MAX_ROW_LENGTH_M, MAX_SEED, require
from .._scene import Obstacle, Scene
from ._fruit import Fruit

#: The crop row's stem line, from the path centre [m] (assumption, as in the shipped scenarios).
ROW_OFFSET_M = 0.60
#: The vehicle in its own frame (x along the rail, origin at the slide centre on the rail): body,
#: camera mast, camera and crate, as in `harvest_approach.yaml`.
VEHICLE_PARTS = (
    Obstacle("vehicle_body", "vehicle", Box((1.4, 0.7, 0.73)), pose([0, 0, 0.415])),
    Obstacle("camera_mast", "camera", Box((0.05, 0.05, 1.2)), pose([-0.65, -0.28, 1.395])),
    Obstacle("camera", "camera", Box((0.10, 0.12, 0.08)), pose([-0.62, -0.21, 1.90])),
    Obstacle("crate", "crate", Box((0.40, 0.30, 0.20)), pose([0.45, -0.17, 0.895])),
)
#: Where the tool releases the fruit over the crate, in the vehicle frame: tool pointing down, the
#: fruit (along the tool x axis) lying along the rail.
CRATE_DROP_POSE = np.array([[1.0, 0.0, 0.0, 0.38], [0.0, -1.0, 0.0, -0.17], [0.0, 0.0, -1.0, 1.25], [0, 0, 0, 1.0]])
CATEGORIES = ("easy", "behind_stem", "unreachable")
#: Peduncle heights of the fruits meant to be reachable [m]: the band the arm on the vehicle reaches
#: with a horizontal gripper (its shoulder is 1.145 m high).
REACHABLE_PEDUNCLE_M = (0.80, 1.55)
#: Fruits hang in this zone above the rail [m] (domain notes: about 0.5-1.8 m, assumption): a
#: reachable or deep-in-the-row fruit's bottom end is never below its lower bound.
FRUIT_ZONE_M = (0.5, 1.8)


@dataclass(frozen=True, eq=False)
class RowFruit:
    """A fruit of the row: its geometry, how it was generated, and the vehicle stop that serves it."""

    fruit: Fruit
    category: str
    stop: int


@dataclass(frozen=True, eq=False)
class GreenhouseRow:
    """A generated row: static crop obstacles (pipes, stems, leaves, fruits) and where the vehicle stops."""

    seed: int
    length_m: float
    crop: tuple[Obstacle, ...]
    fruits: tuple[RowFruit, ...]
    stops: np.ndarray
    parameters: dict = field(default_factory=dict)

    def vehicle_pose(self, stop: int) -> np.ndarray:
        """World pose (4, 4) of the vehicle (and the robot's URDF root) at a stop."""
        return pose([float(self.stops[stop]), 0.0, 0.0])

    def scene_at(self, stop: int, without: tuple[str, ...] = ()) -> Scene:
        """The crop plus the vehicle at `stop`, leaving out the obstacles named in `without`."""
        T = self.vehicle_pose(stop)
        vehicle = [Obstacle(o.name, o.kind, o.shape, T @ o.pose) for o in VEHICLE_PARTS]
        return Scene([o for o in self.crop if o.name not in without] + vehicle)

    def scene_after_cut(self, stop: int, fruit: str) -> Scene | None:
        """The scene the arm moves in once `fruit` is cut at `stop`, where it differs from `scene_at(stop,
        without=(fruit,))`; None here (a row known exactly: the cut only takes the fruit away)."""
        return None

    def drop_pose(self, stop: int) -> np.ndarray:
        """World tool pose (4, 4) over the crate at `stop`."""
        return self.vehicle_pose(stop) @ CRATE_DROP_POSE


def generate_row(seed: int, length_m: float = 3.2, stop_spacing_m: float = 0.8,
                 stem_spacing_m: tuple[float, float] = (0.3, 0.7), fruit_probability: float = 0.6,
                 category_weights: tuple[float, float, float] = (0.55, 0.30, 0.15),
                 fruit_zone_leaves: int = 0) -> GreenhouseRow:
    """A seeded row `length_m` long along x (from x = 0).

    Each stem bears a fruit with `fruit_probability`; a fruit is 'easy' (on the path side of its stem),
    'behind_stem' (on the far side, close behind it) or 'unreachable' (hanging high above the
    arm's reach, or deep in the row), drawn with `category_weights`. `fruit_zone_leaves` more leaves per
    stem hang in the fruit zone (a row not yet de-leafed: clutter and occlusion for a camera), drawn from
    a random stream of their own, so the stems and fruits are those of the same seed without them.
    """
    require("generate_row: seed", seed, 0, MAX_SEED, integer=True)
    require("generate_row: length_m", length_m, high=MAX_ROW_LENGTH_M, positive=True, unit="m")
    require("generate_row: stop_spacing_m", stop_spacing_m, 0.1, 10.0, unit="m")
    if (not isinstance(stem_spacing_m, (tuple, list)) or len(stem_spacing_m) != 2
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in stem_spacing_m)
            or not 0.05 <= stem_spacing_m[0] <= stem_spacing_m[1] <= 10.0):
        raise InputError(f"generate_row: stem_spacing_m must be (low, high) with 0.05 <= low <= high <= 10 m, "
                         f"got {stem_spacing_m!r}"[:200])
    require("generate_row: fruit_probability", fruit_probability, 0.0, 1.0)
    require("generate_row: fruit_zone_leaves", fruit_zone_leaves, 0, 20, integer=True)
    if not isinstance(category_weights, (tuple, list)) or len(category_weights) != 3 or any(require("generate_row: category_weights", w, 0.0) < 0
                                         for w in category_weights) or sum(category_weights) <= 0:
        raise InputError(f"generate_row: category_weights must be three weights >= 0 with a positive sum, "
                         f"got {category_weights!r}"[:200])
    rng = np.random.default_rng(seed)
    crop: list[Obstacle] = [
        Obstacle("pipe_left", "pipe", Cylinder(0.025, length_m + 2.0), pose([length_m / 2, -0.25, -0.025], [0, np.pi / 2, 0])),
        Obstacle("pipe_right", "pipe", Cylinder(0.025, length_m + 2.0), pose([length_m / 2, 0.25, -0.025], [0, np.pi / 2, 0])),
    ]
    stems_x = []
    x = rng.uniform(0.1, 0.4)
    while x < length_m:
        stems_x.append(x)
        x += rng.uniform(*stem_spacing_m)
    fruits: list[RowFruit] = []
    stops = np.arange(stop_spacing_m / 2, length_m, stop_spacing_m)
    weights = np.asarray(category_weights, dtype=float) / np.sum(category_weights)
    for i, sx in enumerate(stems_x):
        sy = ROW_OFFSET_M + rng.normal(0.0, 0.015)
        crop.append(Obstacle(f"stem_{i + 1}", "stem", Cylinder(0.006, 4.0), pose([sx, sy, 2.0])))
        for k, z in enumerate((1.95, 2.25)):  # canopy above the de-leafed zone
            crop.append(Obstacle(f"leaf_{i + 1}_{k + 1}", "leaf", Box((0.25, 0.22, 0.004)),
                                 pose([sx + (0.13 if k else -0.13), sy - 0.06, z],
                                      [rng.uniform(-0.4, 0.4), 0.35, rng.uniform(-0.6, 0.6)])))
        if rng.random() < 0.2:  # a leaf left low on the path side
            crop.append(Obstacle(f"leaf_{i + 1}_low", "leaf", Box((0.22, 0.20, 0.004)),
                                 pose([sx - 0.12, sy - 0.10, rng.uniform(0.9, 1.7)], [0.5, 0.2, 0.3])))
        if rng.random() >= fruit_probability:
            continue
        category = CATEGORIES[int(rng.choice(3, p=weights))]
        length, diameter = round(float(rng.uniform(0.26, 0.34)), 3), round(float(rng.uniform(0.040, 0.050)), 3)
        # the bottom stays in the fruit zone (1e-4 m: the rounding of the peduncle below)
        lowest = max(REACHABLE_PEDUNCLE_M[0], FRUIT_ZONE_M[0] + length + 1e-4)
        dx = rng.choice([-1.0, 1.0]) * rng.uniform(0.04, 0.07)
        if category == "easy":
            peduncle = [sx + dx, sy - rng.uniform(0.05, 0.08), rng.uniform(lowest, REACHABLE_PEDUNCLE_M[1])]
        elif category == "behind_stem":
            peduncle = [sx + dx, sy + rng.uniform(0.04, 0.06), rng.uniform(lowest, REACHABLE_PEDUNCLE_M[1])]
        elif rng.random() < 0.5:  # out of reach: too high for the arm on the vehicle
            peduncle = [sx + dx, sy - 0.06, rng.uniform(2.25, 2.6)]
        else:  # out of reach: deep in the row, behind the next plant line
            peduncle = [sx + dx, sy + rng.uniform(0.55, 0.7), rng.uniform(lowest, 1.6)]
        fruit = Fruit(f"fruit_{i + 1}", np.round(peduncle, 4), length=length, diameter=diameter)
        crop.append(fruit.obstacle())
        stop = int(np.argmin(np.abs(stops - fruit.peduncle[0])))
        fruits.append(RowFruit(fruit, category, stop))
    crop += _fruit_zone_leaves(np.random.default_rng([seed, 2]), stems_x, crop, fruit_zone_leaves)
    params = {"length_m": length_m, "stop_spacing_m": stop_spacing_m, "stem_spacing_m": stem_spacing_m,
              "fruit_probability": fruit_probability, "category_weights": category_weights,
              "fruit_zone_leaves": fruit_zone_leaves}
    return GreenhouseRow(seed, length_m, tuple(crop), tuple(fruits), stops, params)


#: a fruit-zone leaf: blade length and width [m] and thickness (the canopy's), its stalk's reach from the
#: stem [m] (assumptions in the domain notes' range: a cucumber leaf is 0.2-0.3 m across)
ZONE_LEAF_SIZE_M = ((0.16, 0.26), (0.14, 0.22), 0.004)
ZONE_LEAF_REACH_M = (0.08, 0.16)


def _fruit_zone_leaves(rng: np.random.Generator, stems_x: list[float], crop: list[Obstacle],
                       per_stem: int) -> list[Obstacle]:
    """`per_stem` leaves on each stem at 0.8-1.7 m (0.3 m above the fruit zone's bottom, up to the top of
    the reachable fruits' band), on a stalk toward a random side (the path's, the row's or along it), the
    blade tilted down as they hang."""
    stems = {o.name: o for o in crop if o.kind == "stem"}
    out = []
    for i, sx in enumerate(stems_x):
        sy = float(stems[f"stem_{i + 1}"].pose[1, 3])
        for k in range(per_stem):
            heading = rng.uniform(-np.pi, np.pi)
            reach = rng.uniform(*ZONE_LEAF_REACH_M)
            centre = [sx + reach * np.cos(heading), sy + reach * np.sin(heading), rng.uniform(FRUIT_ZONE_M[0] + 0.3, 1.7)]
            size = (float(rng.uniform(*ZONE_LEAF_SIZE_M[0])), float(rng.uniform(*ZONE_LEAF_SIZE_M[1])), ZONE_LEAF_SIZE_M[2])
            out.append(Obstacle(f"leaf_{i + 1}_zone_{k + 1}", "leaf", Box(size),
                                pose(centre, [rng.uniform(-0.3, 0.3), rng.uniform(0.3, 0.9), heading])))
    return out
