"""numba's disk cache of a module is keyed on that module's own file: code it compiled in from
another module (the collision kernels) is not checked. `drop_stale_cache` removes a module's cached
machine code when a module it calls into is newer, so that numba compiles it again."""

from __future__ import annotations

import logging
from pathlib import Path

log = logging.getLogger(__name__)


def drop_stale_cache(module_file: str, *dependencies: str) -> None:
    """Remove `module_file`'s numba cache files (`__pycache__/STEM.*.nbi|nbc`) older than any of the
    `dependencies` (source files); nothing happens where there is no cache."""
    cache = Path(module_file).parent / "__pycache__"
    if not cache.is_dir():
        return
    newest = max(Path(d).stat().st_mtime for d in dependencies)
    for path in list(cache.glob(f"{Path(module_file).stem}.*.nbi")) + list(cache.glob(f"{Path(module_file).stem}.*.nbc")):
        try:
            if path.stat().st_mtime < newest:
                path.unlink()
                log.debug("removed stale numba cache %s", path)
        except OSError:  # another process removed it, or the folder is read-only: numba copes
            pass
