"""Where the shipped robots and scenarios live, and how `package://` URLs resolve."""

from __future__ import annotations

import os
import site
import sys
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _data_dir(name: str, variable: str) -> Path:
    """`$variable`, else the copy inside an installed wheel (harvestbench/NAME), else the checkout's NAME/."""
    if variable in os.environ:
        return Path(os.environ[variable])
    installed = _PACKAGE / name
    return installed if installed.is_dir() else _PACKAGE.parent / name


def robots_dir() -> Path:
    """Folder of the shipped robot models (`$HARVESTBENCH_ROBOTS` overrides it)."""
    return _data_dir("robots", "HARVESTBENCH_ROBOTS")


def scenarios_dir() -> Path:
    """Folder of the shipped scenarios (`$HARVESTBENCH_SCENARIOS` overrides it)."""
    return _data_dir("scenarios", "HARVESTBENCH_SCENARIOS")


def cmeel_share_dirs() -> list[Path]:
    """The `share` folders of the installed cmeel packages (example-robot-data's robots live there)."""
    roots = [Path(p) for p in sys.path if p] + [Path(p) for p in site.getsitepackages()]
    found = []
    for root in roots:
        share = root / "cmeel.prefix" / "share"
        if share.is_dir() and share not in found:
            found.append(share)
    return found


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
