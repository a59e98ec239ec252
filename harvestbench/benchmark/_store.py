"""A run folder: `meta.json` (provenance) and `trials.jsonl` (one row per finished trial, appended and
flushed at once, so an interrupted sweep loses nothing).

A trial that crashed (its worker died) is run again by `--resume`; its new row is appended after the
old one, and the latest row of each trial is the one that counts (`rows`); `all_rows` keeps history.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import os
import platform
import socket
import subprocess
import time
from importlib import metadata
from pathlib import Path
from typing import Any

from .._errors import HarvestBenchError
from .._fields import is_regular_file, short
from .._paths import writable_folder
from ..planners import PlanStatus
from ._families import MoveItReference, parse_reference, reference_name
from ._spec import BenchSpec
from ._trial import trial_key

log = logging.getLogger(__name__)

TRIALS_FILE = "trials.jsonl"
META_FILE = "meta.json"
#: locked (flock) by the run writing into a folder, naming it (pid, host, start); a second run or resume refuses it
LOCK_FILE = "run.lock"
_PACKAGES = ("harvestbench", "numpy", "pandas", "pin", "python-fcl", "ompl", "toppra", "example-robot-data",
             "numba", "cloudpickle", "matplotlib", "pyyaml", "scipy")
#: statuses of trials that `--resume` runs again
RERUN_STATUSES = ("crash",)
#: what a line of trials.jsonl must hold to count as a row
REQUIRED_COLUMNS = ("trial_id", "scenario", "planner_label", "seed", "status", "success", "time_limit_s")
#: the types those columns must have (a row with other types is not one harvestbench wrote)
REQUIRED_TYPES = {"trial_id": str, "scenario": str, "planner_label": str, "seed": int, "status": str, "success": bool,
                  "time_limit_s": (int, float)}


_STATUSES = frozenset(status.value for status in PlanStatus)


def inconsistency(row: dict[str, Any], expected: set[str] | None = None) -> str:
    """Why a row (of the required columns and types) is not one harvestbench wrote for this run ('' when
    it is): an unknown status, a success that contradicts the status, a planning time that is not a
    non-negative number (a solved trial's must be finite), an id that is not its scenario, label and
    seed, or a trial the run's spec (`expected` ids) does not have."""
    status = row["status"]
    if status not in _STATUSES:
        return f"an unknown status {short(status)!r}"
    if row["success"] != (status == PlanStatus.SOLVED.value):
        return f"success {str(row['success']).lower()} with status {status!r}"
    time_s = row.get("planning_time_s")
    if time_s is not None and not (isinstance(time_s, (int, float)) and not isinstance(time_s, bool)):
        return f"a planning time that is not a number ({short(time_s)!r})"
    try:
        seconds = None if time_s is None else float(time_s)
    except OverflowError:
        return f"a planning time out of range ({short(time_s)})"
    if seconds is not None and (seconds < 0 or math.isinf(seconds)):
        return f"a planning time of {seconds!r} s"
    if status == PlanStatus.SOLVED.value and not (seconds is not None and math.isfinite(seconds)):
        return "a solved trial without a planning time"
    if not (math.isfinite(row["time_limit_s"]) and row["time_limit_s"] > 0) or row["seed"] < 0:
        return "a time limit or seed out of range"
    if row["trial_id"] != trial_key(row["scenario"], row["planner_label"], row["seed"]):
        return f"a trial id {short(row['trial_id'])!r} that is not its scenario, planner label and seed"
    if expected is not None and row["trial_id"] not in expected:
        return f"trial {short(row['trial_id'])!r}, which the run's spec does not have"
    return ""


def _versions() -> dict[str, str]:
    out = {}
    for name in _PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def _git_commit() -> str | None:
    try:
        root = Path(__file__).resolve().parents[2]
        return subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                              timeout=5, check=True).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def _cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def file_fingerprint(path: str | Path) -> str | None:
    """The first 16 hex digits of the SHA-256 of a file's bytes; None where it cannot be read."""
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
    except OSError:
        return None


def scenario_fingerprints(spec: BenchSpec) -> dict[str, str]:
    """{file: `file_fingerprint`} of what the spec's problems are read from: its scenarios that are
    files and its perceived families' base scenarios, the point-cloud files (PLY, PCD) these name, and
    each MoveIt member's scene and request files (a row family is made from the spec's own fields,
    which its fingerprint covers)."""
    from .._scenario import resolve_scenario_path

    files = []
    for ref in spec.scenarios:
        member = parse_reference(ref)
        if member is None:
            files.append(ref)
        elif isinstance(member, MoveItReference):
            files += [str(path) for path in member.files]
    for family in spec.families:
        if family.get("type") == "perceived":
            try:
                files.append(str(resolve_scenario_path(family["base"])))
            except HarvestBenchError:  # (its spec was read: the file has gone since)
                pass
    files += [cloud for ref in list(files) for cloud in cloud_files(Path(ref))]
    out = {}
    for ref in files:
        found = file_fingerprint(ref) if is_regular_file(Path(ref)) else None
        if found is not None:
            out[ref] = found
    return out


def cloud_files(scenario: Path) -> list[str]:
    """The point-cloud files (`shape: point_cloud` with `file:`, relative to its folder) a scenario file
    names; none where it is not a readable scenario mapping (its own fingerprint says it changed)."""
    import yaml

    if scenario.suffix.lower() not in (".yaml", ".yml") or not is_regular_file(scenario):
        return []
    try:
        data = yaml.safe_load(scenario.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return []
    obstacles = data.get("obstacles") if isinstance(data, dict) else None
    return [str(scenario.parent / o["file"]) for o in obstacles or []
            if isinstance(o, dict) and o.get("shape") == "point_cloud" and isinstance(o.get("file"), str)]


def changed_scenarios(meta: dict[str, Any]) -> list[str]:
    """The scenario files of a run (`meta.json`'s `scenario_files`) whose bytes are not those the run
    read: edited, replaced or gone since."""
    recorded = meta.get("scenario_files")
    if not isinstance(recorded, dict):
        return []
    return [ref for ref, digest in recorded.items() if file_fingerprint(ref) != digest]


def provenance(spec: BenchSpec) -> dict[str, Any]:
    """What `meta.json` records: the spec and its fingerprint, the fingerprint of each scenario file,
    versions, git commit, host, CPU, time."""
    return {"spec": spec.to_dict(), "fingerprint": spec.fingerprint(), "scenario_files": scenario_fingerprints(spec),
            "versions": _versions(), "git_commit": _git_commit(), "host": socket.gethostname(), "cpu": _cpu(), "cpu_count": os.cpu_count(),
            "python": platform.python_version(), "platform": platform.platform(),
            "started": time.strftime("%Y-%m-%d %H:%M:%S %z")}


def _lock_holder(text: str) -> dict[str, Any] | None:
    try:
        holder = json.loads(text)
    except (json.JSONDecodeError, RecursionError):
        return None
    return holder if isinstance(holder, dict) else None


def _describe_holder(holder: dict[str, Any] | None) -> str:
    if holder is None:
        return "a process that has not yet named itself"
    return (f"pid {short(str(holder.get('pid')))} on host {short(str(holder.get('host')))}, since "
            f"{short(str(holder.get('started')))}")


class RunStore:
    """The files of one benchmark run in `folder`.

    `unreadable` lists the (line number, reason) of every line of `trials.jsonl` that the last read
    could not use; `unwritten` holds rows that could not be written (disk full, folder gone) until
    `rescue` puts them somewhere safe.
    """

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        self.unreadable: list[tuple[int, str]] = []
        self.unwritten: list[dict[str, Any]] = []
        self.torn = ""  # the fragment a resume dropped from the end of trials.jsonl

    @property
    def trials_path(self) -> Path:
        return self.folder / TRIALS_FILE

    @property
    def meta_path(self) -> Path:
        return self.folder / META_FILE

    def start(self, spec: BenchSpec, resume: bool) -> set[str]:
        """Prepare the folder; returns the ids of trials already done (when resuming).

        A new run refuses a folder that already holds trials (nothing is overwritten); resuming
        refuses a folder whose spec differs, and repairs a last line cut short by an interruption
        (dropped; its trial runs again). The folder must be writable before any trial runs.
        """
        writable_folder(self.folder, "run folder")
        self.lock()
        try:
            return self._start(spec, resume)
        except BaseException:
            self.unlock()
            raise

    def lock(self) -> None:
        """Hold the folder's `LOCK_FILE` for this run: an exclusive `flock` on it (the kernel releases it
        when the process ends, however it ends, so a lock is never stale), its text naming the holder
        (pid, host, start); or an error that names who holds it. Where `fcntl` is missing (not POSIX),
        nothing is locked."""
        try:
            import fcntl
        except ImportError:
            log.info("%s: no file locking on this platform: a second run into this folder is not refused", self.folder)
            return
        path = self.folder / LOCK_FILE
        handle = open(path, "a+")
        try:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:  # BlockingIOError: another process holds it
            handle.seek(0)
            holder = _lock_holder(handle.read(4096))
            handle.close()
            raise HarvestBenchError(f"{self.folder}: in use by another run ({_describe_holder(holder)}); two runs in "
                                    "one folder would write the same trials twice. Wait for it to end") from None
        handle.seek(0)
        handle.truncate()
        json.dump({"pid": os.getpid(), "host": socket.gethostname(),
                   "started": time.strftime("%Y-%m-%d %H:%M:%S %z")}, handle)
        handle.flush()
        self._lock_handle = handle

    def unlock(self) -> None:
        """Release the lock this store holds (nothing where it holds none)."""
        handle = getattr(self, "_lock_handle", None)
        if handle is not None:
            self._lock_handle = None
            try:
                handle.seek(0)
                handle.truncate()  # no holder named any more
            except OSError:
                pass
            handle.close()

    def _require_regular_trials(self) -> None:
        """An error unless `trials.jsonl` is a regular file (a FIFO or device would block the read)."""
        if self.trials_path.exists() and not is_regular_file(self.trials_path):
            raise HarvestBenchError(f"{self.trials_path}: not a regular file (a pipe, device or folder); a run's "
                                    "rows are a plain file")

    def _start(self, spec: BenchSpec, resume: bool) -> set[str]:
        self._require_regular_trials()
        if resume:
            if not is_regular_file(self.meta_path):
                raise HarvestBenchError(f"{self.folder}: nothing to resume (no {META_FILE})")
            meta = self.meta()
            if meta.get("fingerprint") != spec.fingerprint():
                raise HarvestBenchError(f"{self.folder}: the run was started with another spec "
                                        f"(fingerprint {meta.get('fingerprint')}, now {spec.fingerprint()}); "
                                        "resume it with the same spec or use a new folder")
            edited = changed_scenarios(meta)
            if edited:
                files = ", ".join(short(e, 200) for e in edited[:5])
                raise HarvestBenchError(f"{self.folder}: scenario file(s) changed since the run started (their bytes "
                                        f"are not those it read): {files}; the rows would mix two versions of a "
                                        "scenario. Restore them or use a new folder")
            self.torn = self.repair_torn_line()
            meta.setdefault("resumed", []).append(time.strftime("%Y-%m-%d %H:%M:%S %z"))
            self._write_meta(meta)
            return {row["trial_id"] for row in self.rows() if row.get("status") not in RERUN_STATUSES}
        if self.trials_path.exists() and self.trials_path.stat().st_size > 0:
            raise HarvestBenchError(f"{self.folder}: already holds trials; pass --resume to continue it "
                                    "or choose another --out folder")
        self._write_meta(provenance(spec))
        return set()

    def _write_meta(self, meta: dict[str, Any]) -> None:
        """Write `meta.json` whole or not at all (a temporary file renamed over it)."""
        tmp = self.meta_path.with_name(META_FILE + ".tmp")
        tmp.write_text(json.dumps(meta, indent=2, default=str))
        os.replace(tmp, self.meta_path)

    def repair_torn_line(self) -> str:
        """Drop a last line of `trials.jsonl` that an interruption cut in half (no newline at its end);
        returns what was dropped ('' when nothing was)."""
        if not self.trials_path.exists():
            return ""
        with open(self.trials_path, "rb+") as fh:
            data = fh.read()
            if not data or data.endswith(b"\n"):
                return ""
            cut = data.rfind(b"\n") + 1
            fh.truncate(cut)
        fragment = data[cut:].decode("utf-8", errors="replace")
        log.warning("%s: dropped a torn last line (%d bytes, written when the run was interrupted); its trial "
                    "runs again", self.trials_path, len(data) - cut)
        return fragment

    def append(self, row: dict[str, Any]) -> None:
        """Write one row and make sure it is on disk before returning; a row that cannot be written is
        kept in `unwritten` (and logged) instead of being lost."""
        try:
            with open(self.trials_path, "a") as fh:
                fh.write(json.dumps(row, default=str) + "\n")
                fh.flush()
                os.fsync(fh.fileno())
        except OSError as exc:
            self.unwritten.append(row)
            log.error("%s: cannot write the row of trial %s (%s); it is kept to be saved elsewhere",
                      self.trials_path, row.get("trial_id"), exc.strerror or exc)

    def rescue(self) -> Path | None:
        """Save `unwritten` rows to a new file in the temporary folder (None when there are none)."""
        if not self.unwritten:
            return None
        import tempfile

        fd, name = tempfile.mkstemp(prefix="harvestbench-unwritten-rows-", suffix=".jsonl")
        with os.fdopen(fd, "w") as fh:
            fh.writelines(json.dumps(row, default=str) + "\n" for row in self.unwritten)
        return Path(name)

    def all_rows(self) -> list[dict[str, Any]]:
        """Every complete row written so far, in order, re-runs included. A line that is not a row (cut
        short by an interruption, edited by hand) is left out and listed in `unreadable`."""
        self.unreadable = []
        if not self.trials_path.exists():
            return []
        self._require_regular_trials()
        expected = self.expected_trials()
        rows = []
        try:
            text = self.trials_path.read_bytes().decode("utf-8", errors="replace")
        except OSError as exc:
            raise HarvestBenchError(f"{self.trials_path}: cannot read ({exc.strerror or exc})") from None
        for number, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except (json.JSONDecodeError, RecursionError):
                self.unreadable.append((number, "not JSON (cut short or edited)"))
                continue
            if not isinstance(row, dict) or not isinstance(row.get("trial_id"), str):
                self.unreadable.append((number, "not a trial row (no trial_id)"))
                continue
            missing = [c for c in REQUIRED_COLUMNS if c not in row]
            if missing:
                self.unreadable.append((number, f"a row without {', '.join(missing)}"))
                continue
            wrong = [c for c, kind in REQUIRED_TYPES.items() if not isinstance(row[c], kind) or isinstance(row[c], bool)
                     and kind is not bool]
            if wrong:
                self.unreadable.append((number, f"a row whose {', '.join(wrong)} have the wrong type"))
                continue
            why = inconsistency(row, expected)
            if why:
                self.unreadable.append((number, why))
                continue
            rows.append(row)
        return rows

    def expected_trials(self) -> set[str] | None:
        """The trial ids of the run's spec (from `meta.json`, read once), or None where it cannot be read."""
        order = self.spec_order()
        return None if order is None else set(order)

    def spec_order(self) -> list[str] | None:
        """The trial ids of the run's spec in its order (scenario, then planner, then seed), from
        `meta.json` (read once); None where it cannot be read."""
        if getattr(self, "_order", None) is None and is_regular_file(self.meta_path):
            self._order = self._spec_trial_ids()
        return getattr(self, "_order", None)

    def _spec_trial_ids(self) -> list[str] | None:
        try:
            spec = self.meta().get("spec")
            names = [reference_name(ref) for ref in spec["scenarios"]]
            labels = [p.get("label") or p["planner"] for p in spec["planners"]]
            seeds = range(int(spec["seed"]), int(spec["seed"]) + int(spec["runs"]))
        except (HarvestBenchError, AttributeError, KeyError, TypeError, ValueError):
            return None
        return [trial_key(n, label, seed) for n in names for label in labels for seed in seeds]

    def rows(self) -> list[dict[str, Any]]:
        """The row that counts for each trial (its latest), in the spec's order (tables list scenarios
        and planners as the spec does, whatever order the trials finished in); rows of trials the spec
        does not list follow, in the order they first finished."""
        latest: dict[str, dict[str, Any]] = {}
        for row in self.all_rows():
            latest[row["trial_id"]] = row
        rank = {trial_id: k for k, trial_id in enumerate(self.spec_order() or [])}
        return sorted(latest.values(), key=lambda row: rank.get(row["trial_id"], len(rank)))

    def crashed_ids(self) -> set[str]:
        """Trials whose latest row is a crash (run again by a resume)."""
        return {row["trial_id"] for row in self.rows() if row.get("status") in RERUN_STATUSES}

    def meta(self) -> dict[str, Any]:
        """The run's provenance (`meta.json`); a missing or corrupt file is an error naming it."""
        if not is_regular_file(self.meta_path):
            raise HarvestBenchError(f"{short(str(self.folder), 300)}: not a benchmark run (no {META_FILE})")
        try:
            meta = json.loads(self.meta_path.read_text(errors="replace"))
        except (OSError, json.JSONDecodeError, RecursionError) as exc:
            raise HarvestBenchError(f"{self.meta_path}: not a readable run description ({type(exc).__name__}: "
                                    f"{str(exc)[:120]}); the run's rows are in {TRIALS_FILE}") from None
        if not isinstance(meta, dict):
            raise HarvestBenchError(f"{self.meta_path}: expected a JSON object, got {type(meta).__name__}")
        return meta
