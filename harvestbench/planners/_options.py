"""Planner options: one frozen dataclass per planner; unknown keys are errors that name the key."""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

from .._errors import HarvestBenchError

T = TypeVar("T")


class PlannerOptionError(HarvestBenchError):
    """An option that the planner does not have, or a value it cannot take."""


def build_options(cls: type[T], planner: str, values: dict[str, Any]) -> T:
    """Construct `cls` from `values`, rejecting unknown keys by name and wrapping validation errors."""
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - names)
    if unknown:
        raise PlannerOptionError(f"planner '{planner}': unknown option(s) {', '.join(unknown)}; "
                                 f"its options are: {', '.join(sorted(names)) or 'none'}")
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
