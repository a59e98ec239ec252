"""Plan on what the robot sees, execute in the true scene: a perceived scenario (the known obstacles
as they are, the others as a camera's noisy cloud) and what its plan does in the truth.

The 2003 study's warning: a path optimal on an inaccurate world model cuts corners, "resulting in small
distances between robot and obstacle", and collisions the plan did not account for. `perceive` makes
the model; `truth_columns` measures the warning on one plan.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Sequence

import numpy as np

from .._context import PlanningContext
from .._errors import InputError
from .._scenario import Scenario
from .._scene import Scene
from ._camera import DepthCamera, DepthNoise

#: the obstacle kinds a perceived scene keeps exactly by default: the robot's own vehicle, the rails and
#: the crate are known; the crop (stems, leaves, fruit) and the rest are seen
KNOWN_KINDS = ("vehicle", "pipe", "crate", "floor", "camera")
#: the most states of a plan whose distance to the true obstacles is measured (evenly spaced over the
#: checked ones; python-fcl's distance query is about a millisecond a state)
CLEARANCE_STATES = 400

#: how a perceived trial ended, as its row's `perceived_outcome` says
OUTCOMES = ("solved", "solved, collides in truth", "refused, feasible in truth", "refused, infeasible in truth",
            "refused, truth unknown")


def perceive(truth: Scenario, cameras: DepthCamera | Sequence[DepthCamera], noise: DepthNoise | None = None, *,
             padding_m: float = 0.0, known_kinds: Sequence[str] = KNOWN_KINDS, point_radius_m: float = 0.005,
             voxel_m: float | None = 0.02, name: str | None = None) -> Scenario:
    """`truth` as its robot would plan it: obstacles of `known_kinds` as they are, every other one only
    as far as `cameras` see it (ray-cast in the whole true scene, so known obstacles occlude too, with
    `noise`; each camera's noise seeded by `noise.seed` + its index) as the boxes of the cloud's voxels
    (`PointCloud.obstacles`, named seen/K), grown by `padding_m` [m]: the clearance kept from what was
    seen, on top of the scenario's own `padding_m`, which the planner keeps from every obstacle (5 mm in
    the shipped scenes). The result keeps `truth.scene` as its `truth`."""
    cloud = seen_cloud(truth.scene, cameras, noise, known_kinds, point_radius_m, voxel_m)
    return perceived_scenario(truth, cloud, padding_m, known_kinds, name)


def seen_cloud(scene: Scene, cameras: DepthCamera | Sequence[DepthCamera], noise: DepthNoise | None = None,
               known_kinds: Sequence[str] = KNOWN_KINDS, point_radius_m: float = 0.005,
               voxel_m: float | None = 0.02) -> "PointCloud":
    """What `cameras` return of the obstacles of `scene` not of `known_kinds` (ray-cast in the whole
    scene: the known ones occlude too), camera k's noise seeded by `noise.seed` + k, as one cloud."""
    from ._cloud import PointCloud

    cameras = [cameras] if isinstance(cameras, DepthCamera) else list(cameras)
    if not cameras:
        raise InputError("perceive: give at least one camera")
    unknown = np.array([k for k, o in enumerate(scene) if o.kind not in known_kinds], dtype=np.int64)
    points = [camera.capture(scene, None if noise is None else dataclasses.replace(noise, seed=noise.seed + k))
              .points(only=unknown) for k, camera in enumerate(cameras)]
    return PointCloud(np.concatenate(points), point_radius_m, voxel_m)


def perceived_scenario(truth: Scenario, cloud: "PointCloud", padding_m: float = 0.0,
                       known_kinds: Sequence[str] = KNOWN_KINDS, name: str | None = None) -> Scenario:
    """`truth` with its obstacles of `known_kinds` as they are and the rest replaced by `cloud`'s boxes
    grown by `padding_m` [m] on top of the scenario's own padding (`perceive` without the camera: one
    capture, several paddings)."""
    known = [o for o in truth.scene if o.kind in known_kinds]
    scene = Scene(known + cloud.obstacles("seen", "other", grow_m=padding_m))
    return dataclasses.replace(truth, name=name or f"{truth.name}-perceived", path=None, scene=scene, truth=truth.scene,
                               seen_points=cloud.in_world())


def states_along(path: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """The states (K, dof) of `path` (N, dof) with every segment cut so that no joint moves more than its
    step (`steps` (dof,) [rad | m]) between two of them, the waypoints included."""
    path = np.asarray(path, dtype=float)
    out = [path[:1]]
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(np.max(np.abs(b - a) / steps) - 1e-9)))
        out.append(a + np.linspace(0.0, 1.0, n + 1)[1:, None] * (b - a))
    return np.vstack(out)


def plan_states(checker, path: np.ndarray, trajectory_positions: np.ndarray | None = None) -> np.ndarray:
    """The states (K, dof) a plan moves through as `checker` checks it: `path` (N, dof) cut at the
    checker's joint steps (`states_along`), then the trajectory's samples (T, dof) where given."""
    states = states_along(path, np.asarray(checker.joint_steps, dtype=float))
    if trajectory_positions is not None and len(trajectory_positions):
        states = np.vstack([states, np.asarray(trajectory_positions, dtype=float)])
    return states


def truth_columns(scenario: Scenario, path: np.ndarray | None, trajectory_positions: np.ndarray | None,
                  success: bool) -> dict[str, Any]:
    """What a plan on the perceived `scenario` does in its truth (`scenario.truth`), as row columns:
    true_collision (a state of the path at the re-validation resolution, 4x the planning one per
    joint, or a sample of the trajectory touches a true obstacle, python-fcl; None: no path),
    true_first_contact (the first such state's contact, in words), true_clearance_m (the smallest
    distance of those states to the true obstacles, over at most `CLEARANCE_STATES` of them evenly
    spaced; 0 in contact), true_start_valid / true_goal_valid, and perceived_outcome (one of `OUTCOMES`;
    a refusal's truth is `scenario.truth_solvable`, unknown where that is None)."""
    if scenario.truth is None:
        raise InputError(f"scenario '{scenario.name}' has no true scene to re-check in")
    context = PlanningContext(scenario.robot, scenario.truth, scenario.attached, resolution=scenario.resolution,
                              backend="fcl")
    fcl = context.validation
    row: dict[str, Any] = {"true_collision": None, "true_first_contact": "", "true_clearance_m": None,
                           "true_start_valid": bool(fcl.is_valid(scenario.start)),
                           "true_goal_valid": bool(fcl.is_valid(scenario.goal))}
    if success and path is not None and len(path):
        states = plan_states(fcl, path, trajectory_positions)
        valid = fcl.is_valid_batch(states)
        row["true_collision"] = bool(not valid.all())
        if not valid.all():
            row["true_first_contact"] = fcl.explain(states[int(np.argmin(valid))])[:300]
            row["true_clearance_m"] = 0.0
        else:
            picked = np.unique(np.linspace(0, len(states) - 1, min(len(states), CLEARANCE_STATES)).astype(int))
            measured = states[picked]
            row["true_clearance_m"] = float(min(fcl.clearance(q) for q in measured))
    if success:
        row["perceived_outcome"] = OUTCOMES[1] if row["true_collision"] else OUTCOMES[0]
    else:
        row["perceived_outcome"] = {True: OUTCOMES[2], False: OUTCOMES[3]}.get(scenario.truth_solvable, OUTCOMES[4])
    return row
