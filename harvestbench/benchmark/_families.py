"""Scenario families: planning problems built in code from a seeded greenhouse row, or read from a
folder of MoveIt scenes and requests (MotionBenchMaker's layout).

A family member is named by a reference string, so that a trial can be matched and rebuilt:
``row:SEED:LENGTH_M:FRUIT:LEG`` with LEG one of the planned legs of the pick cycle: 'approach'
(home -> pre-grasp, the fruit an obstacle), 'retreat' (the end of the straight grasp line -> the
crate, carrying the fruit at the carry speed scale) or 'home' (crate -> home). The problems are the
harvest task's own (`harvestbench.harvest.prepare_pick` with the cycle's default settings and the
row's seed as the cycle's seed), so a family benchmarks exactly what `harvestbench harvest-row
--seed SEED` moves through with its default settings. Fruits that cannot be picked (out of reach,
every posture colliding) give no problem; `ScenarioResolver.skipped_fruits` says why (the spec records
it).

A MoveIt family member is ``moveit:ROBOT:PADDING_M:PROBLEM:FOLDER``: the sceneNNNN.yaml /
requestNNNN.yaml pair of PROBLEM (FOLDER-NNNN) in FOLDER, imported for ROBOT with that padding
(`harvestbench._moveit`); problems that do not import are skipped with their reason.
"""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from .._errors import HarvestBenchError
from ..harvest import PLANNED_LEGS as LEGS
from .._scenario import Scenario, load_scenario

log = logging.getLogger(__name__)

ROW_PREFIX = "row:"
MOVEIT_PREFIX = "moveit:"
PERCEIVED_PREFIX = "perceived:"
DEFAULT_LEGS = ("approach", "retreat")

@dataclass(frozen=True)
class RowReference:
    """A problem of a generated greenhouse row: ``row:SEED:LENGTH_M:FRUIT:LEG`` (its text: `str()`)."""

    seed: int
    length_m: float
    fruit: str
    leg: str

    def __str__(self) -> str:
        return f"{ROW_PREFIX}{self.seed}:{self.length_m:g}:{self.fruit}:{self.leg}"

    @property
    def name(self) -> str:
        """The table name: row<seed>-<fruit>-<leg>."""
        return f"row{self.seed}-{self.fruit}-{self.leg}"


@dataclass(frozen=True)
class MoveItReference:
    """A problem of a MoveIt folder: ``moveit:ROBOT:PADDING_M:PROBLEM:FOLDER`` (PROBLEM: FOLDER-NNNN)."""

    robot: str
    padding_m: float
    problem: str
    folder: Path

    def __str__(self) -> str:
        return f"{MOVEIT_PREFIX}{self.robot}:{self.padding_m!r}:{self.problem}:{self.folder}"

    @property
    def name(self) -> str:
        """The table name: the problem's FOLDER-NNNN."""
        return self.problem

    @property
    def number(self) -> str:
        """The NNNN of its sceneNNNN.yaml and requestNNNN.yaml."""
        return self.problem.rsplit("-", 1)[1]

    @property
    def files(self) -> tuple[Path, Path]:
        """Its scene and request files: FOLDER/sceneNNNN.yaml, FOLDER/requestNNNN.yaml."""
        return self.folder / f"scene{self.number}.yaml", self.folder / f"request{self.number}.yaml"


@dataclass(frozen=True)
class PerceivedReference:
    """A perceived version of a scenario: ``perceived:BASE:NOISE_M:PADDING_M:SEED`` (BASE: its table
    name; NOISE_M: the depth noise at 1 m; SEED: the noise's). Built by its spec's family only."""

    base: str
    noise_m: float
    padding_m: float
    seed: int

    def __str__(self) -> str:
        return f"{PERCEIVED_PREFIX}{self.base}:{self.noise_m!r}:{self.padding_m!r}:{self.seed}"

    @property
    def name(self) -> str:
        """The table name: BASE-n<noise>-p<padding>-s<seed>."""
        return f"{self.base}-n{self.noise_m:g}-p{self.padding_m:g}-s{self.seed}"


FamilyReference = RowReference | MoveItReference | PerceivedReference


def parse_reference(ref: str) -> FamilyReference | None:
    """The family member `ref` names, or None where it names a scenario file or shipped scenario; a
    malformed reference is a `HarvestBenchError` that names the expected form (the one parser of
    references)."""
    if ref.startswith(MOVEIT_PREFIX):
        try:
            robot, padding, problem, folder = ref[len(MOVEIT_PREFIX):].split(":", 3)
            reference = MoveItReference(robot, float(padding), problem, Path(folder))
            reference.number
        except (ValueError, IndexError):
            raise HarvestBenchError(f"{ref}: expected moveit:ROBOT:PADDING_M:FOLDER-NNNN:FOLDER") from None
        return reference
    if ref.startswith(PERCEIVED_PREFIX):
        try:
            base, noise, padding, seed = ref[len(PERCEIVED_PREFIX):].rsplit(":", 3)
            return PerceivedReference(base, float(noise), float(padding), int(seed))
        except ValueError:
            raise HarvestBenchError(f"{ref}: expected perceived:BASE:NOISE_M:PADDING_M:SEED") from None
    if ref.startswith(ROW_PREFIX):
        try:
            seed_text, length_text, fruit_name, leg = ref[len(ROW_PREFIX):].split(":")
            reference = RowReference(int(seed_text), float(length_text), fruit_name, leg)
        except ValueError:
            raise HarvestBenchError(f"{ref}: expected row:SEED:LENGTH_M:FRUIT:LEG") from None
        if leg not in LEGS:
            raise HarvestBenchError(f"{ref}: leg '{leg}' is not one of {', '.join(LEGS)}")
        return reference
    return None


def row_reference(seed: int, length_m: float, fruit: str, leg: str) -> str:
    return str(RowReference(seed, length_m, fruit, leg))


def is_family_reference(ref: str) -> bool:
    """Whether `ref` names a generated or imported family member rather than a scenario file."""
    return ref.startswith((ROW_PREFIX, MOVEIT_PREFIX, PERCEIVED_PREFIX))


def moveit_reference(robot: str, padding_m: float, problem: str, folder: Path) -> str:
    return str(MoveItReference(robot, padding_m, problem, folder))


def reference_name(ref: str) -> str:
    """The table name of a scenario reference (a file's stem, row<seed>-<fruit>-<leg>, or a MoveIt
    problem's FOLDER-NNNN)."""
    reference = parse_reference(ref)
    return Path(ref).stem if reference is None else reference.name


class ScenarioResolver:
    """The scenarios of references: scenario files and shipped names loaded as they are asked for,
    family members built once and kept (with why a fruit gives no problem, or a MoveIt problem does
    not import). A benchmark spec owns one (`BenchSpec.resolver`); a trial process gets one holding
    the scenario its parent sent. `scenarios`: references already resolved, {reference: scenario}."""

    def __init__(self, scenarios: dict[str, Scenario] | None = None) -> None:
        self._resolved: dict[str, Scenario | None] = dict(scenarios or {})
        self._skipped: dict[tuple[int, float, str], str] = {}
        self._refused: dict[str, str] = {}

    def resolve(self, ref: str) -> Scenario:
        """The scenario of a file path / shipped name, or of a family reference (an error says why a
        family member has none)."""
        if not is_family_reference(ref):
            return load_scenario(ref)
        scenario = self.resolved(ref)
        if scenario is None and ref.startswith(PERCEIVED_PREFIX):
            raise HarvestBenchError(f"{ref}: a perceived scene is made by its spec's family (the camera, the noise), "
                                    "not from its name: read the spec again to rebuild it")
        if scenario is None and ref.startswith(MOVEIT_PREFIX):
            raise HarvestBenchError(f"{ref}: this MoveIt problem does not import: {self._refused.get(ref, '')}")
        if scenario is None:
            row = parse_reference(ref)
            why = self._skipped.get((row.seed, row.length_m, row.fruit), "")
            raise HarvestBenchError(f"{ref}: this fruit cannot be picked: {why}")
        return scenario

    def resolved(self, ref: str) -> Scenario | None:
        """The scenario of a family reference (built once), or None if its fruit cannot be picked or its
        MoveIt problem does not import."""
        if ref not in self._resolved:
            if ref.startswith(PERCEIVED_PREFIX):
                return None
            if ref.startswith(MOVEIT_PREFIX):
                self._resolved[ref] = self._moveit_problem(ref)
            else:
                self._resolved[ref] = self._row_problem(ref)
        return self._resolved[ref]

    def greenhouse_row_family(self, seed: int, length_m: float = 1.6,
                              legs: tuple[str, ...] = DEFAULT_LEGS) -> list[str]:
        """References of every problem of a generated row: each pickable fruit, each leg asked for."""
        for leg in legs:
            if leg not in LEGS:
                raise HarvestBenchError(f"greenhouse_row family: leg '{leg}' is not one of {', '.join(LEGS)}")
        from ..harvest import generate_row

        refs = []
        for item in generate_row(seed, length_m).fruits:
            for leg in legs:
                ref = row_reference(seed, length_m, item.fruit.name, leg)
                if self.resolved(ref) is not None:
                    refs.append(ref)
        return refs

    def skipped_fruits(self, seed: int, length_m: float) -> dict[str, str]:
        """{fruit: why it gives no problem} for the fruits of a row that `greenhouse_row_family` skipped."""
        return {fruit: why for (s, l, fruit), why in self._skipped.items() if s == seed and l == length_m}

    def moveit_family(self, folder: Path, robot: str, padding_m: float = 0.0,
                      count: int | None = None) -> tuple[list[str], dict[str, str], dict[str, list[str]]]:
        """(references of the problems of a MoveIt folder that import, {problem: why refused},
        {problem: notes}) for `robot` (a shipped name or a path); the first `count` problems where given."""
        from .._moveit import moveit_folder
        from .._robot import load_robot

        refs, skipped, notes = [], {}, {}
        for problem in moveit_folder(folder, load_robot(robot), padding_m, count):
            if problem.scenario is None:
                skipped[problem.name] = problem.refused
                continue
            ref = moveit_reference(robot, padding_m, problem.name, folder)
            self._resolved[ref] = problem.scenario
            refs.append(ref)
            if problem.notes:
                notes[problem.name] = problem.notes
        return refs, skipped, notes

    def perceived_family(self, base: str, cameras: list, noises_m: list[float], paddings_m: list[float],
                         seeds: int, *, exponent: float = 2.0, dropout: float = 0.0, known_kinds=None,
                         point_radius_m: float = 0.005, voxel_m: float | None = 0.02, name: str | None = None,
                         truth_planner: str = "rrt_connect_native", truth_limit_s: float = 5.0) -> list[str]:
        """References of `base` (a scenario file or name) as `cameras` perceive it, for every noise level
        (`DepthNoise.sigma_at_1m_m` [m]), padding [m] and noise seed 0 .. seeds - 1, built here (the
        camera captures once a noise level and seed), named after `name` (default: the scenario's).
        Whether the true problem is solvable (for the rows' 'refused, feasible in truth') is
        `truth_planner`'s answer on it in `truth_limit_s`."""
        from ..perception import DepthNoise
        from ..perception._perceived import KNOWN_KINDS, perceived_scenario, seen_cloud
        from ..planners import make_planner

        truth = load_scenario(base)
        solved = make_planner(truth_planner, truth.context()).plan(truth.start, truth.goal,
                                                                   time_limit_s=truth_limit_s, seed=0).success
        truth = dataclasses.replace(truth, truth_solvable=solved)
        known = KNOWN_KINDS if known_kinds is None else tuple(known_kinds)
        refs = []
        for noise in noises_m:
            for seed in range(seeds):
                cloud = seen_cloud(truth.scene, cameras, DepthNoise(noise, exponent, dropout, seed), known,
                                   point_radius_m, voxel_m)  # captured once, grown by each padding below
                for padding in paddings_m:
                    r = PerceivedReference(name or truth.name, float(noise), float(padding), seed)
                    self._resolved[str(r)] = perceived_scenario(truth, cloud, padding, known, r.name)
                    refs.append(str(r))
        return refs

    def _moveit_problem(self, ref: str) -> Scenario | None:
        from .._moveit import import_moveit
        from .._robot import load_robot

        r = parse_reference(ref)
        found = import_moveit(*r.files,
                              load_robot(r.robot), r.problem, r.padding_m)
        if found.scenario is None:
            self._refused[ref] = found.refused
        return found.scenario

    def _row_problem(self, ref: str) -> Scenario | None:
        r = parse_reference(ref)
        seed, length_m, fruit_name, leg_name = r.seed, r.length_m, r.fruit, r.leg
        problem = _pick_problem(seed, length_m, fruit_name)
        if problem is None:
            raise HarvestBenchError(f"{ref}: row {seed} has no fruit '{fruit_name}'")
        if not problem.ready:
            self._skipped[(seed, length_m, fruit_name)] = f"{problem.outcome}: {problem.reason}"
            return None
        leg = problem.leg(leg_name)
        c = leg.context
        return Scenario(name=r.name, path=None, robot=c.robot, scene=c.scene, start=leg.start,
                        goal=leg.goal, attached=c.attached, resolution=c.resolution, padding_m=c.padding_m,
                        speed_scale=c.speed_scale, description=f"generated: row {seed}, {fruit_name}, {leg_name}")


@lru_cache(maxsize=32)
def _pick_problem(seed: int, length_m: float, fruit_name: str):
    """The harvest task's pick problem of one fruit (shared by its legs), or None without that fruit."""
    from ..harvest import ROW_ROBOT, CycleSettings, generate_row, prepare_pick
    from .._robot import load_robot

    row = generate_row(seed, length_m)
    item = next((f for f in row.fruits if f.fruit.name == fruit_name), None)
    return None if item is None else prepare_pick(load_robot(ROW_ROBOT), row, item, CycleSettings(seed=seed))
