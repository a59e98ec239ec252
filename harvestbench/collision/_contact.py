"""A contact found by the checker, named for diagnostics."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Contact:
    """`first` (a robot link or the attached object) touches `second` (an obstacle or a link).

    `kind` is 'obstacle' (link vs obstacle), 'self' (link vs link) or 'attached' (the carried
    object vs an obstacle or a link).
    """

    first: str
    second: str
    kind: str

    def __str__(self) -> str:
        what = {"obstacle": "obstacle ", "self": "link "}.get(self.kind, "")
        return f"{self.first} touches {what}{self.second}"
