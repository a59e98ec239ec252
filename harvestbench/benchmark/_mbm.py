"""MotionBenchMaker's Panda problems as shipped (`scenarios/mbm_panda/`): loading, the per-state cost of
the block kernel on their scenes, and planning over them in one warm process.

The benchmark proper (trials in worker processes, run folders, reports) runs the same problems from
`scenarios/mbm_panda/spec.yaml`; the functions here are what `harvestbench speed` and `harvestbench mbm`
print.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .._moveit import MoveItProblem, moveit_folder
from .._resources import scenarios_dir
from .._robot import Robot, load_robot

log = logging.getLogger(__name__)

#: the robot the problems were made for, and the obstacle padding the shipped spec plans with [m] (none,
#: as MoveIt and VAMP plan them)
MBM_ROBOT = "panda_mbm"
MBM_PADDING_M = 0.0


def mbm_dir() -> Path:
    """The shipped set's folder (one sub-folder of scenes and requests per scene)."""
    return scenarios_dir() / "mbm_panda"


def mbm_scenes() -> list[str]:
    """The scene folders' names (e.g. 'bookshelf_small_panda'), sorted."""
    return sorted(p.name for p in mbm_dir().iterdir() if p.is_dir())


def load_mbm(per_scene: int | None = None, robot: Robot | str = MBM_ROBOT,
             padding_m: float = MBM_PADDING_M) -> dict[str, list[MoveItProblem]]:
    """{scene: its first `per_scene` problems (all where None)} imported for `robot`; a problem that
    does not import has `scenario` None and its reason in `refused`."""
    robot = load_robot(robot) if isinstance(robot, str) else robot
    return {scene: moveit_folder(mbm_dir() / scene, robot, padding_m, per_scene) for scene in mbm_scenes()}


@dataclass(frozen=True)
class BlockSpeed:
    """CPU time per state [us] of one scene's seeded uniform states: the one-at-a-time kernel (batch
    call), the numba block kernel and (sphere models) the C block kernel, and how many verdicts of each
    block kernel differ from the one-at-a-time kernel's (0: state for state the same)."""

    scene: str
    obstacles: int
    states: int
    valid_fraction: float
    one_at_a_time_us: float
    block_us: float
    disagreements: int
    #: the C block kernel where the world is a sphere model's (else NaN and None: not run)
    c_block_us: float = float("nan")
    c_disagreements: int | None = None
    #: the C kernel's motion check (a block's verdict to its first contact, as a planner asks and as VAMP
    #: answers) on seeded motions of `MOTION_LENGTH` from the same states, per state evaluated [us], and
    #: the share of those motions that are valid
    c_motion_us: float = float("nan")
    motion_valid_fraction: float = float("nan")
    #: the lanes of one vector in the C kernel's variant (8 AVX-512, 4 AVX2, 2 other; 0: not run)
    c_lanes: int = 0


#: joint-space length of the motions `block_speed` times (rrt_connect_native's default range)
MOTION_LENGTH = 1.0


def seeded_motions(robot: Robot, starts: np.ndarray, seed: int, length: float = MOTION_LENGTH) -> np.ndarray:
    """Ends (N, dof) of motions from starts (N, dof): `length` along a seeded uniform direction, then
    clipped to the joint limits."""
    rng = np.random.default_rng([seed, 1])
    direction = rng.normal(size=starts.shape)
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    return np.ascontiguousarray(np.clip(starts + length * direction, robot.lower, robot.upper))


def block_speed(name: str, checker, samples: int = 100_000, seed: int = 0, repeats: int = 3) -> BlockSpeed:
    """`BlockSpeed` of a fast-backend checker: medians of `repeats` passes, CPU time of the calling thread
    (the kernels run on it; a process clock would also count other threads, such as OpenBLAS's, which
    spin on a core for a while after numpy's matrix products: measured 0.97 against 0.69 us a state)."""
    from ..collision import _block as B
    from ..collision import _kernels as K
    from ..collision import _rake as R

    F, I = checker.compiled_world
    robot = checker.robot
    Q = np.ascontiguousarray(robot.random_configurations(samples, np.random.default_rng(seed)))
    one, block = np.zeros(samples, dtype=np.bool_), np.zeros(samples, dtype=np.bool_)
    K.check_states(Q[:8], False, one[:8], F, I)  # compiled or loaded before any timing
    B.check_states_block(Q[:8], block[:8], F, I)
    c_world = checker._fast.rake if checker._fast is not None else None
    ran_c = c_world is not None and c_world.available
    t_one, t_block, t_c = [], [], []
    c_verdict = one
    for _ in range(repeats):
        t0 = time.thread_time()
        K.check_states(Q, False, one, F, I)
        t1 = time.thread_time()
        B.check_states_block(Q, block, F, I)
        t2 = time.thread_time()
        if ran_c:
            c_verdict = c_world.states(Q)
        t_one.append(t1 - t0)
        t_block.append(t2 - t1)
        t_c.append(time.thread_time() - t2)
    motion_us, motion_valid = float("nan"), float("nan")
    if ran_c:
        ends, step = seeded_motions(robot, Q, seed), np.ascontiguousarray(checker.joint_steps, dtype=float)
        work = np.empty_like(c_world.work)
        R.motions_c(c_world.F, c_world.I, Q[:2], ends[:2], step, np.zeros(2, dtype=np.int64), work)  # compiled first
        t_motion = []
        for _ in range(repeats):
            counts = np.zeros(2, dtype=np.int64)
            t0 = time.thread_time()
            valid = R.motions_c(c_world.F, c_world.I, Q, ends, step, counts, work)
            t_motion.append((time.thread_time() - t0) / max(1, int(counts[0])))
        motion_us, motion_valid = 1e6 * float(np.median(t_motion)), valid / samples
    return BlockSpeed(name, len(checker.scene), samples, float(one.mean()), 1e6 * float(np.median(t_one)) / samples,
                      1e6 * float(np.median(t_block)) / samples, int(np.count_nonzero(one != block)),
                      1e6 * float(np.median(t_c)) / samples if ran_c else float("nan"),
                      int(np.count_nonzero(one != c_verdict)) if ran_c else None, motion_us, motion_valid,
                      R.vector_lanes() if ran_c else 0)


def mbm_block_speeds(samples: int = 100_000, seed: int = 0, repeats: int = 3) -> list[BlockSpeed]:
    """`block_speed` on each MBM scene (its first problem's obstacles, planning padding, `panda_mbm`)."""
    out = []
    for scene, problems in load_mbm(1).items():
        scenario = problems[0].scenario
        out.append(block_speed(scene, scenario.context(backend="fast").planning, samples, seed, repeats))
    return out


def warm_planning(planners: list[str], per_scene: int | None = None, time_limit_s: float = 1.0, seed: int = 0,
                  progress: Callable[[int, int], None] | None = None) -> list[dict[str, Any]]:
    """Plan every imported problem with every planner, interleaved per problem, in this (warm) process:
    one row per (problem, planner) with status, planning time (wall, as the planner measures it) and
    CPU time [s]. Problems that do not import are rows with status 'refused'. `seed` + the problem's
    index is each plan's seed."""
    from ..planners import make_planner

    sets = load_mbm(per_scene)
    total = sum(len(v) for v in sets.values())
    rows, done = [], 0
    for scene, problems in sets.items():
        for index, problem in enumerate(problems):
            done += 1
            if problem.scenario is None:
                rows += [{"scene": scene, "problem": problem.name, "planner": p, "status": "refused",
                          "planning_time_s": np.nan, "plan_cpu_time_s": np.nan, "message": problem.refused}
                         for p in planners]
                continue
            s = problem.scenario
            context = s.context(backend="fast")
            context.validation  # built once per context before any clock runs (else the first planner's CPU time has it)
            for name in planners:
                planner = make_planner(name, context)
                c0 = time.process_time()
                result = planner.plan(s.start, s.goal, time_limit_s=time_limit_s, seed=seed + index)
                rows.append({"scene": scene, "problem": problem.name, "planner": name, "status": result.status.value,
                             "planning_time_s": result.planning_time_s, "plan_cpu_time_s": time.process_time() - c0,
                             "message": result.message})
            if progress is not None:
                progress(done, total)
    return rows


def summarise(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per planner: solved / problems, median and 95th percentile of planning time over the solved
    problems [s] (the field's way), and the count of each other status."""
    out = []
    for name in dict.fromkeys(r["planner"] for r in rows):
        mine = [r for r in rows if r["planner"] == name]
        solved = np.array([r["planning_time_s"] for r in mine if r["status"] == "solved"])
        cpu = np.array([r["plan_cpu_time_s"] for r in mine if r["status"] == "solved"])
        others: dict[str, int] = {}
        for r in mine:
            if r["status"] != "solved":
                others[r["status"]] = others.get(r["status"], 0) + 1
        out.append({"planner": name, "solved": len(solved), "problems": len(mine),
                    "median_s": float(np.median(solved)) if len(solved) else np.nan,
                    "p95_s": float(np.percentile(solved, 95)) if len(solved) else np.nan,
                    "median_cpu_s": float(np.median(cpu)) if len(cpu) else np.nan, "failures": others})
    return out


@dataclass(frozen=True)
class EndpointCounts:
    """Per scene: problems imported, and starts and goals valid on the exact geometry (no padding) of
    the meshes (python-fcl) and of the sphere model (fast backend); `sphere_only` names every start or
    goal the meshes reject while the spheres accept it, with the meshes' contact (never dropped), and
    `mesh_only` the reverse, with the sphere that touches."""

    scene: str
    problems: int
    imported: int
    valid_meshes: int
    valid_spheres: int
    sphere_only: tuple[str, ...]
    mesh_only: tuple[str, ...]


def endpoint_counts(per_scene: int | None = None) -> list[EndpointCounts]:
    """`EndpointCounts` of every scene of the shipped set (its first `per_scene` problems)."""
    from ..collision import CollisionChecker

    out = []
    for scene, problems in load_mbm(per_scene, padding_m=0.0).items():
        valid = {"fcl": 0, "fast": 0}
        sphere_only, mesh_only = [], []
        imported = [p for p in problems if p.scenario is not None]
        for problem in imported:
            s = problem.scenario
            checkers = {b: CollisionChecker(s.robot, s.scene, s.attached, backend=b) for b in ("fcl", "fast")}
            for which, q in (("start", s.start), ("goal", s.goal)):
                verdict = {b: c.is_valid(q) for b, c in checkers.items()}
                for b in verdict:
                    valid[b] += verdict[b]
                if verdict["fast"] and not verdict["fcl"]:
                    sphere_only.append(f"{problem.name} {which}: {checkers['fcl'].explain_invalid(q)}")
                elif verdict["fcl"] and not verdict["fast"]:
                    mesh_only.append(f"{problem.name} {which}: {checkers['fast'].explain_invalid(q)}")
        out.append(EndpointCounts(scene, len(problems), len(imported), valid["fcl"], valid["fast"], tuple(sphere_only),
                                  tuple(mesh_only)))
    return out


@dataclass(frozen=True)
class SceneAgreement:
    """The sphere model (fast backend) against the meshes (python-fcl) on one MBM scene: `compare_backends`
    of uniform states and of states near each of the scene's first problems' goals (grasps at contact
    range, where the two models differ most)."""
    scene: str
    uniform: dict[str, float]
    near_goals: dict[str, float]


def mbm_agreement(samples: int = 10000, seed: int = 0, problems: int = 1) -> list[SceneAgreement]:
    """`SceneAgreement` of every MBM scene: `samples` uniform states on its first problem's obstacles,
    and `samples` split over the goals of its first `problems` problems (normal, 0.05 rad, around each);
    no padding (the sphere model as the field checks it)."""
    from ..collision._throughput import compare_backends

    out = []
    for scene, loaded in load_mbm(problems, padding_m=0.0).items():
        imported = [p.scenario for p in loaded if p.scenario is not None]
        if not imported:
            continue
        uniform = compare_backends(imported[0].checker(backend="fast"), samples=samples, seed=seed)
        near: dict[str, float] = {}
        share = max(1, samples // len(imported))
        for k, s in enumerate(imported):
            part = compare_backends(s.checker(backend="fast"), samples=share, seed=seed + 1 + k, around=s.goal)
            for key in ("samples", "agree", "reference_valid", "misses", "false_positives"):
                near[key] = near.get(key, 0) + part[key]
        near["false_positive_rate"] = near["false_positives"] / max(1, near["reference_valid"])
        near["invalid_fraction"] = 1.0 - near["reference_valid"] / max(1, near["samples"])
        out.append(SceneAgreement(scene, uniform, near))
    return out
