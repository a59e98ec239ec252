"""Output locations checked before any work is done: a folder or file that cannot be written is an
error that names the option and the reason, never a traceback after minutes of computing."""

from __future__ import annotations

import os
from pathlib import Path

from ._errors import HarvestBenchError
from ._fields import short


def writable_folder(folder: str | Path, what: str) -> Path:
    """Create `folder` if needed and make sure a file can be written in it; else a `HarvestBenchError`
    naming `what` (e.g. '--out') and the reason. Nothing is left behind."""
    folder = Path(folder)
    try:
        if folder.exists() and not folder.is_dir():
            raise HarvestBenchError(f"{what} {short(str(folder), 200)}: exists and is not a folder")
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".harvestbench-write-test-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise HarvestBenchError(f"{what} {short(str(folder), 200)}: cannot write there ({exc.strerror or exc})") from None
    return folder


#: the figure formats the figure commands write
FIGURE_SUFFIXES = (".png", ".pdf", ".svg")


def writable_file(path: str | Path, what: str, suffixes: tuple[str, ...] = ()) -> Path:
    """`path` as a file that can be written (its folder created if needed), with one of `suffixes`
    when given; else a `HarvestBenchError`."""
    path = Path(path)
    if suffixes and path.suffix.lower() not in suffixes:
        raise HarvestBenchError(f"{what} {short(str(path), 200)}: expected a file name ending in "
                                f"{', '.join(suffixes)}")
    try:
        folder_given = path.is_dir()
    except OSError as exc:
        raise HarvestBenchError(f"{what} {short(str(path), 200)}: cannot write there ({exc.strerror or exc})") from None
    if folder_given:
        raise HarvestBenchError(f"{what} {path}: is a folder, expected a file name")
    try:
        writable_folder(path.parent if str(path.parent) else Path("."), what)
    except HarvestBenchError as exc:  # named by the file asked for, the folder's reason kept
        reason = str(exc).split(": ", 1)[-1]
        raise HarvestBenchError(f"{what} {short(str(path), 200)}: cannot be written (its folder "
                                f"{short(str(path.parent), 200)}: {reason})") from None
    return path
