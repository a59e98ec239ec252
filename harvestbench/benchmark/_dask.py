"""Run trials on a Dask distributed cluster (optional: `pip install harvestbench[dask]`).

Each trial is one Dask task. On its worker the task runs the trial exactly as the local executor
does: in a child process under the same watchdog (a hung planner is killed and recorded, the worker
survives). The client receives rows as tasks finish and hands each to `on_row` (which writes it), so
a lost worker loses only its running trial: Dask retries it (`retries`), and a trial that still
cannot finish is recorded as a crash.

Workers must be allowed to start child processes (`distributed.worker.daemon: False`). A nanny reads
that setting from the configuration of its own process each time it (re)starts a worker, so
harvestbench keeps it set for the whole life of its LocalCluster (a worker the nanny restarts after a
crash may start trial processes too); for workers you start yourself, set
`DASK_DISTRIBUTED__WORKER__DAEMON=False` in the environment of the `dask worker` command.
"""

from __future__ import annotations

import logging
import uuid
from typing import Callable, Iterable, Sequence

from .._errors import HarvestBenchError
from ..planners import PlanStatus
from ._families import ScenarioResolver
from ._runner import TrialFunction, TrialJob, check_workers, run_jobs, trial_jobs
from ._trial import TrialSpec, base_row, run_trial

log = logging.getLogger(__name__)

#: how long to try to reach a scheduler given by address [s]
CONNECT_TIMEOUT_S = 10.0


def _dask():
    try:
        import dask
        from dask import distributed
    except ImportError:
        raise HarvestBenchError("the Dask executor needs the optional extra: pip install 'harvestbench[dask]'") from None
    return dask, distributed


def watched_trial(job: TrialJob, grace_s: float) -> dict:
    """Run one trial in a watched, fresh child process of this (worker) process and return its row."""
    rows: list[dict] = []
    run_jobs([job], rows.append, workers=1, grace_s=grace_s)
    row = rows[0]
    row["executor"] = "dask"
    try:
        from dask.distributed import get_worker

        row["dask_worker"] = get_worker().address
    except (ImportError, ValueError):  # not on a worker (called directly)
        pass
    return row


def run_trials_dask(specs: Iterable[TrialSpec], on_row: Callable[[dict], None], scheduler: str | None = None,
                    workers: int = 2, grace_s: float = 10.0, retries: int = 1,
                    trial_fn: TrialFunction = run_trial, imports: Sequence[str] = (),
                    resolver: ScenarioResolver | None = None) -> int:
    """Send every trial to the cluster at `scheduler` (None: a LocalCluster of `workers` processes).

    imports : modules or .py files each trial process imports first (those that register planners).
    resolver : the scenarios of family references (the spec's; None: built here).
    """
    dask, distributed = _dask()
    specs = list(specs)
    if not specs:
        return 0
    check_workers("run_trials_dask", workers)
    jobs = trial_jobs(specs, trial_fn, imports, resolver)
    with dask.config.set({"distributed.worker.daemon": False}):  # for restarted workers too: the whole run
        return _run_on_cluster(distributed, jobs, on_row, scheduler, workers, grace_s, retries)


def _run_on_cluster(distributed, jobs: list[TrialJob], on_row: Callable[[dict], None], scheduler: str | None,
                    workers: int, grace_s: float, retries: int) -> int:
    cluster = None
    if scheduler is None:
        cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                           dashboard_address=None)
        client = distributed.Client(cluster)
    else:
        try:
            client = distributed.Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, ValueError, TimeoutError, TypeError) as exc:
            raise HarvestBenchError(f"--scheduler {str(scheduler)[:200]!r}: cannot reach a Dask scheduler there "
                                    f"({type(exc).__name__}: {str(exc)[:200]})") from None
    try:
        run_id = uuid.uuid4().hex[:8]
        futures = {client.submit(watched_trial, job, grace_s, key=f"trial-{run_id}-{i}",
                                 retries=retries, pure=False): job.spec for i, job in enumerate(jobs)}
        produced = 0
        for future in distributed.as_completed(futures):
            spec = futures[future]
            try:
                row = future.result()
            except Exception as exc:  # the task failed on every try (e.g. its workers kept dying)
                log.warning("trial %s failed on the cluster: %s", spec.trial_id, exc)
                row = base_row(spec)
                row.update(status=PlanStatus.CRASH.value, executor="dask",
                           message=f"the trial failed on the cluster after {retries + 1} tries: {type(exc).__name__}: {exc}")
            on_row(row)
            produced += 1
            del futures[future]  # its row is on disk: released, so a worker lost later is not asked to
            future.release()  # compute it again (Dask recomputes the results a dead worker held)
        return produced
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
