"""numba's disk cache, made safe. A module's cache is keyed on that module's own file: code it
compiled in from another module (the collision kernels) is not checked, so `drop_stale_cache` removes
a module's cached machine code when a module it calls into is newer (`drop_stale_cache_once`: before
that module's first compile in a process, never at import). `ensure_numba_cache` gives numba
a folder where it would have none (an unwritable install and home)."""

from __future__ import annotations

import atexit
import functools
import logging
import os
import shutil
import stat
import tempfile
from pathlib import Path

log = logging.getLogger(__name__)


def _cache_folders(module_file: str) -> list[Path]:
    """Every folder numba may keep `module_file`'s cache in: `__pycache__` beside it, and below
    NUMBA_CACHE_DIR and numba's user-wide cache folder (one sub-folder per source folder)."""
    folders = [Path(module_file).parent / "__pycache__"]
    try:
        from numba.core.caching import _CacheLocator
        from numba.misc.appdirs import AppDirs

        sub = _CacheLocator.get_suitable_cache_subpath(module_file)
        roots = [os.environ.get("NUMBA_CACHE_DIR"), AppDirs(appname="numba", appauthor=False).user_cache_dir]
        folders += [Path(root) / sub for root in roots if root]
    except Exception:  # numba's layout changed: the source-tree cache only
        pass
    return folders


def drop_stale_cache(module_file: str, *dependencies: str) -> None:
    """Remove `module_file`'s numba cache files (`STEM.*.nbi|nbc`, wherever numba keeps them) older than
    any of the `dependencies` (source files); nothing happens where there is no cache."""
    newest = max(Path(d).stat().st_mtime for d in dependencies)
    stem = Path(module_file).stem
    for cache in _cache_folders(module_file):
        if not cache.is_dir():
            continue
        for path in list(cache.glob(f"{stem}.*.nbi")) + list(cache.glob(f"{stem}.*.nbc")):
            try:
                if path.stat().st_mtime < newest:
                    path.unlink()
                    log.debug("removed stale numba cache %s", path)
            except OSError:  # another process removed it, or the folder is read-only: numba copes
                pass


def has_cache(module_file: str) -> bool:
    """Whether numba keeps compiled code of `module_file` anywhere (else its first use compiles it)."""
    stem = Path(module_file).stem
    return any(folder.is_dir() and any(folder.glob(f"{stem}.*.nbi")) for folder in _cache_folders(module_file))


@functools.cache
def drop_stale_cache_once(module_file: str, *dependencies: str, what: str = "") -> None:
    """`drop_stale_cache`, once per process: a compiled planner calls it before it first compiles or
    loads its kernels (importing the package deletes nothing). Where nothing is cached then, a note on
    the progress logger says that `what` (its kernels) is being compiled."""
    drop_stale_cache(module_file, *dependencies)
    if what and not has_cache(module_file):
        from ._warm import progress

        progress.info("compiling %s (the first run after an install or an update: a minute or more; cached on "
                      "disk afterwards)", what)


def _writable(folder: Path) -> bool:
    """Whether numba could keep its cache in `folder` (created if needed; a file can be written there)."""
    from ._errors import HarvestBenchError
    from ._paths import writable_folder

    try:
        writable_folder(folder, "numba cache")
        return True
    except HarvestBenchError:
        return False


def _private_folder() -> Path:
    """This user's own folder for numba's cache in the temporary folder: reused across processes when
    it is ours and no one else can write it, else a fresh one (a folder another user made could hold
    planted machine code)."""
    folder = Path(tempfile.gettempdir()) / f"harvestbench-numba-{os.getuid() if hasattr(os, 'getuid') else 'user'}"
    try:
        folder.mkdir(mode=0o700, exist_ok=True)
        info = folder.lstat()
        if (stat.S_ISDIR(info.st_mode) and not stat.S_ISLNK(info.st_mode) and info.st_mode & 0o022 == 0
                and (not hasattr(os, "getuid") or info.st_uid == os.getuid()) and _writable(folder)):
            return folder
    except OSError:
        pass
    fresh = Path(tempfile.mkdtemp(prefix="harvestbench-numba-"))
    atexit.register(shutil.rmtree, fresh, ignore_errors=True)  # this process's alone: gone with it
    return fresh


def ensure_numba_cache(package_dir: Path) -> Path | None:
    """Give numba a cache folder where it would find none: it keeps compiled kernels next to the
    package's sources (`__pycache__`) or in the user's cache folder, and with neither writable (an
    install owned by another user and no writable home, e.g. user `nobody`) every `cache=True`
    function fails at import. Then NUMBA_CACHE_DIR is pointed at this user's folder in the temporary
    folder, with one warning; returns that folder (None where numba has a place, or the user chose one)."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    if _writable(package_dir / "collision" / "__pycache__"):
        return None
    try:
        from numba.misc.appdirs import AppDirs

        if _writable(Path(AppDirs(appname="numba", appauthor=False).user_cache_dir)):
            return None
    except Exception:  # numba's layout changed: decide as if there were no user folder
        pass
    folder = _private_folder()
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    try:
        from numba.core import config

        config.reload_config()
    except Exception:
        pass
    log.warning("numba can cache compiled kernels neither next to harvestbench (%s) nor in the user's cache folder: "
                "using %s (kernels compile again when it is cleared)", package_dir, folder)
    return folder


_PACKAGE_DIR = Path(__file__).resolve().parent


def guard_corrupt_caches() -> None:
    """A cache file of one of harvestbench's kernels that numba cannot read (corrupted, truncated, of
    another build) is a cache miss, with a warning, instead of an `UnpicklingError` at the first call:
    the kernel is compiled again and its cache rewritten. Other packages' numba caches are untouched."""
    from numba.core.caching import Cache

    original = Cache.load_overload
    if getattr(original, "harvestbench_guard", False):
        return

    def load_overload(self, sig, target_context):
        try:
            return original(self, sig, target_context)
        except Exception as exc:
            source = getattr(getattr(self, "_py_func", None), "__code__", None)
            if source is None or not Path(source.co_filename).resolve().is_relative_to(_PACKAGE_DIR):
                raise
            log.warning("numba's cache of %s in %s is unreadable (%s): compiling it again", self._name,
                        getattr(self, "_cache_path", "?"), type(exc).__name__)
            try:
                self.flush()
            except OSError:
                pass
            return None

    load_overload.harvestbench_guard = True
    Cache.load_overload = load_overload
