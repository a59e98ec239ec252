"""The Dask executor: the same table as the local executor, and a lost worker loses no finished row."""

import os
import time

import pytest

from harvestbench.benchmark import RunStore, run_benchmark, spec_from_mapping

distributed = pytest.importorskip("dask.distributed")
dask = pytest.importorskip("dask")

# outcomes that do not depend on machine speed: every trial solves well within its limit
pytestmark = pytest.mark.slow  # the fast tier leaves it out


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


def test_a_worker_killed_mid_sweep_is_restarted_and_every_trial_completes_once(tmp_path):
    """harvestbench's own LocalCluster: one worker is killed when the first row arrives; its nanny
    restarts it (still allowed to start trial processes), Dask re-runs the lost trial, and every trial
    ends exactly once, none as a crash."""
    from harvestbench.benchmark._dask import run_trials_dask

    spec = spec_from_mapping({"scenarios": ["no_path"], "planners": ["rrt_connect"], "runs": 4,
                              "time_limit_s": 1.0, "trajectory": False})
    store = RunStore(tmp_path / "run")
    store.start(spec, resume=False)
    killed, first_workers, restarted_daemonic = [], [], []

    def on_row(row):
        store.append(row)
        if killed:
            return
        client = distributed.get_client()
        first_workers.extend(client.scheduler_info()["workers"])
        victim = sorted(first_workers)[0]
        killed.append(victim)
        try:
            client.run(os._exit, 1, workers=[victim])
        except Exception:  # the worker dies before it can answer
            pass
        for _ in range(600):  # wait for the nanny's new worker, then ask it what it is
            new = set(client.scheduler_info()["workers"]) - set(first_workers)
            if new:
                restarted_daemonic.extend(client.run(_is_daemonic, workers=list(new)).values())
                return
            time.sleep(0.1)

    produced = run_trials_dask(spec.trials(), on_row, workers=2, grace_s=5.0)
    rows = store.rows()
    assert killed and produced == len(store.all_rows()) == len(rows) == 4  # each trial exactly once
    assert {r["trial_id"] for r in rows} == {t.trial_id for t in spec.trials()}
    assert {r["status"] for r in rows} == {"timeout"}, [r["message"] for r in rows if r["status"] != "timeout"]
    assert restarted_daemonic == [False]  # the restarted worker may start trial processes


def _is_daemonic():
    import multiprocessing

    return multiprocessing.current_process().daemon
