"""Generated scenario families: planning problems built in code from a seeded greenhouse row.

A family member is named by a reference string, so that a trial in a worker process can rebuild it:
``row:SEED:LENGTH_M:FRUIT:LEG`` with LEG 'approach' (home -> pre-grasp, the fruit an obstacle) or
'retreat' (grasp -> crate, carrying the fruit at the carry speed scale). Fruits whose poses have no
collision-free IK solution give no problem (the harvest task reports them).
"""

from __future__ import annotations

import logging
from functools import lru_cache

import numpy as np

from ..collision import MotionResolution
from .._errors import HarvestBenchError
from .._robot import load_robot
from .._scenario import Scenario, load_scenario

log = logging.getLogger(__name__)

ROW_PREFIX = "row:"
LEGS = ("approach", "retreat")


def row_reference(seed: int, length_m: float, fruit: str, leg: str) -> str:
    return f"{ROW_PREFIX}{seed}:{length_m:g}:{fruit}:{leg}"


def reference_name(ref: str) -> str:
    """The table name of a scenario reference (a file's stem, or row<seed>-<fruit>-<leg>)."""
    if ref.startswith(ROW_PREFIX):
        seed, _, fruit, leg = ref[len(ROW_PREFIX):].split(":")
        return f"row{seed}-{fruit}-{leg}"
    from pathlib import Path

    return Path(ref).stem


def greenhouse_row_family(seed: int, length_m: float = 1.6, legs: tuple[str, ...] = LEGS) -> list[str]:
    """References of every solvable problem of a generated row (reachable fruits, each leg asked for)."""
    for leg in legs:
        if leg not in LEGS:
            raise HarvestBenchError(f"greenhouse_row family: leg '{leg}' is not one of {', '.join(LEGS)}")
    from ..harvest import generate_row

    refs = []
    for item in generate_row(seed, length_m).fruits:
        for leg in legs:
            ref = row_reference(seed, length_m, item.fruit.name, leg)
            if _row_problem(ref) is not None:
                refs.append(ref)
    return refs


def resolve_scenario(ref: str) -> Scenario:
    """A scenario from a file path / shipped name, or a generated family reference."""
    if not ref.startswith(ROW_PREFIX):
        return load_scenario(ref)
    scenario = _row_problem(ref)
    if scenario is None:
        raise HarvestBenchError(f"{ref}: this fruit has no collision-free pre-grasp, grasp or crate pose")
    return scenario


@lru_cache(maxsize=64)
def _row_problem(ref: str) -> Scenario | None:
    from ..harvest import CycleSettings, generate_row, holding_links, solve_ik
    from ..harvest._fruit import approach_direction
    from ..collision import CollisionChecker

    try:
        seed_text, length_text, fruit_name, leg = ref[len(ROW_PREFIX):].split(":")
        seed, length_m = int(seed_text), float(length_text)
    except ValueError:
        raise HarvestBenchError(f"{ref}: expected row:SEED:LENGTH_M:FRUIT:LEG") from None
    if leg not in LEGS:
        raise HarvestBenchError(f"{ref}: leg '{leg}' is not one of {', '.join(LEGS)}")
    row = generate_row(seed, length_m)
    item = next((f for f in row.fruits if f.fruit.name == fruit_name), None)
    if item is None:
        raise HarvestBenchError(f"{ref}: row {seed} has no fruit '{fruit_name}'")
    settings = CycleSettings(seed=seed)
    robot = load_robot("rv_e2_slide", base_pose=row.vehicle_pose(item.stop))
    fruit = item.fruit
    full = CollisionChecker(robot, row.scene_at(item.stop), padding_m=settings.padding_m)
    touchable = row.scene_at(item.stop, without=(fruit.name,))
    held = fruit.held(holding_links(robot))
    carrying = CollisionChecker(robot, touchable, held, padding_m=settings.padding_m)
    rng = np.random.default_rng(seed)
    pre = solve_ik(robot, full, fruit.pregrasp_pose(approach_direction(0.0)), robot.home, rng=rng)
    if not pre.success:
        return None
    common = dict(resolution=MotionResolution(0.01, 0.005), padding_m=settings.padding_m, path=None,
                  name=reference_name(ref), description=f"generated: row {seed}, {fruit_name}, {leg}")
    if leg == "approach":
        return Scenario(robot=robot, scene=row.scene_at(item.stop), start=robot.home, goal=pre.q, **common)
    grasp = solve_ik(robot, carrying, fruit.grasp_pose(approach_direction(0.0)), pre.q, seeds=8, rng=rng)
    if not grasp.success:
        return None
    drop = solve_ik(robot, carrying, row.drop_pose(item.stop), grasp.q, rng=rng)
    if not drop.success:
        return None
    return Scenario(robot=robot, scene=touchable, start=grasp.q, goal=drop.q, attached=held,
                    speed_scale=settings.carry_scale, **common)
