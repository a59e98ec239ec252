"""The Dask executor: the same table as the local executor, and a lost worker loses no finished row."""

import os

import pytest

from harvestbench.benchmark import RunStore, run_benchmark, spec_from_mapping

distributed = pytest.importorskip("dask.distributed")
dask = pytest.importorskip("dask")

# outcomes that do not depend on machine speed: every trial solves well within its limit
TINY = {"name": "tiny-dask", "scenarios": ["paper_2dof"], "planners": ["astar", "rrt_connect", "kpiece"],
        "runs": 2, "time_limit_s": 20.0, "trajectory": False}


def _table(trials):
    return {r.trial_id: (r.status, r.path) for r in trials.itertuples()}


def test_local_cluster_gives_the_same_table_as_the_local_executor(tmp_path):
    spec = spec_from_mapping(dict(TINY))
    local = run_benchmark(spec, tmp_path / "local", workers=2)
    on_dask = run_benchmark(spec, tmp_path / "dask", workers=2, executor="dask")
    assert len(on_dask) == len(local) == 6 and set(local["status"]) == {"solved"}
    assert _table(on_dask) == _table(local)
    assert set(on_dask["executor"]) == {"dask"}


def test_a_worker_killed_mid_sweep_loses_no_finished_row(tmp_path):
    from harvestbench.benchmark._dask import run_trials_dask

    spec = spec_from_mapping({"scenarios": ["no_path"], "planners": ["rrt_connect"], "runs": 6,
                              "time_limit_s": 1.5, "trajectory": False})
    store = RunStore(tmp_path / "run")
    store.start(spec, resume=False)
    with dask.config.set({"distributed.worker.daemon": False}):
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    killer = distributed.Client(cluster)
    killed = []

    def on_row(row):
        store.append(row)
        if not killed:
            victim = sorted(killer.scheduler_info()["workers"])[0]
            killed.append(victim)
            try:
                killer.run(os._exit, 1, workers=[victim])
            except Exception:  # the worker dies before it can answer
                pass

    try:
        produced = run_trials_dask(spec.trials(), on_row, scheduler=cluster.scheduler_address, grace_s=5.0)
    finally:
        killer.close()
        cluster.close()
    rows = store.rows()
    assert killed and produced == len(rows) == 6
    assert {r["trial_id"] for r in rows} == {t.trial_id for t in spec.trials()}
    assert all(r["status"] in ("timeout", "crash") for r in rows)
