"""Scenes made of point clouds, for measuring the checkers against clouds of 10^5 points: each
MotionBenchMaker scene as three depth cameras around it see it (`mbm_cloud_scenes`), and the harvest
approach scenario's row as its cameras see it. `harvestbench speed --clouds` prints their table, and
`harvestbench check-agreement --clouds` their agreement with python-fcl.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .._robot import Robot
from .._scene import Scene
from ..perception import DepthCamera, DepthNoise, seen_cloud

#: the cameras' pixels along each side, their depth noise at 1 m [m], the points' radius and voxel [m]
CLOUD_CAMERA_PX = 300
CLOUD_NOISE_AT_1M_M = 0.002
CLOUD_POINT_RADIUS_M = 0.005
CLOUD_VOXEL_M = 0.02
#: the cameras: around the scene's centre at these azimuths [rad], this far out and this high above it [m]
CAMERA_AZIMUTHS_RAD = (0.0, 2.1, 4.2)
CAMERA_DISTANCE_M, CAMERA_HEIGHT_M = 1.2, 0.8


@dataclass(frozen=True)
class CloudScene:
    """A scene of one point cloud of `points` points for `robot`, as the cloud's boxes (and the obstacles
    kept exact)."""

    name: str
    robot: Robot
    points: int
    scene: Scene
    cloud_s: float  # [s] wall time from the true scene to the cloud's boxes (casting and voxels)


def seen_by_cameras(name: str, robot: Robot, truth: Scene, seed: int = 0, px: int = CLOUD_CAMERA_PX,
                    voxel_m: float = CLOUD_VOXEL_M, known_kinds: tuple[str, ...] = ()) -> CloudScene:
    """`truth` as `len(CAMERA_AZIMUTHS_RAD)` seeded noisy depth cameras of px x px pixels around the
    centre of its obstacles see it, as one cloud's boxes; the obstacles of `known_kinds` kept exact (and
    not seen), as `perception.perceive` keeps them."""
    t0 = time.perf_counter()
    known = [o for o in truth if o.kind in known_kinds]
    seen = Scene([o for o in truth if o.kind not in known_kinds])  # (the known ones do not occlude here)
    centres = np.array([o.pose[:3, 3] for o in seen])
    middle = (centres.min(axis=0) + centres.max(axis=0)) / 2
    cameras = [DepthCamera.looking_at(middle + np.array([CAMERA_DISTANCE_M * np.cos(a), CAMERA_DISTANCE_M * np.sin(a),
                                                         CAMERA_HEIGHT_M]), middle, width_px=px, height_px=px)
               for a in CAMERA_AZIMUTHS_RAD]
    cloud = seen_cloud(seen, cameras, DepthNoise(CLOUD_NOISE_AT_1M_M, seed=seed), (), CLOUD_POINT_RADIUS_M, voxel_m)
    scene = Scene(known + cloud.obstacles("seen"))
    return CloudScene(name, robot, len(cloud.points), scene, time.perf_counter() - t0)


def mbm_cloud_scenes(seed: int = 0, px: int = CLOUD_CAMERA_PX, voxel_m: float = CLOUD_VOXEL_M) -> list[CloudScene]:
    """Every MBM scene (its first problem's obstacles, robot `panda_mbm`) as `seen_by_cameras`."""
    from ._mbm import load_mbm

    out = []
    for scene, problems in load_mbm(1).items():
        scenario = problems[0].scenario
        out.append(seen_by_cameras(scene, scenario.robot, scenario.scene, seed, px, voxel_m))
    return out


def harvest_cloud_scene(seed: int = 0, px: int = CLOUD_CAMERA_PX, voxel_m: float = CLOUD_VOXEL_M) -> CloudScene:
    """The `harvest_approach` scenario's crop as `seen_by_cameras` sees it, the vehicle, rails and crate
    kept exact (`perception.KNOWN_KINDS`); the harvest robot has no sphere model, so the one-at-a-time
    and numba block kernels check it."""
    from .._scenario import load_scenario
    from ..perception import KNOWN_KINDS

    truth = load_scenario("harvest_approach")
    return seen_by_cameras("harvest_approach", truth.robot, truth.scene, seed, px, voxel_m, KNOWN_KINDS)


@dataclass(frozen=True)
class CloudSpeed:
    """`_mbm.BlockSpeed` of a cloud scene with its cloud's size and the C world's build time [s]."""

    cloud: CloudScene
    speed: object  # _mbm.BlockSpeed
    world_s: float  # [s] CPU time of the fast world (kernel arrays, distance fields, grids), this thread's
    repeats: int = 3  # passes of the timed checks (medians)


def cloud_speeds(samples: int = 20_000, seed: int = 0, repeats: int = 3) -> list[CloudSpeed]:
    """`_mbm.block_speed` on every cloud scene (MBM's and the harvest row's), with build times."""
    from .._context import PlanningContext
    from ._mbm import block_speed

    out = []
    for cloud in [*mbm_cloud_scenes(seed), harvest_cloud_scene(seed)]:
        t0 = time.thread_time()
        checker = PlanningContext(cloud.robot, cloud.scene, backend="fast").planning
        checker._fast  # the kernels' world built here, not in the first timed call
        world_s = time.thread_time() - t0
        out.append(CloudSpeed(cloud, block_speed(cloud.name, checker, samples, seed, repeats), world_s, repeats))
    return out


def format_cloud_speeds(rows: list[CloudSpeed]) -> str:
    """The cloud table as Markdown: points, boxes, build times, CPU us per state and states per second."""
    lines = ["| scene (robot) | points | boxes | cloud [s] | world [s] | valid | one at a time [us/state] "
             "| C vectors [us/state] | M states/s (C) | verdicts differing | C motions [us/state] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        s = r.speed
        ran_c = not np.isnan(s.c_block_us)
        c = f"{s.c_block_us:.3f}" if ran_c else "-"
        rate = f"{1.0 / s.c_block_us:.2f}" if ran_c else "-"
        motion = f"{s.c_motion_us:.3f}" if ran_c else "-"
        lines.append(f"| {r.cloud.name} ({r.cloud.robot.name}) | {r.cloud.points:,} | {len(r.cloud.scene):,} | "
                     f"{r.cloud.cloud_s:.2f} | {r.world_s:.2f} | {100 * s.valid_fraction:.1f} % | "
                     f"{s.one_at_a_time_us:.3f} | {c} | {rate} | "
                     f"{f'{s.c_disagreements} of {s.states:,}' if ran_c else '-'} | {motion} |")
    repeats = rows[0].repeats if rows else 3
    return "\n".join(lines) + (
        f"\n\n(each scene as {len(CAMERA_AZIMUTHS_RAD)} depth cameras of {CLOUD_CAMERA_PX} x {CLOUD_CAMERA_PX} pixels "
        f"around it see it, {1000 * CLOUD_NOISE_AT_1M_M:g} mm noise at 1 m, seeded; points of "
        f"{1000 * CLOUD_POINT_RADIUS_M:g} mm, voxels of {100 * CLOUD_VOXEL_M:g} cm; 'cloud': casting and boxes, "
        "wall time; 'world': the kernels' arrays with the C kernel's distance fields, CPU time; states seeded uniform "
        f"in the joint limits, CPU time of the calling thread, medians of {repeats} pass{'es' if repeats != 1 else ''}; '-': not a sphere-model robot, which the C "
        "kernel does not serve)")
