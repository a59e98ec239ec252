"""Run trials in worker processes under a watchdog.

Each trial runs in a fresh child process (OMPL can be seeded once per process, so a fresh process
makes every seed reproducible, and a planner that hangs or crashes takes only its own process with
it). A trial still running `grace_s` after its time limit is killed and recorded as a timeout; a
child that dies is recorded as a crash. `on_row` is called with each row as soon as it exists.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import time
import traceback
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import Callable, Iterable

from ..planners import PlanStatus
from ._trial import TrialSpec, base_row, run_trial

log = logging.getLogger(__name__)

TrialFunction = Callable[[TrialSpec], dict]


def _child(conn, spec: TrialSpec, trial_fn: TrialFunction) -> None:
    try:
        row = trial_fn(spec)
    except Exception as exc:  # bad input surfaces here too: the parent records it as an error row
        row = base_row(spec)
        row.update(status=PlanStatus.ERROR.value, message=f"{type(exc).__name__}: {exc}",
                   traceback=traceback.format_exc(limit=5))
    conn.send(row)
    conn.close()


@dataclass
class _Running:
    spec: TrialSpec
    process: mp.Process
    conn: object
    started: float


def _context() -> mp.context.BaseContext:
    # fork is fast and inherits the imported modules; the parent never plans with OMPL, so every
    # child still starts with OMPL unseeded. Elsewhere, spawn.
    methods = mp.get_all_start_methods()
    return mp.get_context("fork" if "fork" in methods else "spawn")


def run_trials(specs: Iterable[TrialSpec], on_row: Callable[[dict], None], workers: int = 1,
               grace_s: float = 10.0, trial_fn: TrialFunction = run_trial) -> int:
    """Run every trial, at most `workers` at a time; returns how many rows were produced."""
    ctx = _context()
    pending = list(specs)
    running: list[_Running] = []
    produced = 0

    def finish(item: _Running, row: dict) -> None:
        nonlocal produced
        running.remove(item)
        item.process.join(timeout=5)
        if item.process.is_alive():
            item.process.kill()
            item.process.join()
        on_row(row)
        produced += 1

    while pending or running:
        while pending and len(running) < max(1, workers):
            spec = pending.pop(0)
            parent_conn, child_conn = ctx.Pipe(duplex=False)
            process = ctx.Process(target=_child, args=(child_conn, spec, trial_fn), daemon=True)
            process.start()
            child_conn.close()
            running.append(_Running(spec, process, parent_conn, time.perf_counter()))
        ready = wait([r.conn for r in running] + [r.process.sentinel for r in running], timeout=0.2)
        now = time.perf_counter()
        for item in list(running):
            if item.conn in ready or item.conn.poll():
                try:
                    row = item.conn.recv()
                except EOFError:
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
