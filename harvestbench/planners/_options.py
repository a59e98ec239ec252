"""Planner options: one frozen dataclass per planner; unknown keys are errors that name the key."""

from __future__ import annotations

import dataclasses
import re
from typing import Any, TypeVar

from .._errors import HarvestBenchError
from .._fields import short

T = TypeVar("T")


class PlannerOptionError(HarvestBenchError):
    """An option that the planner does not have, or a value it cannot take."""


def _type_problem(annotation: Any, value: Any) -> str:
    """What is wrong with `value` for a field annotated `annotation` (simple types only), or ''."""
    words = set(re.findall(r"[A-Za-z_]+", str(annotation)))
    if value is None:
        return "" if "None" in words or "Any" in words else "expected a value, got nothing (null)"
    if words <= {"bool", "None"}:
        return "" if isinstance(value, bool) else "expected true or false"
    if words <= {"float", "int", "None"}:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return "expected a number"
        if "float" not in words and not isinstance(value, int):
            return "expected an integer"
    if words <= {"str", "None"} and not isinstance(value, str):
        return "expected a text"
    return ""


def build_options(cls: type[T], planner: str, values: dict[str, Any]) -> T:
    """Construct `cls` from `values`, rejecting unknown keys by name, values of the wrong type (for
    fields annotated bool, int, float or str) and wrapping the dataclass's own validation errors."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(str(k) for k in set(values) - set(fields))
    if unknown:
        raise PlannerOptionError(f"planner '{planner}': unknown option(s) {', '.join(short(k, 60) for k in unknown)}; "
                                 f"its options are: {', '.join(sorted(fields)) or 'none'}")
    for name, value in values.items():
        problem = _type_problem(fields[name].type, value)
        if problem:
            raise PlannerOptionError(f"planner '{planner}': option {name}: {problem}, got {short(value)!r}")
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
