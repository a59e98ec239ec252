"""The planner registry: a dict from name to factory, with the options each planner takes."""

from __future__ import annotations

import dataclasses
import inspect
from dataclasses import dataclass
from typing import Any, Callable

from ..collision import CollisionChecker
from .._robot import Robot
from ._base import Planner
from ._options import PlannerOptionError, build_options, describe_options

PlannerFactory = Callable[[Robot, CollisionChecker, Any], Planner]


@dataclass(frozen=True)
class PlannerEntry:
    """A registered planner: `factory(robot, checker, options)` builds it; `options` is its dataclass."""

    name: str
    factory: PlannerFactory
    options: type
    description: str


_REGISTRY: dict[str, PlannerEntry] = {}


def register_planner(name: str, factory: PlannerFactory, options: type | None = None,
                     description: str = "", replace: bool = False) -> None:
    """Add a planner under `name`.

    factory : called as `factory(robot, checker, options)`; a planner class works as its own factory.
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


def unregister_planner(name: str) -> None:
    """Remove a planner from the registry."""
    _REGISTRY.pop(name, None)


def planner_entry(name: str) -> PlannerEntry:
    """The registry entry of `name`; an unknown name is an error that lists the known ones."""
    if name not in _REGISTRY:
        raise PlannerOptionError(f"unknown planner '{name}'; available: {', '.join(sorted(_REGISTRY))}")
    return _REGISTRY[name]


def make_planner(name: str, robot: Robot, checker: CollisionChecker, **options: Any) -> Planner:
    """Build the planner registered as `name` for `robot` and `checker`, with validated `options`."""
    entry = planner_entry(name)
    return entry.factory(robot, checker, build_options(entry.options, name, options))


def available_planners() -> dict[str, dict[str, Any]]:
    """{name: {'description': str, 'options': {option: default}}} for every registered planner."""
    return {name: {"description": e.description, "options": describe_options(e.options)}
            for name, e in sorted(_REGISTRY.items())}
