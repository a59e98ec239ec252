"""A run folder: `meta.json` (provenance) and `trials.jsonl` (one row per finished trial, appended and
flushed at once, so an interrupted sweep loses nothing).

A trial that crashed (its worker died) is run again by `--resume`; its new row is appended after the
old one, and the latest row of each trial is the one that counts (`rows`); `all_rows` keeps history.
"""

from __future__ import annotations

import json
import os
import platform
import socket
import subprocess
import time
from importlib import metadata
from pathlib import Path
from typing import Any

from .._errors import HarvestBenchError
from ._spec import BenchSpec

TRIALS_FILE = "trials.jsonl"
META_FILE = "meta.json"
_PACKAGES = ("harvestbench", "numpy", "pandas", "pin", "python-fcl", "ompl", "toppra", "example-robot-data",
             "numba", "cloudpickle", "matplotlib", "pyyaml", "scipy")
#: statuses of trials that `--resume` runs again
RERUN_STATUSES = ("crash",)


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


def provenance(spec: BenchSpec) -> dict[str, Any]:
    """What `meta.json` records: the spec and its fingerprint, versions, git commit, host, CPU, time."""
    return {"spec": spec.to_dict(), "fingerprint": spec.fingerprint(), "versions": _versions(),
            "git_commit": _git_commit(), "host": socket.gethostname(), "cpu": _cpu(), "cpu_count": os.cpu_count(),
            "python": platform.python_version(), "platform": platform.platform(),
            "started": time.strftime("%Y-%m-%d %H:%M:%S %z")}


class RunStore:
    """The files of one benchmark run in `folder`."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)

    @property
    def trials_path(self) -> Path:
        return self.folder / TRIALS_FILE

    @property
    def meta_path(self) -> Path:
        return self.folder / META_FILE

    def start(self, spec: BenchSpec, resume: bool) -> set[str]:
        """Prepare the folder; returns the ids of trials already done (when resuming).

        A new run refuses a folder that already holds trials (nothing is overwritten); resuming
        refuses a folder whose spec differs.
        """
        self.folder.mkdir(parents=True, exist_ok=True)
        if resume:
            if not self.meta_path.exists():
                raise HarvestBenchError(f"{self.folder}: nothing to resume (no {META_FILE})")
            meta = json.loads(self.meta_path.read_text())
            if meta.get("fingerprint") != spec.fingerprint():
                raise HarvestBenchError(f"{self.folder}: the run was started with another spec "
                                        f"(fingerprint {meta.get('fingerprint')}, now {spec.fingerprint()}); "
                                        "resume it with the same spec or use a new folder")
            meta.setdefault("resumed", []).append(time.strftime("%Y-%m-%d %H:%M:%S %z"))
            self.meta_path.write_text(json.dumps(meta, indent=2))
            return {row["trial_id"] for row in self.rows() if row.get("status") not in RERUN_STATUSES}
        if self.trials_path.exists() and self.trials_path.stat().st_size > 0:
            raise HarvestBenchError(f"{self.folder}: already holds trials; pass --resume to continue it "
                                    "or choose another --out folder")
        self.meta_path.write_text(json.dumps(provenance(spec), indent=2, default=str))
        return set()

    def append(self, row: dict[str, Any]) -> None:
        """Write one row and make sure it is on disk before returning."""
        with open(self.trials_path, "a") as fh:
            fh.write(json.dumps(row, default=str) + "\n")
            fh.flush()
            os.fsync(fh.fileno())

    def all_rows(self) -> list[dict[str, Any]]:
        """Every complete row written so far, in order, re-runs included (a line cut short by an
        interruption is ignored)."""
        if not self.trials_path.exists():
            return []
        rows = []
        for line in self.trials_path.read_text().splitlines():
            try:
                row = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(row, dict) and "trial_id" in row:
                rows.append(row)
        return rows

    def rows(self) -> list[dict[str, Any]]:
        """The row that counts for each trial (its latest), in the order the trials first finished."""
        latest: dict[str, dict[str, Any]] = {}
        for row in self.all_rows():
            latest[row["trial_id"]] = row
        return list(latest.values())

    def crashed_ids(self) -> set[str]:
        """Trials whose latest row is a crash (run again by a resume)."""
        return {row["trial_id"] for row in self.rows() if row.get("status") in RERUN_STATUSES}

    def meta(self) -> dict[str, Any]:
        if not self.meta_path.exists():
            raise HarvestBenchError(f"{self.folder}: not a benchmark run (no {META_FILE})")
        return json.loads(self.meta_path.read_text())
