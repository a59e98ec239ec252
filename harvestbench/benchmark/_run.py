"""Run a benchmark spec into a run folder, with a progress line, and hand back the trials as a DataFrame."""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Callable, TextIO

import pandas as pd

from .._errors import HarvestBenchError, InputError
from ._runner import check_workers, run_trials
from ._spec import BenchSpec
from ._store import RunStore
from ._trial import run_trial

log = logging.getLogger(__name__)


class Progress:
    """One self-overwriting status line: trials done, successes, elapsed and remaining time. The
    remaining time is estimated from the trials after the first `workers` (one a worker): theirs holds
    the start of the trial processes (imports, loading the kernels), which the later ones do not pay."""

    def __init__(self, total: int, stream: TextIO | None = None, workers: int = 1):
        self.total, self.done, self.solved = total, 0, 0
        self.started = time.perf_counter()
        self.warm = max(1, min(int(workers), total))  # completions that paid a worker's start
        self.warm_done: float | None = None  # when the last of them ended
        self.stream = stream

    def remaining_s(self, now: float) -> float | None:
        """The estimated seconds left (None: not known before a trial after the first `workers` ends)."""
        if self.done >= self.total:
            return 0.0
        if self.warm_done is None or self.done <= self.warm:
            return None
        return (now - self.warm_done) / (self.done - self.warm) * (self.total - self.done)

    def __call__(self, row: dict) -> None:
        self.done += 1
        self.solved += bool(row.get("success"))
        now = time.perf_counter()
        if self.done == self.warm:
            self.warm_done = now
        if self.stream is None:
            return
        elapsed = now - self.started
        remaining = self.remaining_s(now)
        left = "   estimating" if remaining is None else f"~{remaining:4.0f} s left"
        line = (f"[{self.done}/{self.total}] {self.solved} solved, {elapsed:5.0f} s elapsed, {left}"
                f"  {row['scenario'][:22]:22s} {row['planner_label'][:16]:16s} {row.get('status') or ''}")
        tty = getattr(self.stream, "isatty", lambda: False)()
        self.stream.write(("\r" + line + ("\n" if self.done == self.total else "")) if tty else line + "\n")
        self.stream.flush()


def run_benchmark(spec: BenchSpec, out_dir: str | Path, workers: int | None = None, resume: bool = False,
                  progress: TextIO | None = None, grace_s: float = 10.0,
                  trial_fn: Callable[..., dict] = run_trial, executor: str = "local",
                  scheduler: str | None = None) -> pd.DataFrame:
    """Run every trial of `spec` not yet in `out_dir` (see `RunStore`) and return all rows as a DataFrame.

    workers : trials in parallel (default: the spec's). progress : a stream for the progress line
    (None: quiet). executor : 'local' (child processes of this one) or 'dask' (a Dask cluster at
    `scheduler`, or a LocalCluster of `workers` processes when None). Each row is on disk the moment
    its trial ends, whichever executor ran it. trial_fn : what a trial process runs,
    `trial_fn(trial_spec, resolver) -> row` (`run_trial`; the `ScenarioResolver` holds the trial's
    scenario).
    """
    if executor not in ("local", "dask"):
        raise InputError(f"run_benchmark: executor must be 'local' or 'dask', got '{executor}'")
    if workers is not None:
        check_workers("run_benchmark", workers)
    store = RunStore(out_dir)
    done = store.start(spec, resume)  # takes the folder's lock: a second run there is refused
    try:
        return _run_started(spec, store, done, workers, resume, progress, grace_s, trial_fn, executor, scheduler)
    finally:
        store.unlock()


def load_compiled_planners(planners: list[str], progress: TextIO | None = None) -> None:
    """Compile (the first time) or load the fast backend's kernels and those of the compiled planners
    (`BasePlanner.compiled`) among `planners` in this process, on a tiny problem, before any trial starts, saying so on
    `progress`: numba caches them on disk, so the trial server and each trial process then load them
    in milliseconds, and no first compile (a minute or more) runs silently or into a trial's watchdog.
    Planners that are not compiled are not made here (an OMPL planner made in the caller's process
    would use up OMPL's seeding)."""
    from .._context import PlanningContext
    from .._robot import load_robot
    from .._scene import Scene
    from ..planners import make_planner, planner_entry

    compiled = [p for p in planners if getattr(planner_entry(p).factory, "compiled", False)]
    if progress is not None:
        which = f" and the planners' ({', '.join(compiled)})" if compiled else ""
        progress.write(f"loading the compiled collision kernels{which} (the first run after an install compiles "
                       "them: a minute or more)\n")
        progress.flush()
    context = PlanningContext(load_robot("planar_2r"), Scene(), backend="fast")
    context.planning  # the collision kernels
    for name in compiled:
        make_planner(name, context)


def _run_started(spec: BenchSpec, store: RunStore, done: set[str], workers: int | None, resume: bool,
                 progress: TextIO | None, grace_s: float, trial_fn: Callable[..., dict], executor: str,
                 scheduler: str | None) -> pd.DataFrame:
    out_dir = store.folder
    todo = [t for t in spec.trials() if t.trial_id not in done]
    if resume:
        crashed = store.crashed_ids() & {t.trial_id for t in todo}
        log.info("resuming %s: %d of %d trials already done; %d crashed trial(s) run again", out_dir, len(done),
                 len(spec.trials()), len(crashed))
        if progress is not None:
            torn = (f"; dropped a torn last line of {len(store.torn)} characters (a row cut short when the run "
                    "was interrupted), its trial runs again" if store.torn else "")
            unreadable = (f"; {len(store.unreadable)} unreadable line(s) left out: "
                          + ", ".join(str(n) for n, _ in store.unreadable[:10]) if store.unreadable else "")
            progress.write(f"resuming: {len(done)} of {len(spec.trials())} trials done, {len(todo)} to run "
                           f"({len(crashed)} of them crashed before and run again){torn}{unreadable}\n")
    load_compiled_planners(sorted({t.planner for t in todo}), progress)
    bar = Progress(len(todo), progress, workers=workers or spec.workers)

    def on_row(row: dict) -> None:
        store.append(row)
        bar(row)

    if executor == "dask" or scheduler is not None:
        from ._dask import run_trials_dask

        run_trials_dask(todo, on_row, scheduler=scheduler, workers=workers or spec.workers, grace_s=grace_s,
                        trial_fn=trial_fn, imports=spec.imports, resolver=spec.resolver)
    else:
        run_trials(todo, on_row, workers=workers or spec.workers, grace_s=grace_s, trial_fn=trial_fn,
                   imports=spec.imports, resolver=spec.resolver)
    if store.unwritten:
        rescued = store.rescue()
        raise HarvestBenchError(f"{store.trials_path}: {len(store.unwritten)} row(s) could not be written there; "
                                f"they are saved in {rescued}")
    rows = {row["trial_id"]: row for row in store.rows()}
    return pd.DataFrame([rows[t.trial_id] for t in spec.trials() if t.trial_id in rows])


def default_out_dir(spec: BenchSpec) -> Path:
    """reports/runs/<spec name>-<date>-<time>."""
    return Path("reports") / "runs" / f"{spec.name}-{time.strftime('%Y%m%d-%H%M%S')}"


