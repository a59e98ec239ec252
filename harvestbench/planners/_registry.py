"""The planner registry: a dict from name to factory, with the options each planner takes."""

from __future__ import annotations

import dataclasses
import inspect
from dataclasses import dataclass
from typing import Any, Callable

from ..collision import CollisionChecker
from .._context import PlanningContext, as_context
from .._robot import Robot
from ._base import Planner
from ._options import PlannerOptionError, build_options, declarations, describe_options

PlannerFactory = Callable[[PlanningContext, Any], Planner]


@dataclass(frozen=True)
class PlannerEntry:
    """A registered planner: `factory(context, options)` builds it; `options` is its dataclass;
    `builtin` marks the planners harvestbench itself registers."""

    name: str
    factory: PlannerFactory
    options: type
    description: str
    builtin: bool = False


_REGISTRY: dict[str, PlannerEntry] = {}


def register_planner(name: str, factory: PlannerFactory, options: type | None = None,
                     description: str = "", replace: bool = False) -> None:
    """Add a planner under `name`.

    factory : called as `factory(context, options)` with a `PlanningContext`; a `BasePlanner`
        subclass works as its own factory.
    options : its options dataclass (default: `factory.Options`).
    """
    if name in _REGISTRY and not replace:
        raise ValueError(f"a planner named '{name}' is already registered (pass replace=True to override)")
    options = options if options is not None else getattr(factory, "Options", None)
    if options is None or not dataclasses.is_dataclass(options):
        raise ValueError(f"planner '{name}': its options must be a dataclass (give `options=` or set `Options` "
                         "on the class; an empty @dataclass works for a planner without options)")
    doc = description or (inspect.getdoc(factory) or "").split("\n")[0]
    _REGISTRY[name] = PlannerEntry(name, factory, options, doc)


def mark_builtin() -> None:
    """Mark every planner registered so far as harvestbench's own (called once, by the package)."""
    for name, entry in _REGISTRY.items():
        _REGISTRY[name] = dataclasses.replace(entry, builtin=True)


def unregister_planner(name: str) -> None:
    """Remove a planner from the registry."""
    _REGISTRY.pop(name, None)


def planner_entry(name: str) -> PlannerEntry:
    """The registry entry of `name`; an unknown name is an error that lists the known ones."""
    if name not in _REGISTRY:
        raise PlannerOptionError(f"unknown planner '{name}'; available: {', '.join(sorted(_REGISTRY))}")
    return _REGISTRY[name]


def restore_entry(entry: PlannerEntry) -> None:
    """Register `entry` as it is, replacing whatever has its name: a trial process receives the
    planners its caller registered (or replaced) itself."""
    _REGISTRY[entry.name] = entry


def make_planner(name: str, context: PlanningContext | Robot, checker: CollisionChecker | None = None,
                 **options: Any) -> Planner:
    """Build the planner registered as `name` for the `PlanningContext` `context`, with validated
    `options`. (A robot and the checker built for it still work, deprecated: `as_context`.)
    """
    entry = planner_entry(name)
    built = build_options(entry.options, name, options)
    return entry.factory(as_context(context, checker, f"planner '{name}'"), built)


def available_planners() -> dict[str, dict[str, Any]]:
    """{name: {'description': str, 'options': {option: default}, 'takes': {option: what it takes, in
    words}}} for every registered planner."""
    return {name: {"description": e.description, "options": describe_options(e.options),
                   "takes": {k: d.describe() for k, d in declarations(e.options).items()}}
            for name, e in sorted(_REGISTRY.items())}
