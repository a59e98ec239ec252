"""Run trials in fresh worker processes under a watchdog.

Each trial runs in its own child process that starts from a clean interpreter, whatever the calling
process did before: OMPL's random source is one per process and takes a seed only before its first
use, so a child forked from a caller that had planned would inherit an OMPL already seeded, and its
seed would not take effect. On Linux and macOS the children come from a forkserver: a server
process started once (from a fresh interpreter, never from the caller) that imports harvestbench,
OMPL and the compiled kernels once and then forks a warm child per trial; elsewhere, spawn.

A trial still running `grace_s` after its time limit is killed and recorded as a timeout; a child
that dies is recorded as a crash. `on_row` is called with each row as soon as it exists.

A child knows nothing of the caller's state, so it is sent what a trial needs: the trial, the trial
function, the modules or files to import (`imports`, e.g. a spec's), the planners the caller
registered itself (pickled with cloudpickle, so a class defined in a notebook or script travels by
value), and the scenario of a generated family member (built once by the caller).
"""

from __future__ import annotations

import contextlib
import logging
import multiprocessing as mp
import os
import pickle
import sys
import threading
import time
import traceback
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import Any, Callable, Iterable, Sequence

import cloudpickle

from .._errors import HarvestBenchError
from .._limits import MAX_WORKERS, require
from ..planners import PlanStatus
from ..planners._registry import planner_entry, restore_entry
from ._families import ScenarioResolver, is_family_reference
from ._trial import TrialSpec, base_row, run_trial

log = logging.getLogger(__name__)

#: a trial: its spec and the resolver that holds its scenario -> its row
TrialFunction = Callable[[TrialSpec, ScenarioResolver], dict]
#: what the trial server imports once, before it forks any trial
SERVER_PRELOAD = ["harvestbench.benchmark._server"]


@dataclass(frozen=True)
class TrialJob:
    """Everything a fresh child process needs to run one trial (sent pickled with cloudpickle)."""

    spec: TrialSpec
    trial_fn: TrialFunction
    imports: tuple[str, ...] = ()
    planners: tuple[bytes, ...] = ()
    scenario: Any = None

    def prepare(self) -> ScenarioResolver:
        """Import the plugins, register the caller's own planners; the resolver of the trial's scenario
        (holding the generated scenario its parent sent)."""
        if self.imports:
            from ._spec import import_plugins

            import_plugins(list(self.imports))
        for blob in self.planners:
            restore_entry(pickle.loads(blob))
        return ScenarioResolver({self.spec.scenario: self.scenario} if self.scenario is not None else None)


def limit_memory(megabytes: int) -> None:
    """Cap this process's address space at `megabytes` (where the platform allows it): an allocation
    beyond it fails with MemoryError instead of taking the machine down."""
    try:
        import resource
    except ImportError:  # not on this platform
        return
    limit = int(megabytes) * 2 ** 20
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def die_with_runner(lifeline) -> None:
    """End this trial process the moment the process that runs the trials ends, however it ends
    (SIGKILL included): `lifeline` is the read end of a pipe whose only write end the runner holds and
    never writes; a daemon thread waits on it, and its end of file exits the process. (A trial's parent
    is a forkserver, which need not end with the runner, so the parent's death is no signal.)"""
    def watch() -> None:
        try:
            lifeline.poll(None)
        except (OSError, EOFError):
            pass
        os._exit(1)

    threading.Thread(target=watch, name="harvestbench-lifeline", daemon=True).start()


def _child(conn, payload: bytes, lifeline=None) -> None:
    if lifeline is not None:
        die_with_runner(lifeline)
    memory = None
    try:
        job: TrialJob = pickle.loads(payload)
        memory = job.spec.memory_limit_mb
        limit_memory(memory)
        row = job.trial_fn(job.spec, job.prepare())
    except MemoryError:
        row = {"status": PlanStatus.MEMORY_LIMIT.value,
               "message": f"the trial ran out of memory (its limit: {memory} MB, the spec's memory_limit_mb)"}
    except Exception as exc:  # bad input surfaces here too: the parent records it as an error row
        row = {"status": PlanStatus.ERROR.value, "message": f"{type(exc).__name__}: {exc}",
               "traceback": traceback.format_exc(limit=5)}
    try:
        conn.send(row)
    except MemoryError:  # the row itself does not fit any more: say so in a small one
        conn.send({"status": PlanStatus.MEMORY_LIMIT.value, "message": f"the trial ran out of memory ({memory} MB)"})
    conn.close()


@dataclass
class _Running:
    spec: TrialSpec
    process: mp.Process
    conn: object
    started: float
    lifeline: Any = None  # the write end of the child's lifeline (`die_with_runner`)


def process_context() -> mp.context.BaseContext:
    """The start method of trial processes: a warm forkserver where there is one, else spawn."""
    if "forkserver" in mp.get_all_start_methods():
        ctx = mp.get_context("forkserver")
        ctx.set_forkserver_preload(SERVER_PRELOAD)  # takes effect when the server first starts
        return ctx
    return mp.get_context("spawn")


_MAIN_LOCK = threading.Lock()


@contextlib.contextmanager
def _main_module_hidden():
    """While a trial process starts, hide the caller's main module from multiprocessing.

    A forkserver or spawn child would otherwise run the caller's script again (as `__mp_main__`)
    before its trial: slow, and a script without an `if __name__ == "__main__":` guard would start
    its benchmark again in every trial. Trials need nothing from it: what they use is sent with them.
    """
    with _MAIN_LOCK:  # threads that start trials (a Dask worker's) take turns
        main = sys.modules.get("__main__")
        saved = {k: main.__dict__[k] for k in ("__spec__", "__file__") if main is not None and k in main.__dict__}
        try:
            if main is not None:
                main.__dict__["__spec__"] = None
                main.__dict__.pop("__file__", None)
            yield
        finally:
            if main is not None:
                main.__dict__.update(saved)


def user_planners(names: Iterable[str]) -> tuple[bytes, ...]:
    """The registry entries of the planners in `names` that the caller registered itself, pickled
    (those from plugin files the trial process imports itself are left out).

    A planner that cannot be pickled is an error before any trial runs.
    """
    from ._spec import PLUGIN_PREFIX

    blobs = []
    for name in sorted(set(names)):
        entry = planner_entry(name)
        if entry.builtin or getattr(entry.factory, "__module__", "").startswith(PLUGIN_PREFIX):
            continue
        try:
            blobs.append(cloudpickle.dumps(entry))
        except Exception as exc:
            raise HarvestBenchError(f"planner '{name}' cannot be sent to the trial processes ({type(exc).__name__}: "
                                    f"{exc}); define it in a module or .py file and import it") from None
    return tuple(blobs)


def trial_jobs(specs: Sequence[TrialSpec], trial_fn: TrialFunction = run_trial, imports: Sequence[str] = (),
               resolver: ScenarioResolver | None = None) -> list[TrialJob]:
    """The jobs of `specs`: each trial with the planners, plugins and generated scenario it needs (from
    `resolver`, the spec's: its family members are built already; None: a new one builds them)."""
    planners = user_planners(s.planner for s in specs)
    resolver = ScenarioResolver() if resolver is None else resolver
    return [TrialJob(spec, trial_fn, tuple(imports), planners,
                     resolver.resolved(spec.scenario) if is_family_reference(spec.scenario) else None)
            for spec in specs]


def run_trials(specs: Iterable[TrialSpec], on_row: Callable[[dict], None], workers: int = 1,
               grace_s: float = 10.0, trial_fn: TrialFunction = run_trial, imports: Sequence[str] = (),
               resolver: ScenarioResolver | None = None) -> int:
    """Run every trial, at most `workers` at a time, each in a fresh process; returns the rows produced.

    imports : modules or .py files each trial process imports first (those that register planners).
    resolver : the scenarios of family references (the spec's; None: built here).
    """
    return run_jobs(trial_jobs(list(specs), trial_fn, imports, resolver), on_row, workers, grace_s)


def check_workers(what: str, workers: Any) -> int:
    """`workers` if it is an integer in [1, MAX_WORKERS], else an `InputError` naming `what` (0 is not
    quietly 1)."""
    return require(f"{what}: workers must be an integer from 1 to {MAX_WORKERS}", workers, 1, MAX_WORKERS,
                   integer=True, whole_floats=False)  # 2.0 workers is a slip, not a count


def run_jobs(jobs: Iterable[TrialJob], on_row: Callable[[dict], None], workers: int = 1,
             grace_s: float = 10.0) -> int:
    """Run prepared `TrialJob`s (see `run_trials`)."""
    check_workers("run_trials", workers)
    ctx = process_context()
    pending = list(jobs)
    running: list[_Running] = []
    produced = 0

    def finish(item: _Running, row: dict) -> None:
        nonlocal produced
        running.remove(item)
        item.process.join(timeout=5)
        if item.process.is_alive():
            item.process.kill()
            item.process.join()
        item.lifeline.close()
        on_row(row)
        produced += 1

    while pending or running:
        while pending and len(running) < max(1, workers):
            job = pending.pop(0)
            parent_conn, child_conn = ctx.Pipe(duplex=False)
            life_r, life_w = ctx.Pipe(duplex=False)  # the child's lifeline: closed when this process ends
            process = ctx.Process(target=_child, args=(child_conn, cloudpickle.dumps(job), life_r), daemon=True)
            try:
                with _main_module_hidden():
                    process.start()
            except BaseException:
                for end in (parent_conn, child_conn, life_r, life_w):
                    end.close()
                raise
            child_conn.close()
            life_r.close()
            running.append(_Running(job.spec, process, parent_conn, time.perf_counter(), life_w))
        ready = wait([r.conn for r in running] + [r.process.sentinel for r in running], timeout=0.2)
        now = time.perf_counter()
        for item in list(running):
            if item.conn in ready or item.conn.poll():
                try:
                    row = item.conn.recv()
                    if row.get("trial_id") != item.spec.trial_id:  # the child failed before its trial ran
                        row = {**base_row(item.spec), **row}
                except EOFError:
                    item.process.join(timeout=5)  # its exit code is known once it is reaped
                    row = _failure(item, PlanStatus.CRASH, f"the worker died (exit code {item.process.exitcode})")
                finish(item, row)
            elif item.process.sentinel in ready and not item.process.is_alive():
                finish(item, _failure(item, PlanStatus.CRASH,
                                      f"the worker died (exit code {item.process.exitcode}) without a result"))
            elif now - item.started > item.spec.time_limit_s + grace_s:
                item.process.kill()
                finish(item, _failure(item, PlanStatus.TIMEOUT,
                                      f"killed by the watchdog {now - item.started:.1f} s after it started "
                                      f"(limit {item.spec.time_limit_s} s + grace {grace_s} s)"))
    return produced


def _failure(item: _Running, status: PlanStatus, message: str) -> dict:
    log.warning("trial %s: %s", item.spec.trial_id, message)
    row = base_row(item.spec)
    row.update(status=status.value, message=message, wall_time_s=time.perf_counter() - item.started,
               planning_time_s=None)
    return row
