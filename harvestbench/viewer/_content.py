"""What a viewer shows, independent of how it is drawn: the scene, and clips of robot motion.

A `ViewContent` holds a robot and a static scene, and one or more `Clip`s (a trial's trajectory, or
each fruit's pick cycle of a harvest row). A clip is a sequence of `Segment`s (one per leg: the robot
placed at its vehicle stop, carrying what it carries), its start and goal postures, the obstacles
shown only with it (the vehicle at its stop), and the contacts of an invalid start or goal.
Builders: `scenario_content` (plans the scenario), `trial_content` (a trial of a benchmark run,
its stored path re-parametrised as the trial did) and `row_content` (a simulated harvest row).
"""

from __future__ import annotations

import difflib
import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._errors import HarvestBenchError
from .._fields import real_array
from .._robot import Robot
from .._scenario import Scenario, load_scenario
from .._scene import AttachedObject, Obstacle, Scene
from ..collision import Contact

log = logging.getLogger(__name__)

#: a row's fruit that no pick attempted
NOT_ATTEMPTED_COLOUR = "#d9d9d9"
#: names of the row figure's outcome colours, for the legend
COLOUR_NAMES = {"#2ca02c": "green", "#7f7f7f": "grey", "#d62728": "red", "#ff7f0e": "orange", "#9467bd": "purple",
                "#8c564b": "brown"}


@dataclass(frozen=True, eq=False)
class Segment:
    """A stretch of motion with one robot placement: `positions` (T, dof) [rad | m] at `times` (T,)
    [s from the segment's start], carrying `attached` (None: nothing)."""

    name: str
    robot: Robot
    times: np.ndarray
    positions: np.ndarray
    attached: AttachedObject | None = None

    @property
    def duration(self) -> float:
        return float(self.times[-1] - self.times[0]) if len(self.times) else 0.0


@dataclass(frozen=True, eq=False)
class Clip:
    """One motion to play: `segments` back to back; `start` and `goal` (dof,) the postures shown as
    ghosts (of the first and last segment's robot); `obstacles` shown only with this clip;
    `contacts` [(where: 'start' | 'goal', Contact)] of an invalid start or goal; `info` a line for people;
    `carried` the scene obstacle hidden while a segment carries an object (the picked fruit)."""

    label: str
    segments: tuple[Segment, ...]
    start: np.ndarray
    goal: np.ndarray
    obstacles: tuple[Obstacle, ...] = ()
    contacts: tuple[tuple[str, Contact], ...] = ()
    info: str = ""
    carried: str = ""

    @property
    def duration(self) -> float:
        """Length of the clip [s]."""
        return float(sum(s.duration for s in self.segments))

    def at(self, t: float) -> tuple[Segment, np.ndarray]:
        """The segment playing at time `t` [s] (clipped to [0, duration]) and the posture (dof,) there,
        linearly interpolated between samples."""
        t = min(max(float(t), 0.0), self.duration)
        for segment in self.segments:
            if t <= segment.duration or segment is self.segments[-1]:
                local = segment.times[0] + min(t, segment.duration)
                q = np.array([np.interp(local, segment.times, segment.positions[:, j])
                              for j in range(segment.positions.shape[1])])
                return segment, q
            t -= segment.duration
        raise AssertionError("a clip has at least one segment")

    def picked(self, segment: Segment) -> bool:
        """Whether `carried` is gone from its place during `segment`: from the first segment that
        carries an object on (the fruit is in the gripper, then in the crate)."""
        first = next((i for i, s in enumerate(self.segments) if s.attached is not None), None)
        return first is not None and self.segments.index(segment) >= first

    def tool_path(self) -> np.ndarray:
        """World positions (P, 3) [m] of the tool-centre point at every sample of every segment."""
        return np.vstack([[s.robot.tcp_pose(q)[:3, 3] for q in s.positions] for s in self.segments])


@dataclass(frozen=True, eq=False)
class ViewContent:
    """Everything a viewer shows: `robot` and `scene` (static obstacles), the `clips` to choose from,
    `colours` that override an obstacle's kind colour by its name (fruits by outcome), a `title` and
    `notes` (markdown lines); for a perceived scene, the `truth` (drawn see-through) and the camera's
    `points` (N, 3) [m] that `scene` holds as boxes."""

    title: str
    robot: Robot
    scene: Scene
    clips: tuple[Clip, ...]
    colours: dict[str, str] = field(default_factory=dict)
    notes: tuple[str, ...] = ()
    truth: Scene | None = None
    points: np.ndarray | None = None


def _perceived_note(s: Scenario) -> str:
    points = 0 if s.seen_points is None else len(s.seen_points)
    return f"planned on what a camera saw ({points:,} points, as boxes); the true scene see-through"


def _contacts(checker, start: np.ndarray, goal: np.ndarray) -> tuple[tuple[str, Contact], ...]:
    return tuple((where, c) for where, q in (("start", start), ("goal", goal)) for c in checker.contacts(q))


def _rest(robot: Robot, q: np.ndarray, attached: AttachedObject | None, name: str = "rest") -> Segment:
    return Segment(name, robot, np.zeros(1), np.asarray(q, dtype=float)[None, :], attached)


def _trajectory_segment(name: str, robot: Robot, trajectory, path: np.ndarray, attached) -> tuple[Segment, str]:
    """A segment of the trajectory's samples; where parametrisation failed, the path at a uniform
    1 rad/s (said in the returned note) so that the motion can still be looked at."""
    if trajectory is not None and len(trajectory.times) > 1:
        note = "" if trajectory.success else f"trajectory {trajectory.status.value}: {trajectory.message}"
        return Segment(name, robot, np.asarray(trajectory.times), np.asarray(trajectory.positions), attached), note
    steps = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))]
    return (Segment(name, robot, steps, np.asarray(path, dtype=float), attached),
            "no trajectory: the path is played at 1 rad/s of joint-space length")


def scenario_content(scenario: Scenario | str | Path, planner: str | None = "rrt_connect", *, seed: int = 0,
                     time_limit_s: float = 30.0, smooth: bool = False, backend: str = "fast",
                     options: dict | None = None) -> ViewContent:
    """A scenario's scene with its start and goal, planned by `planner` (None: not planned) and
    time-parametrised (`smooth`: shortcut first). An invalid start or goal is shown with its contacts
    and not planned; a failed plan is shown at the start posture with the planner's message."""
    s = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    ctx = s.context(backend=backend)
    contacts = _contacts(ctx.planning, s.start, s.goal)
    notes = [f"scenario **{s.name}** - robot {s.robot.name}, {len(s.scene)} obstacles"]
    segment = _rest(s.robot, s.start, s.attached, "start")
    path = None
    if contacts:
        notes.append("not planned: " + "; ".join(f"{where}: {c}" for where, c in contacts))
    elif planner is not None:
        from ..pipeline import Problem, post_planning_steps, solve

        solution = solve(Problem(ctx, s.start, s.goal, time_limit_s, seed), planner, post_planning_steps(smooth=smooth),
                         options=options)
        result, trajectory = solution.plan, solution.trajectory
        notes.append(f"{planner} (seed {seed}): {result.status.value} in {result.planning_time_s:.3g} s"
                     + (f" - {result.message}" if not result.success and result.message else ""))
        if result.success:
            path = solution.path
            segment, note = _trajectory_segment("motion", s.robot, trajectory, path, s.attached)
            notes.append(note or f"trajectory {trajectory.duration:.2f} s ({trajectory.method})")
    if s.truth is not None:
        notes.append(_perceived_note(s))
    clip = Clip(s.name, (segment,), s.start, s.goal, contacts=contacts, info=notes[-1])
    return ViewContent(s.name, s.robot, s.scene, (clip,), notes=tuple(notes), truth=s.truth, points=s.seen_points)


def trial_content(run_dir: str | Path, trial_id: str | None = None) -> ViewContent:
    """A trial of the benchmark run in `run_dir`: its scenario (rebuilt from the run's spec), its stored
    path and the trajectory the trial computed: re-parametrised (deterministic) from the path it
    followed (the row's `trajectory_path` where the trial smoothed, else its `path`). `trial_id` is
    'SCENARIO|PLANNER_LABEL|SEED' (None: the run's only trial, or an error that lists the ids). A path
    of an unsolved trial (approximate, failing re-validation) is shown, and said to be no solution."""
    from ..benchmark._families import PERCEIVED_PREFIX, ScenarioResolver, parse_reference, reference_name
    from ..benchmark._store import META_FILE, RunStore, changed_scenarios
    from ..benchmark._summary import measured
    from ..trajectory import time_parametrize

    store = RunStore(run_dir)
    meta = store.meta()
    rows = {row["trial_id"]: row for row in store.rows()}
    if trial_id is None and len(rows) == 1:
        trial_id = next(iter(rows))
    if trial_id not in rows:
        raise HarvestBenchError(f"{run_dir}: {_unknown_trial(trial_id, list(rows))}")
    row = rows[trial_id]
    refs = [ref for ref in meta.get("spec", {}).get("scenarios", []) if reference_name(ref) == row["scenario"]]
    ref = refs[0] if refs else row["scenario"]
    try:
        resolver = ScenarioResolver()
        if ref.startswith(PERCEIVED_PREFIX):  # made by its spec's family: that family builds it again
            from ..benchmark._spec import spec_from_mapping

            family = next((f for f in meta.get("spec", {}).get("families", []) if ref in f.get("members", ())), None)
            if family is None:
                raise HarvestBenchError("no family of the run's spec made it")
            family = {k: v for k, v in family.items() if k not in ("members", "skipped", "notes")}
            reference = parse_reference(ref)  # only its own noise level and padding (and the seeds up to its)
            family.update(noise_m=[reference.noise_m], padding_m=[reference.padding_m], noise_seeds=reference.seed + 1)
            resolver = spec_from_mapping({"name": "view", "families": [family], "planners": ["astar"], "runs": 1},
                                         source=str(Path(run_dir) / META_FILE)).resolver
        scenario = resolver.resolve(ref)
    except HarvestBenchError as exc:
        raise HarvestBenchError(f"{run_dir}: the run's scenario '{ref}' ({META_FILE}, spec.scenarios; a relative "
                                f"file, in runs before files were stored resolved, is read from the current folder) "
                                f"cannot be loaded: {exc}") from None
    ctx = scenario.context(backend=row.get("backend") or "fast")
    edited = ref in changed_scenarios(meta)
    if edited:
        log.warning("%s: the scenario file %s changed since the run (its bytes are not those the run read): the "
                    "replay shows the file as it is now", run_dir, ref)
    changed = f" (its scenario file {Path(ref).name} has changed since the run: shown as it is now)" if edited else ""
    notes = [f"run **{Path(run_dir).name}**, trial {trial_id}{changed}",
             f"{row['planner_label']}: {row['status']} in {measured(row.get('planning_time_s')):.3g} s"
             + (f" - {row['message']}" if row.get("message") and not row.get("success") else "")]
    segment = _rest(scenario.robot, scenario.start, scenario.attached, "start")
    followed = row.get("trajectory_path") or row.get("path")
    if followed:
        where = f"{store.trials_path}: trial {trial_id}: its {'trajectory_path' if row.get('trajectory_path') else 'path'}"
        path = real_array(followed, where, HarvestBenchError)
        if path.ndim != 2 or path.shape[1] != scenario.robot.dof or not np.all(np.isfinite(path)):
            raise HarvestBenchError(f"{where}: expected finite waypoints of {scenario.robot.dof} joint values, got an "
                                    f"array of shape {path.shape}")
        trajectory = time_parametrize(ctx, path)
        segment, note = _trajectory_segment("motion", scenario.robot, trajectory, path, scenario.attached)
        if not row.get("success"):
            note = f"NOT a solution ({row['status']}): its path played as a motion" + (f"; {note}" if note else "")
        elif row.get("trajectory_status") is None:
            note = note or f"trajectory {trajectory.duration:.2f} s (the trial computed none; parametrised here)"
        elif row.get("trajectory_path") is None and _smoothed(meta.get("spec", {}), row["planner_label"]):
            note = note or (f"trajectory {trajectory.duration:.2f} s of the unsmoothed path (the trial smoothed it: "
                            f"{measured(row.get('trajectory_duration_s')):.2f} s; its run predates storing the "
                            "smoothed path)")
        notes.append(note or f"trajectory {trajectory.duration:.2f} s (re-parametrised from the path it followed)")
    if scenario.truth is not None:
        notes.append(_perceived_note(scenario))
    contacts = _contacts(ctx.planning, scenario.start, scenario.goal)
    clip = Clip(trial_id, (segment,), scenario.start, scenario.goal, contacts=contacts, info=notes[-1])
    return ViewContent(f"{row['scenario']} - {row['planner_label']} seed {row['seed']}", scenario.robot,
                       scenario.scene, (clip,), notes=tuple(notes), truth=scenario.truth, points=scenario.seen_points)


def _smoothed(spec: dict, label: str) -> bool:
    """Whether the run's spec (meta.json) smoothed the trajectories of planner `label`."""
    planners = [p for p in spec.get("planners", []) if (p.get("label") or p.get("planner")) == label]
    own = planners[0].get("smooth") if planners else None
    return bool(spec.get("smooth", False) if own is None else own)


def _unknown_trial(trial_id: str | None, ids: list[str]) -> str:
    """Why `trial_id` names no trial of `ids`, with the nearest ids (or the first ones)."""
    if not ids:
        return "the run has no trials yet"
    if trial_id is None:
        head = "pass --trial SCENARIO|PLANNER_LABEL|SEED"
        shown = ids[:8]
    else:
        head = f"no trial '{trial_id}'" + ("" if "|" in trial_id else " (ids are SCENARIO|PLANNER_LABEL|SEED; quote "
                                                                    "them in the shell, | is its pipe)")
        shown = difflib.get_close_matches(trial_id, ids, n=8, cutoff=0.0)
    more = f" (of {len(ids)}; all in trials.jsonl)" if len(ids) > len(shown) else ""
    return f"{head}; {'nearest' if trial_id else 'its'} trials: {', '.join(shown)}{more}"


def row_content(result) -> ViewContent:
    """A simulated harvest row (`harvest.simulate_row`'s `RowResult`): the crop, fruits coloured by
    outcome (the palette of the row figure, `harvest._figures.OUTCOME_COLOURS`), and one clip per fruit whose pick moved the arm: its legs back to back,
    with the vehicle at the fruit's stop."""
    from ..harvest._figures import OUTCOME_COLOURS

    row = result.row
    crop_names = {o.name for o in row.crop}
    colours, clips = {}, []
    for pick in result.picks:
        colours[pick.fruit] = OUTCOME_COLOURS.get(pick.outcome, NOT_ATTEMPTED_COLOUR)
        legs = [leg for leg in pick.legs if leg.trajectory is not None and leg.context is not None]
        if not legs:
            continue
        segments = tuple(_trajectory_segment(leg.name, leg.context.robot, leg.trajectory, leg.trajectory.path,
                                             leg.context.attached)[0] for leg in legs)
        vehicle = tuple(o for o in legs[0].context.scene if o.name not in crop_names)
        info = (f"{pick.fruit} ({pick.category}): {pick.outcome}" + (f" - {pick.reason}" if pick.reason else "")
                + f"; cycle {pick.cycle_time_s:.1f} s, legs " + ", ".join(f"{s.name} {s.duration:.1f} s" for s in segments))
        clips.append(Clip(f"{pick.fruit}: {pick.outcome}", segments, segments[0].positions[0],
                          segments[-1].positions[-1], obstacles=vehicle, info=info,
                          carried=pick.fruit))
    if not clips:
        raise HarvestBenchError(f"row seed {row.seed}: no pick moved the arm; nothing to replay")
    for name in (f.fruit.name for f in row.fruits):
        colours.setdefault(name, NOT_ATTEMPTED_COLOUR)
    summary = result.summary()
    notes = (f"row seed {row.seed}, {row.length_m:g} m: {summary['harvested']}/{summary['fruits']} harvested, "
             f"median cycle {summary['cycle_time_median_s']:.1f} s",
             "fruits by outcome: " + ", ".join(f"{o.replace('_', ' ')} {COLOUR_NAMES.get(c, c)}"
                                               for o, c in OUTCOME_COLOURS.items()) + ", not attempted light grey")
    robot = clips[0].segments[0].robot
    return ViewContent(f"harvest row {row.seed}", robot, Scene(row.crop), tuple(clips), colours, notes)
