"""Faults lose nothing: a torn last line is repaired by a resume, unreadable lines are named by the
report, a corrupt meta.json is an error, an unwritable folder is refused before any trial, a row that
cannot be written is saved elsewhere, a trial over its memory limit is recorded as such, and trial
processes leave nothing in $TMPDIR. (A killed Dask worker: tests/test_dask.py.)"""

import json
import os
import subprocess
import sys
import tempfile
from dataclasses import dataclass

import numpy as np
import pytest

import harvestbench as hb
from _limits import subprocess_timeout_s
from harvestbench.benchmark import RunStore, build_report, run_benchmark, spec_from_mapping
from harvestbench.benchmark import _store
from harvestbench.cli import main

SPEC = {"scenarios": ["paper_2dof"], "planners": ["astar"], "runs": 3, "trajectory": False}


@pytest.fixture
def finished_run(tmp_path):
    spec = spec_from_mapping(dict(SPEC))
    run_benchmark(spec, tmp_path / "run")
    return spec, tmp_path / "run"


def test_a_resume_repairs_a_torn_last_line_and_runs_its_trial_again(finished_run, capsys):
    spec, folder = finished_run
    path = folder / "trials.jsonl"
    text = path.read_text()
    path.write_text(text[: len(text) - len(text.splitlines()[-1]) // 2 - 1])  # a power cut mid-row
    torn_trial = json.loads(text.splitlines()[-1])["trial_id"]
    assert len(RunStore(folder).rows()) == 2
    resumed = run_benchmark(spec, folder, resume=True, progress=sys.stdout)
    assert "dropped a torn last line" in capsys.readouterr().out
    lines = path.read_text().splitlines()
    assert len(lines) == 3 and all(json.loads(line)["status"] == "solved" for line in lines)
    assert json.loads(lines[-1])["trial_id"] == torn_trial and list(resumed["seed"]) == [0, 1, 2]
    assert build_report(folder, figures=False, arena=False).warning == ""


def test_the_report_names_lines_that_are_not_rows(finished_run):
    _, folder = finished_run
    with open(folder / "trials.jsonl", "a") as fh:
        fh.write("{}\n[1, 2]\nnot json at all\n")
    report = build_report(folder, figures=False, arena=False)
    assert "3 line(s)" in report.warning and "line 4" in report.warning and "6 (not JSON" in report.warning
    assert len(report.trials) == 3 and report.summary["runs"].iloc[0] == 3


def test_a_corrupt_meta_json_is_an_error_that_names_it(finished_run, capsys):
    spec, folder = finished_run
    (folder / "meta.json").write_text("{not json")
    with pytest.raises(hb.HarvestBenchError, match=r"meta.json: not a readable run description"):
        build_report(folder)
    with pytest.raises(hb.HarvestBenchError, match=r"meta.json"):
        run_benchmark(spec, folder, resume=True)
    assert main(["report", str(folder)]) == 2 and "meta.json" in capsys.readouterr().err
    (folder / "meta.json").write_text("[1, 2]")
    with pytest.raises(hb.HarvestBenchError, match=r"expected a JSON object"):
        build_report(folder)


def never(spec, resolver=None):  # a trial function that must not run
    raise AssertionError("a trial ran")


def test_an_unwritable_run_folder_is_refused_before_any_trial(tmp_path, capsys):
    spec = spec_from_mapping(dict(SPEC))
    with pytest.raises(hb.HarvestBenchError, match=r"run folder /proc/harvestbench-x/run: cannot write"):
        run_benchmark(spec, "/proc/harvestbench-x/run", trial_fn=never)
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(hb.HarvestBenchError, match=r"exists and is not a folder"):
        run_benchmark(spec, blocker, trial_fn=never)


def test_a_row_that_cannot_be_written_is_saved_elsewhere(tmp_path, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # where the rescue file goes
    real_open, calls = open, []

    def disk_full_on_the_second_row(path, mode="r", *args, **kwargs):
        if str(path).endswith("trials.jsonl") and mode == "a":
            calls.append(path)
            if len(calls) == 2:
                raise OSError(28, "No space left on device")
        return real_open(path, mode, *args, **kwargs)

    monkeypatch.setattr(_store, "open", disk_full_on_the_second_row, raising=False)
    spec = spec_from_mapping(dict(SPEC))
    with pytest.raises(hb.HarvestBenchError, match=r"1 row\(s\) could not be written.*saved in (\S+)") as err:
        run_benchmark(spec, tmp_path / "run")
    rescued = err.value.args[0].rsplit("saved in ", 1)[1]
    kept = [json.loads(line) for line in real_open(rescued)]
    written = RunStore(tmp_path / "run").rows()
    assert len(kept) == 1 and len(written) == 2
    assert {r["trial_id"] for r in kept + written} == {t.trial_id for t in spec.trials()}  # nothing lost


@dataclass(frozen=True)
class _NoOptions:
    pass


class _Greedy(hb.BasePlanner):
    """Asks for 8 GB at once."""

    name = "test_greedy"
    Options = _NoOptions

    def _solve(self, start, goal, deadline, seed):
        hog = np.ones(10 ** 9)  # 8 GB
        return hb.SolveOutcome(hb.PlanStatus.SOLVED, np.array([start, goal]) + hog[:1], 1, "")


@pytest.mark.slow
def test_a_trial_over_its_memory_limit_is_recorded_as_such(tmp_path):
    hb.register_planner("test_greedy", _Greedy)
    try:
        spec = spec_from_mapping({**SPEC, "planners": ["test_greedy", "astar"], "runs": 1, "memory_limit_mb": 2048})
        trials = run_benchmark(spec, tmp_path / "run").set_index("planner_label")
    finally:
        hb.unregister_planner("test_greedy")
    assert trials.loc["test_greedy", "status"] == "memory_limit"
    assert "out of memory" in trials.loc["test_greedy", "message"]
    assert trials.loc["astar", "status"] == "solved"  # the limit leaves a real planner its room


@pytest.mark.slow
def test_trial_processes_leave_nothing_in_the_temporary_folder(tmp_path):
    """A command-line sweep whose trials plan, simplify and time-parametrise with OMPL, and which ends
    as the command line always does: no OMPL log files, no multiprocessing folders left behind."""
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    cli = subprocess.run([sys.executable, "-m", "harvestbench.cli", "bench", "--scenario", "paper_2dof", "--planner",
                          "rrt_connect,kpiece", "--runs", "1", "--simplify", "0.2", "--workers", "2", "--out", "run"],
                         cwd=tmp_path, timeout=subprocess_timeout_s(), capture_output=True, text=True, env=dict(os.environ, TMPDIR=str(scratch)))
    assert cli.returncode == 0 and "Traceback" not in cli.stderr, cli.stderr
    assert len(RunStore(tmp_path / "run").rows()) == 2
    assert sorted(os.listdir(scratch)) == []  # no OMPL logs, no multiprocessing folders


# ----------------------------------------------------------------------------- round 3: caches
def _box_mesh(size=(0.1, 0.06, 0.04)):
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float) * np.array(size) / 2
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4),
             (1, 5, 7), (1, 7, 3)]
    return hb.Mesh(corners, np.array(faces), source="box")


@pytest.mark.slow
@pytest.mark.parametrize("poison", ["radii shrunk", "radii shrunk, checksum redone", "wrong shapes", "garbage",
                                    "another mesh's fit"])
def test_a_poisoned_sphere_fit_cache_is_detected_and_fitted_again(tmp_path, monkeypatch, caplog, poison):
    from harvestbench.collision import _spheres as S

    monkeypatch.setenv("HARVESTBENCH_CACHE", str(tmp_path))
    monkeypatch.setattr(S, "_CACHE", {})
    mesh = _box_mesh()
    centres, radii = S.fit_spheres(mesh)
    assert S.coverage_margin(mesh, centres, radii) >= 0
    (stored,) = (tmp_path / "spheres").glob("*.npz")
    data = dict(np.load(stored))
    if poison.startswith("radii shrunk"):
        data["radii"] = data["radii"] * 0.5
        if "checksum" in poison:
            data["checksum"] = np.array(S._checksum(data["centres"], data["radii"]))
        np.savez(stored, **data)
    elif poison == "wrong shapes":
        data["centres"] = data["centres"][:, :2]
        np.savez(stored, **data)
    elif poison == "garbage":
        stored.write_bytes(b"not a zip file at all")
    else:
        other = _box_mesh((0.02, 0.02, 0.02))
        oc, orad = S._fit(other, S.SPHERE_EXCESS_M, S.MAX_SPHERES)
        np.savez(stored, centres=oc, radii=orad, key=np.array("another|key"), checksum=np.array(S._checksum(oc, orad)))
    monkeypatch.setattr(S, "_CACHE", {})
    with caplog.at_level("WARNING", logger="harvestbench.collision._spheres"):
        again = S.fit_spheres(mesh)
    assert "fitting the mesh again" in caplog.text and str(stored) in caplog.text
    assert np.array_equal(again[0], centres) and np.array_equal(again[1], radii)  # the fit, not the poison
    monkeypatch.setattr(S, "_CACHE", {})
    caplog.clear()
    with caplog.at_level("WARNING", logger="harvestbench.collision._spheres"):
        third = S.fit_spheres(mesh)  # the file was replaced by a good one
    assert caplog.text == "" and np.array_equal(third[1], radii)


@pytest.mark.slow
# ----------------------------------------------------------------------------- round 3: one run per folder
def test_a_second_run_into_a_folder_in_use_is_refused_and_a_dead_runs_lock_is_free(tmp_path):
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["astar"], "runs": 1, "trajectory": False})
    holder = RunStore(tmp_path / "run")
    holder.folder.mkdir()
    holder.lock()  # a run in progress (this process, another open file: flock refuses it as it would another process)
    try:
        with pytest.raises(hb.HarvestBenchError, match=rf"in use by another run \(pid {os.getpid()} on host"):
            run_benchmark(spec, tmp_path / "run")
        with pytest.raises(hb.HarvestBenchError, match="in use by another run"):
            run_benchmark(spec, tmp_path / "run", resume=True)
        assert not (tmp_path / "run" / "trials.jsonl").exists()  # nothing written by the refused runs
    finally:
        holder.unlock()
    # a run killed while it held the lock: the kernel released it with the process; its text is left
    code = (f"from harvestbench.benchmark import RunStore\nimport os\ns = RunStore({str(tmp_path / 'run')!r})\n"
            "s.lock()\nos._exit(9)\n")
    assert subprocess.run([sys.executable, "-c", code], timeout=subprocess_timeout_s()).returncode == 9
    assert '"pid"' in (tmp_path / "run" / _store.LOCK_FILE).read_text()
    rows = run_benchmark(spec, tmp_path / "run")
    assert len(rows) == 1
    again = RunStore(tmp_path / "run")
    again.lock()  # released when the run ended
    again.unlock()


# ----------------------------------------------------------------------------- round 3: no orphans
SLEEPER = '''
import os, time
from dataclasses import dataclass
from harvestbench.planners import BasePlanner, PlanStatus, SolveOutcome, register_planner


@dataclass(frozen=True)
class Options:
    pass


class Sleeper(BasePlanner):
    name = "test_sleeper"
    Options = Options

    def _solve(self, start, goal, deadline, seed):
        with open(os.environ["SLEEPER_MARK"], "w") as fh:
            fh.write(str(os.getpid()))
        while time.perf_counter() < deadline:
            time.sleep(0.05)
        return SolveOutcome(PlanStatus.TIMEOUT)


register_planner("test_sleeper", Sleeper, Options, replace=True)
'''


def _gone(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/status") as fh:
            return any(line.startswith("State:") and "Z" in line.split()[1] for line in fh)
    except FileNotFoundError:
        return True


@pytest.mark.slow
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG is Linux's")
@pytest.mark.parametrize("signal_name", ["SIGTERM", "SIGKILL"])
def test_killing_the_cli_leaves_no_trial_process(tmp_path, signal_name):
    import signal
    import time

    (tmp_path / "sleeper.py").write_text(SLEEPER)
    (tmp_path / "spec.yaml").write_text(json.dumps({"scenarios": ["paper_2dof"], "planners": ["test_sleeper"], "runs": 1,
                                                    "time_limit_s": 60, "trajectory": False,
                                                    "imports": ["sleeper.py"]}))
    mark = tmp_path / "trial.pid"
    env = dict(os.environ, SLEEPER_MARK=str(mark))
    cli = subprocess.Popen([sys.executable, "-m", "harvestbench.cli", "bench", str(tmp_path / "spec.yaml"), "--out",
                            str(tmp_path / "run")], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 120
        while not (mark.exists() and mark.read_text()) and time.monotonic() < deadline and cli.poll() is None:
            time.sleep(0.1)
        assert mark.exists(), cli.communicate(timeout=30)
        trial = int(mark.read_text())
        cli.send_signal(getattr(signal, signal_name))
        cli.wait(timeout=30)
        if signal_name == "SIGTERM":
            assert cli.returncode == 143 and "terminated" in cli.stderr.read()
        gone_by = time.monotonic() + 5
        while not _gone(trial) and time.monotonic() < gone_by:
            time.sleep(0.1)
        assert _gone(trial), f"the trial process {trial} is still running after the CLI got {signal_name}"
    finally:
        if cli.poll() is None:
            cli.kill()
        if mark.exists() and mark.read_text() and not _gone(int(mark.read_text())):
            os.kill(int(mark.read_text()), signal.SIGKILL)


@pytest.mark.slow
# ----------------------------------------------------------------------------- round 3: no hang, no traceback
def test_the_report_of_a_run_whose_rows_are_a_fifo_is_an_error_not_a_hang(finished_run):
    _, folder = finished_run
    (folder / "trials.jsonl").unlink()
    os.mkfifo(folder / "trials.jsonl")
    done = subprocess.run([sys.executable, "-m", "harvestbench.cli", "report", str(folder)], capture_output=True,
                          text=True, timeout=subprocess_timeout_s())
    assert done.returncode == 2 and "trials.jsonl: not a regular file" in done.stderr, done.stderr


def test_view_of_a_row_with_a_path_edited_into_text_is_a_one_line_error(finished_run, capsys):
    _, folder = finished_run
    rows = [json.loads(line) for line in (folder / "trials.jsonl").read_text().splitlines()]
    solved = next(r for r in rows if r["path"])
    solved["path"] = [["a", "b"]] * 3
    (folder / "trials.jsonl").write_text("\n".join(json.dumps(r) for r in rows) + "\n")
    code = main(["view", str(folder), "--trial", solved["trial_id"], "--export", str(folder / "v.html")])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert f"trial {solved['trial_id']}: its path must be real numbers, got str 'a'" in err, err


@pytest.mark.slow
def test_without_a_writable_cache_folder_compiled_code_still_imports(tmp_path):
    """An install whose __pycache__ cannot be written and no writable home (user `nobody`): numba's
    `cache=True` fails at import ('no locator available') unless harvestbench gives it a folder."""
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__pycache__").write_text("a file where numba would make its folder")
    (pkg / "collision").write_text("likewise")
    (pkg / "kern.py").write_text("from numba import njit\n\n@njit(cache=True)\ndef f(x):\n    return 2 * x\n")
    blocked = tmp_path / "no-home"
    blocked.write_text("")
    code = ("import logging, sys\nfrom pathlib import Path\nfrom harvestbench._numba_cache import ensure_numba_cache\n"
            "logging.basicConfig()\n"
            "print(ensure_numba_cache(Path(sys.argv[1])))\nsys.path.insert(0, sys.argv[1])\nimport kern\nprint(kern.f(21))\n")
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env.update(XDG_CACHE_HOME=str(blocked / "cache"), HOME=str(blocked / "home"), TMPDIR=str(tmp_path))  # its folder here
    done = subprocess.run([sys.executable, "-c", code, str(pkg)], env=env, capture_output=True, text=True, timeout=subprocess_timeout_s())
    assert done.returncode == 0, done.stderr[-2000:]
    folder, answer = done.stdout.split()
    assert answer == "42" and folder.startswith(str(tmp_path / "harvestbench-numba-"))
    assert "numba can cache compiled kernels neither" in done.stderr  # said once


@pytest.mark.slow
def test_a_corrupted_numba_cache_of_a_kernel_is_compiled_again_not_a_traceback():
    run = lambda code: subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=subprocess_timeout_s())
    first = run("from harvestbench.planners._native_rrt import halton01\nprint(halton01(3, 2.0, 0.1))\n"
                "print(halton01._cache._cache_path)")
    assert first.returncode == 0, first.stderr[-2000:]
    folder = first.stdout.split()[1]
    data = list(__import__("pathlib").Path(folder).glob("_native_rrt.halton01-*.nbc"))
    assert data
    for path in data:
        path.write_bytes(os.urandom(200))  # what a torn write or a foreign build leaves
    second = run("import logging\nlogging.basicConfig()\nfrom harvestbench.planners._native_rrt import halton01\n"
                 "print(halton01(3, 2.0, 0.1))")
    assert second.returncode == 0 and second.stdout.split() == ["0.85"], second.stderr[-2000:]
    assert "is unreadable" in second.stderr and "compiling it again" in second.stderr and "Traceback" not in second.stderr


def test_a_huge_or_dense_mesh_is_bounded_not_a_hang():
    from harvestbench._limits import MAX_FIT_PIECES, MAX_MESH_TRIANGLES
    from harvestbench.collision import _spheres as S

    box = _box_mesh()
    big = hb.Mesh(box.vertices * 1000, box.triangles, "scaled x1000")  # a 100 m link
    corners = big.vertices[big.triangles]
    edge = S.piece_edge(corners)
    assert edge > S.SUBDIVISION_EDGE_M and len(S.subdivide(corners, edge)) <= MAX_FIT_PIECES
    assert S.piece_edge(box.vertices[box.triangles]) == S.SUBDIVISION_EDGE_M  # ordinary links are cut as before
    with pytest.raises(hb.InputError, match=r"triangles; a collision mesh has at most"):
        hb.Mesh(np.zeros((3, 3)) + np.eye(3), np.zeros((MAX_MESH_TRIANGLES + 1, 3), dtype=int) + [0, 1, 2], "dense")
