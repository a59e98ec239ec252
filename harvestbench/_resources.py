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


#: the prefix of an example-robot-data robot's name (`load_robot("erd:ur5")`)
ERD_PREFIX = "erd:"


def erd_robots() -> dict[str, tuple[Path, Path | None]]:
    """example-robot-data's robots by name: {name: (URDF, its SRDF or None)}, from the installed
    package's `share/example-robot-data/robots/*/` (the package ships files only, no Python module to
    import). Each URDF is named `FOLDER/STEM` (anymal_c_simple_description/anymal) and by its stem
    alone, which names the first such folder's where two share it. A URDF's SRDF is the one of its stem
    in its folder's `srdf/`, else that of its stem without `_robot` (ur5_robot.urdf: ur5.srdf)."""
    found: dict[str, tuple[Path, Path | None]] = {}
    for share in cmeel_share_dirs():
        for urdf in sorted((share / "example-robot-data" / "robots").glob("*/*/*.urdf")):
            stems = (urdf.stem, urdf.stem.removesuffix("_robot"))
            srdfs = [urdf.parents[1] / "srdf" / f"{stem}.srdf" for stem in stems]
            entry = (urdf, next((s for s in srdfs if s.is_file()), None))
            found.setdefault(f"{urdf.parents[1].name}/{urdf.stem}", entry)
            found.setdefault(urdf.stem, entry)
    return found


def erd_robot(name: str) -> tuple[Path, Path | None] | None:
    """(URDF, SRDF or None) of example-robot-data's robot `name` (`erd_robots`), or of that name with
    `_robot` ('ur5' is ur5_robot.urdf); None where no installed robot has that name."""
    robots = erd_robots()
    return robots.get(name) or robots.get(f"{name}_robot")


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
