"""Where the shipped robots and scenarios live, and how `package://` URLs resolve."""

from __future__ import annotations

import os
import site
import sys
from pathlib import Path

_REPO_ROOT = Path(__file__).resolve().parent.parent


def robots_dir() -> Path:
    """Folder of the shipped robot models (`$HARVESTBENCH_ROBOTS` overrides it)."""
    return Path(os.environ.get("HARVESTBENCH_ROBOTS", _REPO_ROOT / "robots"))


def scenarios_dir() -> Path:
    """Folder of the shipped scenarios (`$HARVESTBENCH_SCENARIOS` overrides it)."""
    return Path(os.environ.get("HARVESTBENCH_SCENARIOS", _REPO_ROOT / "scenarios"))


def resolve_package_url(url: str) -> Path | None:
    """Resolve `package://PKG/rest` to a file of an installed cmeel package (`share/PKG/rest`).

    Returns None when no installed package holds the file.
    """
    rest = url[len("package://"):]
    roots = [Path(p) for p in sys.path if p] + [Path(p) for p in site.getsitepackages()]
    for root in roots:
        candidate = root / "cmeel.prefix" / "share" / rest
        if candidate.exists():
            return candidate
    return None
