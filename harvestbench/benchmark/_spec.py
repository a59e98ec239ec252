"""Benchmark specifications: YAML files or flags -> a validated list of trials.

A spec (YAML) has: name, scenarios (files or shipped names, relative to the spec file), families
(generated scenarios, e.g. `{type: greenhouse_row, seed: 0, length_m: 1.6, legs: [approach, retreat]}`, or
a folder of MoveIt scenes and requests, `{type: moveit, dir: FOLDER, robot: panda, padding_m: 0}`),
planners (names, or `{planner, label, options, smooth}` so one planner can appear twice), runs (seeds per
scenario x planner), seed (the first), time_limit_s, simplify_s, trajectory, smooth, workers,
backend ('fcl' or 'fast': the checker every trial uses), imports (modules or .py files that register
your own planners, imported before anything is checked).
Everything is checked before any trial runs; an unknown key is an error that names it.
"""

from __future__ import annotations

import copy
import hashlib
import json
import logging
import re
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from .._fields import Fields, describe, is_regular_file, load_yaml_mapping, short
from .._errors import HarvestBenchError
from .._limits import (DEFAULT_MEMORY_MB, MAX_MEMORY_MB, MAX_NAME_CHARS, MAX_PADDING_M, MAX_ROW_LENGTH_M, MAX_RUNS,
                       MAX_SEED, MAX_TIME_LIMIT_S, MAX_TRIALS, MAX_WORKERS, MIN_MEMORY_MB)
from ..collision import BACKENDS, DEFAULT_BACKEND
from ..planners._options import build_options
from ..planners._registry import planner_entry
from .._scenario import load_scenario, resolve_scenario_path
from ._families import DEFAULT_LEGS, ScenarioResolver, is_family_reference, reference_name
from ._trial import TrialSpec


log = logging.getLogger(__name__)


class BenchSpecError(HarvestBenchError):
    """A benchmark spec that names an unknown planner, option, scenario or field."""


@dataclass(frozen=True)
class PlannerConfig:
    """A planner in a benchmark: registry name, table label and options."""

    planner: str
    label: str
    options: dict[str, Any] = field(default_factory=dict)
    smooth: bool | None = None  # None: the spec's setting


@dataclass(frozen=True)
class BenchSpec:
    """A validated benchmark: every scenario exists, every planner and option is known."""

    name: str
    scenarios: tuple[str, ...]
    planners: tuple[PlannerConfig, ...]
    runs: int = 3
    seed: int = 0
    time_limit_s: float = 5.0
    simplify_s: float = 0.0
    trajectory: bool = True
    smooth: bool = False
    workers: int = 1
    families: tuple[dict[str, Any], ...] = ()
    backend: str = DEFAULT_BACKEND
    imports: tuple[str, ...] = ()
    memory_limit_mb: int = DEFAULT_MEMORY_MB
    #: the scenarios of its references (family members built once, while the spec is read)
    resolver: ScenarioResolver = field(default_factory=ScenarioResolver, compare=False, repr=False)

    def trials(self) -> list[TrialSpec]:
        """Every trial, scenario-major, in a fixed order."""
        return [TrialSpec(scenario=sc, planner=p.planner, seed=self.seed + k, time_limit_s=self.time_limit_s,
                          options=dict(p.options), label=p.label, simplify_s=self.simplify_s,
                          trajectory=self.trajectory, smooth=self.smooth if p.smooth is None else p.smooth,
                          backend=self.backend, memory_limit_mb=self.memory_limit_mb)
                for sc in self.scenarios for p in self.planners for k in range(self.runs)]

    def to_dict(self) -> dict[str, Any]:
        d = {f.name: copy.deepcopy(getattr(self, f.name)) for f in fields(self) if f.name != "resolver"}
        d["planners"] = [asdict(p) for p in self.planners]
        return d

    def to_mapping(self) -> dict[str, Any]:
        """The spec as the mapping `spec_from_mapping` reads (families without their members)."""
        return {
            "name": self.name, "imports": list(self.imports),
            "scenarios": [s for s in self.scenarios if not any(s in f["members"] for f in self.families)],
            "families": [{k: v for k, v in f.items() if k not in ("members", "skipped", "notes")} for f in self.families],
            "planners": [{"planner": p.planner, "label": p.label, "options": dict(p.options),
                          **({"smooth": p.smooth} if p.smooth is not None else {})} for p in self.planners],
            "runs": self.runs, "seed": self.seed, "time_limit_s": self.time_limit_s, "simplify_s": self.simplify_s,
            "trajectory": self.trajectory, "smooth": self.smooth, "workers": self.workers, "backend": self.backend,
            "memory_limit_mb": self.memory_limit_mb,
        }

    def with_overrides(self, *, scenarios: list[str] | None = None, planners: list[str] | None = None,
                       options: dict[str, Any] | None = None, smooth: str | bool | None = None,
                       source: str = "<flags>", **settings: Any) -> "BenchSpec":
        """A new, validated spec with command-line style overrides.

        scenarios : replace the scenarios (files or shipped names; families are kept only when no
            scenarios are given). planners : replace the planners (registry names, default options).
        options : option values applied to every selected planner that has the option; an option
            that none of them has is an error that names it and the planners.
        smooth : True / 'yes' (smooth every trial's trajectory) or 'both' (each planner with and
            without smoothing, under two labels). settings : runs, seed, time_limit_s, simplify_s,
            trajectory, workers, backend (None leaves a value as it is).
        """
        data = self.to_mapping()
        if scenarios:
            data["scenarios"], data["families"] = list(scenarios), []
        if planners:
            data["planners"] = [{"planner": name} for name in planners]
        if options:
            data["planners"] = _apply_options(data["planners"], options, source)
        if smooth == "both":
            data["planners"] = [dict(p, smooth=flag, label=p.get("label", p["planner"]) + ("+smooth" if flag else ""))
                                for p in data["planners"] for flag in (False, True)]
        elif smooth in (True, "yes"):
            data["smooth"] = True
        elif smooth not in (None, False):
            raise BenchSpecError(f"{source}: smooth must be 'yes' or 'both', got {smooth!r}")
        unknown = sorted(set(settings) - {"runs", "seed", "time_limit_s", "simplify_s", "trajectory", "workers",
                                          "backend", "name", "memory_limit_mb"})
        if unknown:
            raise BenchSpecError(f"{source}: unknown setting(s) {', '.join(unknown)}")
        data.update({k: v for k, v in settings.items() if v is not None})
        return spec_from_mapping(data, source, resolver=self.resolver)

    def fingerprint(self) -> str:
        """A hash of what determines the trials (not `workers`; scenario files by their table names, so
        that a moved checkout or run folder resumes: their contents are `RunStore`'s fingerprints):
        resuming needs the same one."""
        d = self.to_dict()
        d.pop("workers")
        d["scenarios"] = [s if is_family_reference(s) else reference_name(s) for s in d["scenarios"]]
        return hashlib.sha256(json.dumps(d, sort_keys=True, default=str).encode()).hexdigest()[:16]


def _apply_options(planners: list[dict[str, Any]], options: dict[str, Any], source: str) -> list[dict[str, Any]]:
    """Each option set on the planners that have it; an option that none has is an error naming it."""
    names = [p["planner"] for p in planners]
    fields = {n: set(planner_entry(n).options.__dataclass_fields__) for n in names}
    unmatched = sorted(k for k in options if not any(k in fields[n] for n in names))
    if unmatched:
        known = "; ".join(f"{n}: {', '.join(sorted(fields[n])) or 'none'}" for n in dict.fromkeys(names))
        raise BenchSpecError(f"{source}: option(s) {', '.join(unmatched)} fit none of the selected planners "
                             f"({', '.join(dict.fromkeys(names))}); their options are {known}")
    return [dict(p, options={**p.get("options", {}), **{k: v for k, v in options.items() if k in fields[p["planner"]]}})
            for p in planners]


DEFAULT_SUITE = {
    "name": "default",
    "scenarios": ["paper_2dof", "paper_6dof", "harvest_approach", "harvest_retreat"],
    "planners": ["astar", "rrt_connect", "prm", "bit_star"],
    "runs": 3,
    "time_limit_s": 5.0,
}


def _planners(items: list[Any], where: Fields) -> tuple[PlannerConfig, ...]:
    configs = []
    for i, item in enumerate(items):
        if isinstance(item, str):
            item = {"planner": item}
        pf = Fields(item, where.source, where.path(f"planners[{i}]"), BenchSpecError)
        name = pf.string("planner", max_chars=MAX_NAME_CHARS)
        label = pf.string("label", default=name, max_chars=MAX_NAME_CHARS)
        options = pf.raw("options", default={}) or {}
        if not isinstance(options, dict):
            pf.fail(pf.path("options"), f"expected a mapping of option: value, got {describe(options)}")
        smooth = pf.raw("smooth", default=None)
        if smooth is not None and not isinstance(smooth, bool):
            pf.fail(pf.path("smooth"), f"expected true or false, got {describe(smooth)}")
        pf.finish()
        try:
            build_options(planner_entry(name).options, name, options)
        except HarvestBenchError as exc:
            raise BenchSpecError(f"{where.source}: field '{pf.where}': {exc}") from None
        configs.append(PlannerConfig(name, label, dict(options), smooth))
    labels = [c.label for c in configs]
    duplicate = next((l for l in labels if labels.count(l) > 1), None)
    if duplicate:
        raise BenchSpecError(f"{where.source}: field 'planners': label '{duplicate}' is used twice; "
                             "give each configuration its own label")
    if not configs:
        raise BenchSpecError(f"{where.source}: field 'planners': expected at least one planner")
    return tuple(configs)


def _scenarios(items: list[Any], base: Path | None, where: Fields) -> list[str]:
    out, loaded = [], set()
    for i, item in enumerate(items):
        if not isinstance(item, str):
            where.fail(where.path(f"scenarios[{i}]"), f"expected a scenario file or name, got {describe(item)}")
        candidate = (base / item) if base is not None and is_regular_file(base / item) else Path(item)
        try:
            path = resolve_scenario_path(candidate)
            if path.resolve() not in loaded:
                load_scenario(path)  # every field checked now, not in the first trial
                loaded.add(path.resolve())
        except HarvestBenchError as exc:
            raise BenchSpecError(f"{where.source}: field '{where.path(f'scenarios[{i}]')}': {exc}") from None
        out.append(str(path.resolve()))  # (a run's meta.json names it wherever it is read from)
    return out


def _refuse_repeats(scenarios: list[str], families: tuple[dict, ...], source: str) -> None:
    """A `BenchSpecError` for a scenario listed twice, a family problem given twice, or two scenarios
    that share a table name (trial ids, `--resume` and the tables name a scenario by it)."""
    where_of: dict[str, str] = {}
    entries = [(f"scenarios[{i}]", ref) for i, ref in enumerate(scenarios)]
    entries += [(f"families[{k}]", ref) for k, family in enumerate(families) for ref in family["members"]]
    for field, ref in entries:
        if ref in where_of:
            raise BenchSpecError(f"{source}: field '{field}': {reference_name(ref)!r} ({short(ref)}) is already in "
                                 f"'{where_of[ref]}'; a scenario runs once per planner and seed (raise 'runs' for "
                                 "more seeds)")
        where_of[ref] = field
    named: dict[str, str] = {}
    for field, ref in entries:
        name = reference_name(ref)
        if name in named and named[name] != ref:
            raise BenchSpecError(f"{source}: field '{field}': {short(ref)} and {short(named[name])} share the scenario "
                                 f"name {name!r} (trial ids and tables name scenarios by it); rename one of them")
        named[name] = ref


def _families(items: list[Any], where: Fields, resolver: ScenarioResolver) -> tuple[list[str], tuple[dict, ...]]:
    refs, described, total_length = [], [], 0.0
    for i, item in enumerate(items):
        ff = Fields(item, where.source, where.path(f"families[{i}]"), BenchSpecError)
        kind = ff.string("type", choices=("greenhouse_row", "moveit", "perceived"))
        if kind in ("moveit", "perceived"):
            members, entry = (_moveit_family if kind == "moveit" else _perceived_family)(ff, where, resolver)
            refs += members
            described.append(entry)
            continue
        seed = ff.integer("seed", default=0, low=0, high=MAX_SEED)
        length = ff.number("length_m", default=1.6, positive=True, high=MAX_ROW_LENGTH_M, unit="m")
        legs = tuple(ff.items("legs", default=list(DEFAULT_LEGS), max_items=10))
        for j, leg in enumerate(legs):
            if not isinstance(leg, str):
                ff.fail(ff.path(f"legs[{j}]"), f"expected a leg name, got {describe(leg)}")
        ff.finish()
        total_length += length
        if total_length > MAX_ROW_LENGTH_M:
            raise BenchSpecError(f"{where.source}: field 'families': rows of {total_length:g} m in all; a spec holds at "
                                 f"most {MAX_ROW_LENGTH_M:g} m of generated rows (each fruit is a pick problem "
                                 "to build)")
        try:
            members = resolver.greenhouse_row_family(seed, length, legs)
        except HarvestBenchError as exc:
            raise BenchSpecError(f"{where.source}: field '{ff.where}': {exc}") from None
        refs += members
        described.append({"type": kind, "seed": seed, "length_m": length, "legs": list(legs), "members": members,
                          "skipped": resolver.skipped_fruits(seed, length)})
    return refs, tuple(described)


def _moveit_family(ff: Fields, where: Fields, resolver: ScenarioResolver) -> tuple[list[str], dict[str, Any]]:
    """`{type: moveit, dir: FOLDER, robot: panda, padding_m: 0, count: N}`: the problems of a MoveIt
    folder (relative to the spec file; the first `count` of them where given), those that do not
    import listed with their reasons."""
    folder_text = ff.string("dir", max_chars=4096)
    robot = ff.string("robot", default="panda", max_chars=4096)
    padding = ff.number("padding_m", default=0.0, low=0.0, high=MAX_PADDING_M, unit="m")
    count = ff.integer("count", default=1, low=1, high=100_000) if ff.has("count") else None
    ff.finish()
    folder = Path(folder_text)
    if not folder.is_absolute() and Path(where.source).is_file():
        folder = Path(where.source).parent / folder
    try:
        members, skipped, notes = resolver.moveit_family(folder.resolve(), robot, padding, count)
    except HarvestBenchError as exc:
        raise BenchSpecError(f"{where.source}: field '{ff.where}': {exc}") from None
    if skipped:
        log.warning("MoveIt folder %s: %d of %d problems do not import (see the spec's families)", folder,
                    len(skipped), len(skipped) + len(members))
    entry = {"type": "moveit", "dir": folder_text, "robot": robot, "padding_m": padding}
    if count is not None:  # absent means all (a null would not read back)
        entry["count"] = count
    return members, {**entry, "members": members, "skipped": skipped, "notes": notes}


#: the members of one perceived family at most (noise levels x paddings x noise seeds)
MAX_PERCEIVED_MEMBERS = 2000


def _camera_fields(cf: Fields) -> "DepthCamera":
    from ..perception import DepthCamera

    coordinate = dict(length=3, low=-1000.0, high=1000.0, unit="m")
    eye, target = cf.vector("eye", **coordinate), cf.vector("target", **coordinate)
    settings = {"width_px": cf.integer("width_px", default=160, low=1, high=4000),
                "height_px": cf.integer("height_px", default=120, low=1, high=4000),
                "fov_deg": cf.number("fov_deg", default=70.0, low=1.0, high=170.0, unit="deg"),
                "min_range_m": cf.number("min_range_m", default=0.1, low=0.0, high=100.0, unit="m"),
                "max_range_m": cf.number("max_range_m", default=3.0, positive=True, high=100.0, unit="m")}
    cf.finish()
    try:
        return DepthCamera.looking_at(eye, target, **settings)
    except HarvestBenchError as exc:
        cf.fail(cf.where, str(exc))


def _perceived_family(ff: Fields, where: Fields, resolver: ScenarioResolver) -> tuple[list[str], dict[str, Any]]:
    """`{type: perceived, base: SCENARIO, name: NAME, cameras: [{eye, target, width_px, height_px, fov_deg,
    min_range_m, max_range_m}], noise_m: [...], exponent: 2, dropout: 0, padding_m: [...], noise_seeds: N,
    known_kinds: [...], point_radius_m, voxel_m}`: the scenario (relative to the spec file) planned on
    what the cameras see of it, at every noise level (depth error at 1 m [m]), padding and noise seed,
    its members named after NAME (default: the scenario's); each trial's path re-checked in the true
    scene (`perception.truth_columns`)."""
    from .._scene import OBSTACLE_KINDS
    from ..perception._perceived import KNOWN_KINDS

    base_text = ff.string("base", max_chars=4096)
    label = ff.string("name", max_chars=MAX_NAME_CHARS) if ff.has("name") else None
    camera_items = ff.items("cameras", max_items=16)
    cameras = [_camera_fields(Fields(item, where.source, ff.path(f"cameras[{k}]"), BenchSpecError))
               for k, item in enumerate(camera_items)]
    if not cameras:
        ff.fail(ff.path("cameras"), "expected at least one camera")
    numbers = lambda key, default, high: [ff.check_number(v, ff.path(f"{key}[{k}]"), low=0.0, high=high, unit="m")  # noqa: E731
                                          for k, v in enumerate(ff.items(key, default=default, max_items=100))]
    noises, paddings = numbers("noise_m", [0.0], 1.0), numbers("padding_m", [0.0], MAX_PADDING_M)
    for key, values in (("noise_m", noises), ("padding_m", paddings)):
        if not values:
            ff.fail(ff.path(key), "expected at least one value")
    exponent = ff.number("exponent", default=2.0, low=0.0, high=4.0)
    dropout = ff.number("dropout", default=0.0, low=0.0, high=1.0)
    seeds = ff.integer("noise_seeds", default=1, low=1, high=1000)
    known = ff.items("known_kinds", default=list(KNOWN_KINDS), max_items=len(OBSTACLE_KINDS))
    for k, kind in enumerate(known):
        if kind not in OBSTACLE_KINDS:
            ff.fail(ff.path(f"known_kinds[{k}]"), f"expected one of {', '.join(OBSTACLE_KINDS)}, got {describe(kind)}")
    radius = ff.number("point_radius_m", default=0.005, low=1e-4, high=1.0, unit="m")
    voxel = ff.number("voxel_m", default=0.02, low=1e-4, high=10.0, unit="m")
    ff.finish()
    if len(noises) * len(paddings) * seeds > MAX_PERCEIVED_MEMBERS:
        ff.fail(ff.where, f"{len(noises)} noise levels x {len(paddings)} paddings x {seeds} seeds is more than "
                          f"{MAX_PERCEIVED_MEMBERS} perceived scenes")
    base = Path(base_text)
    if not base.is_absolute() and Path(where.source).is_file() and (Path(where.source).parent / base).is_file():
        base = Path(where.source).parent / base
    try:
        members = resolver.perceived_family(str(base), cameras, noises, paddings, seeds, exponent=exponent,
                                            dropout=dropout, known_kinds=tuple(known), point_radius_m=radius,
                                            voxel_m=voxel, name=label)
    except HarvestBenchError as exc:
        raise BenchSpecError(f"{where.source}: field '{ff.path('base')}': {exc}") from None
    stored = str(base.resolve()) if base.is_file() else base_text  # (a file: wherever the run is read from)
    entry = {"type": "perceived", "base": stored, **({"name": label} if label else {}), "noise_m": noises,
             "exponent": exponent, "dropout": dropout, "padding_m": paddings, "noise_seeds": seeds,
             "known_kinds": list(known), "point_radius_m": radius, "voxel_m": voxel, "cameras": camera_items}
    return members, {**entry, "members": members}


#: plugin files already run in this process, by resolved path (a file registers its planners once)
_PLUGIN_FILES: dict[Path, Any] = {}
PLUGIN_PREFIX = "harvestbench_plugin_"


def import_plugins(names: list[str], base: Path | None = None, source: str = "<flags>") -> None:
    """Import modules (dotted names) or Python files (paths, relative to `base`) that register planners.

    Each file runs once per process, however often a spec naming it is read.
    """
    import importlib
    import importlib.util

    for i, name in enumerate(names):
        path = (base / name) if base is not None and (base / name).is_file() else Path(name)
        try:
            if name.endswith(".py"):
                if not path.is_file():
                    raise FileNotFoundError(f"no file {path}")
                if path.resolve() in _PLUGIN_FILES:
                    continue
                module_spec = importlib.util.spec_from_file_location(f"{PLUGIN_PREFIX}{path.stem}", path)
                module = importlib.util.module_from_spec(module_spec)
                module_spec.loader.exec_module(module)
                _PLUGIN_FILES[path.resolve()] = module
            else:
                importlib.import_module(name)
        except (Exception, SystemExit) as exc:  # a plugin that exits is a plugin that failed to import
            raise BenchSpecError(f"{source}: field 'imports[{i}]': cannot import '{short(name)}' "
                                 f"({type(exc).__name__}: {short(str(exc), 200)})") from None


def spec_from_mapping(data: dict[str, Any], source: str = "<flags>", base: Path | None = None,
                      resolver: ScenarioResolver | None = None) -> BenchSpec:
    """Validate a spec given as a mapping (from YAML or flags); its family members are built into
    `resolver` (a new one by default; `with_overrides` passes its spec's, so nothing is built twice).

    `imports` (modules or .py files) are imported first, so that the planners they register can be named.
    """
    f = Fields(data, source, "", BenchSpecError)
    imports = f.items("imports", default=[], max_items=100)
    for i, item in enumerate(imports):
        if not isinstance(item, str):
            f.fail(f"imports[{i}]", f"expected a module name or a .py file, got {describe(item)}")
    import_plugins(list(imports), base, source)
    name = f.string("name", default="bench", max_chars=MAX_NAME_CHARS)
    if not re.fullmatch(r"[A-Za-z0-9_+-][A-Za-z0-9_.+-]*", name):
        f.fail("name", f"expected letters, digits and _ . + - only (it names the run folder), got {short(name)!r}")
    # counts first: nothing is loaded or allocated for a spec that asks for too much
    runs = f.integer("runs", default=3, low=1, high=MAX_RUNS)
    seed = f.integer("seed", default=0, low=0, high=MAX_SEED - runs + 1)
    workers = f.integer("workers", default=1, low=1, high=MAX_WORKERS)
    time_limit = f.number("time_limit_s", default=5.0, positive=True, high=MAX_TIME_LIMIT_S, unit="s")
    simplify = f.number("simplify_s", default=0.0, low=0.0, high=MAX_TIME_LIMIT_S, unit="s")
    memory = f.integer("memory_limit_mb", default=DEFAULT_MEMORY_MB, low=MIN_MEMORY_MB, high=MAX_MEMORY_MB)
    trajectory = f.raw("trajectory", default=True)
    smooth = f.raw("smooth", default=False)
    for key, value in (("trajectory", trajectory), ("smooth", smooth)):
        if not isinstance(value, bool):
            f.fail(key, f"expected true or false, got {describe(value)}")
    backend = f.string("backend", default=DEFAULT_BACKEND, choices=BACKENDS)
    scenario_items = f.items("scenarios", default=[], max_items=MAX_TRIALS)
    family_items = f.items("families", default=[], max_items=100)
    planner_items = f.items("planners", max_items=1000)
    f.finish()
    planners = _planners(planner_items, f)
    if len(scenario_items) * len(planners) * runs > MAX_TRIALS:
        raise BenchSpecError(f"{source}: fields 'scenarios', 'planners', 'runs': {len(scenario_items)} x "
                             f"{len(planners)} x {runs} trials; a run holds at most {MAX_TRIALS:,}")
    scenarios = _scenarios(scenario_items, base, f)
    resolver = ScenarioResolver() if resolver is None else resolver
    family_refs, families = _families(family_items, f, resolver)
    _refuse_repeats(scenarios, families, source)
    if not scenarios and not family_refs:
        raise BenchSpecError(f"{source}: fields 'scenarios' / 'families': expected at least one scenario")
    trials = (len(scenarios) + len(family_refs)) * len(planners) * runs
    if trials > MAX_TRIALS:
        raise BenchSpecError(f"{source}: {trials:,} trials (scenarios and family members x planners x runs); a run "
                             f"holds at most {MAX_TRIALS:,}")
    return BenchSpec(name=name, scenarios=tuple(scenarios + family_refs), planners=planners, runs=runs, seed=seed,
                     time_limit_s=time_limit, simplify_s=simplify, trajectory=trajectory, smooth=smooth,
                     workers=workers, families=families, backend=backend, memory_limit_mb=memory, resolver=resolver,
                     imports=tuple(str((base / i) if base is not None and (base / i).is_file() else i) for i in imports))


def load_spec(path: str | Path) -> BenchSpec:
    """Read and validate a YAML benchmark spec."""
    path = Path(path)
    return spec_from_mapping(load_yaml_mapping(path, BenchSpecError), str(path), path.parent)


def default_spec() -> BenchSpec:
    """The small default suite: the paper's scenarios and the harvest scenarios with A*, RRT-Connect, PRM, BIT*."""
    return spec_from_mapping(dict(DEFAULT_SUITE), "<default suite>")
