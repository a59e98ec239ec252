"""Planner options: one frozen dataclass per planner; unknown keys are errors that name the key."""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing
from dataclasses import dataclass
from typing import Any, TypeVar

from .._errors import HarvestBenchError
from .._limits import number_problem
from .._fields import short

T = TypeVar("T")


class PlannerOptionError(HarvestBenchError):
    """An option that the planner does not have, or a value it cannot take."""


@dataclass(frozen=True)
class Declared:
    """What one option takes, declared once on its field (as OMPL's `declareParam`): its kind ('bool',
    'int', 'float', 'text' or 'floats', a list of finite numbers), its range [low, high] ((low, high]
    with `low_open`), its choices (texts), whether None is allowed, its unit. `problem(value)` is the one
    check every option goes through, from Python, YAML or the command line alike."""

    kind: str
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    choices: tuple[str, ...] = ()
    optional: bool = False
    unit: str = ""

    def problem(self, value: Any) -> str:
        """What is wrong with `value` ('' where nothing is), a sentence naming what is expected."""
        if value is None:
            return "" if self.optional else "expected a value, got nothing (null)"
        if self.kind == "bool":
            return "" if isinstance(value, bool) else "expected true or false"
        if self.kind == "text":
            if not isinstance(value, str):
                return "expected a text"
            return "" if not self.choices or value in self.choices else f"expected one of {', '.join(self.choices)}"
        if self.kind == "floats":
            if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__") or not all(
                    _is_number(v) and math.isfinite(v) for v in value):
                return "expected a list of finite numbers"
            return ""
        positive = self.low == 0 and self.low_open
        return number_problem(value, None if positive else self.low, self.high, positive=positive,
                              integer=self.kind == "int", unit=self.unit, whole_floats=False)

    def range_text(self) -> str:
        """The range in words: 'positive and at most 1000 rad', 'in [0, 1]', ... (a `low_open` range
        other than (0, ...] is not declared: `number_problem` checks closed ranges and positivity)."""
        unit = f" {self.unit}" if self.unit else ""
        if self.low == 0 and self.low_open:
            return f"positive{'' if self.high is None else f' and at most {self.high:g}'}{unit}"
        if self.low is not None and self.high is not None:
            return f"in {'(' if self.low_open else '['}{self.low:g}, {self.high:g}]{unit}"
        if self.low is not None:
            return f"{'more than' if self.low_open else 'at least'} {self.low:g}{unit}"
        return f"finite{'' if self.high is None else f' and at most {self.high:g}'}{unit}"

    def describe(self) -> str:
        """What the option takes, in words ('a number, positive and at most 1000, or null')."""
        text = {"bool": "true or false", "text": "a text", "floats": "a list of numbers", "int": "an integer",
                "float": "a number"}[self.kind]
        if self.kind == "text" and self.choices:
            text = "one of " + ", ".join(self.choices)
        elif self.kind in ("int", "float") and (self.low is not None or self.high is not None):
            text += f", {self.range_text()}"
        return text + (", or null" if self.optional else "")

    def normalized(self, value: Any) -> Any:
        """The value as the planner keeps it (a list of numbers as a tuple of floats)."""
        return tuple(float(v) for v in value) if self.kind == "floats" and value is not None else value

    @classmethod
    def of_annotation(cls, annotation: Any) -> Declared | None:
        """The declaration a plain annotation implies (bool, int, float, str, each optionally None), for
        a user's own options dataclass; None for anything else (not checked here)."""
        args = typing.get_args(annotation) if typing.get_origin(annotation) in (typing.Union, types.UnionType) else ()
        members = set(args) if args else {annotation}
        optional = type(None) in members
        members.discard(type(None))
        kinds = {bool: "bool", int: "int", float: "float", str: "text"}
        if len(members) == 1 and next(iter(members)) in kinds:
            return cls(kinds[next(iter(members))], optional=optional)
        if members == {int, float}:
            return cls("float", optional=optional)
        return None


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def option(default: Any, kind: str, *, low: float | None = None, high: float | None = None, low_open: bool = False,
           choices: tuple[str, ...] = (), unit: str = "", optional: bool | None = None) -> Any:
    """A declared option field: its default and what it takes (`Declared`; None is allowed where the
    default is None unless `optional` says otherwise)."""
    if low_open and low != 0:
        raise ValueError("option: an open lower bound is declared only at 0 (positive numbers)")
    optional = default is None if optional is None else optional
    declared = Declared(kind, low, high, low_open, tuple(choices), optional, unit)
    return dataclasses.field(default=default, metadata={"declared": declared})


@functools.cache
def declarations(cls: type) -> dict[str, Declared]:
    """{field: its declaration} of an options dataclass: declared with `option`, or implied by a plain
    annotation (a user's dataclass); fields with neither are not listed. Read once per class (every
    `make_planner` asks twice: the options' check and `build_options`')."""
    try:
        hints = typing.get_type_hints(cls)
    except Exception:  # a user's annotation that names a type only imported for type checkers: not checked
        hints = {}
    out = {}
    for f in dataclasses.fields(cls):
        declared = f.metadata.get("declared") or Declared.of_annotation(hints.get(f.name))
        if declared is not None:
            out[f.name] = declared
    return out


@dataclass(frozen=True)
class Options:
    """Base of the built-in planners' options: every declared field is checked when the options are
    made (in Python as from a spec), by `Declared.problem`."""

    def __post_init__(self) -> None:
        for name, declared in declarations(type(self)).items():
            value = getattr(self, name)
            problem = declared.problem(value)
            if problem:
                raise ValueError(f"{name}: {problem}, got {short(value)!r}"[:200])
            object.__setattr__(self, name, declared.normalized(value))


def build_options(cls: type[T], planner: str, values: dict[str, Any]) -> T:
    """Construct `cls` from `values`, rejecting unknown keys by name and values their declaration
    (`declarations`) refuses, and wrapping the dataclass's own validation errors."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(str(k) for k in set(values) - set(fields))
    if unknown:
        raise PlannerOptionError(f"planner '{planner}': unknown option(s) {', '.join(short(k, 60) for k in unknown)}; "
                                 f"its options are: {', '.join(sorted(fields)) or 'none'}")
    declared = declarations(cls)
    for name, value in values.items():  # a user's plain dataclass too: its annotations say what it takes
        problem = declared[name].problem(value) if name in declared else ""
        if problem:
            raise PlannerOptionError(f"planner '{planner}': option {name}: {problem}, got {short(value)!r}"[:240])
    try:
        return cls(**values)
    except (TypeError, ValueError) as exc:
        raise PlannerOptionError(f"planner '{planner}': {exc}") from None


def describe_options(cls: type) -> dict[str, Any]:
    """{option name: default} of an options dataclass."""
    out = {}
    for f in dataclasses.fields(cls):
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:  # type: ignore[misc]
            out[f.name] = f.default_factory()  # type: ignore[misc]
        else:
            out[f.name] = None
    return out
