"""Output locations checked before any work is done: a folder or file that cannot be written is an
error that names the option and the reason, never a traceback after minutes of computing."""

from __future__ import annotations

import os
from pathlib import Path

from ._errors import HarvestBenchError


def writable_folder(folder: str | Path, what: str) -> Path:
    """Create `folder` if needed and make sure a file can be written in it; else a `HarvestBenchError`
    naming `what` (e.g. '--out') and the reason. Nothing is left behind."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise HarvestBenchError(f"{what} {folder}: exists and is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".harvestbench-write-test-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise HarvestBenchError(f"{what} {folder}: cannot write there ({exc.strerror or exc})") from None
    return folder


def writable_file(path: str | Path, what: str) -> Path:
    """`path` as a file that can be written (its folder created if needed); else a `HarvestBenchError`."""
    path = Path(path)
    if path.is_dir():
        raise HarvestBenchError(f"{what} {path}: is a folder, expected a file name")
    writable_folder(path.parent if str(path.parent) else Path("."), what)
    return path
