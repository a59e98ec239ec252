"""The benchmark: end to end on a tiny spec, a watchdog for hanging and crashing planners, resume,
and bad specs rejected before any trial runs."""

import io
import json
import os
import re
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

import harvestbench as hb
from _limits import subprocess_timeout_s
from harvestbench.benchmark import (BenchSpecError, RunStore, build_report, load_spec, run_benchmark,
                                    spec_from_mapping)
from harvestbench.benchmark._trial import TrialSpec, base_row, run_trial
from harvestbench.planners import BasePlanner, PlanStatus, SolveOutcome, register_planner, unregister_planner

TINY = {"name": "tiny", "scenarios": ["paper_2dof", "paper_6dof"], "planners": ["astar", "rrt_connect"],
        "runs": 2, "time_limit_s": 2.0}


@pytest.mark.slow
def test_tiny_spec_end_to_end(tmp_path):
    spec = spec_from_mapping(dict(TINY))
    trials = run_benchmark(spec, tmp_path / "run", workers=2)
    assert len(trials) == 8 and trials["trial_id"].is_unique
    for column in ("scenario", "planner_label", "options", "seed", "status", "planning_time_s", "states_checked",
                   "iterations", "path_length_raw", "revalidated", "trajectory_duration_s", "cycle_time_s"):
        assert column in trials
    assert set(trials["seed"]) == {0, 1}
    solved = trials[trials["scenario"] == "paper_2dof"]
    assert solved["success"].all() and (solved["trajectory_status"] == "ok").all()
    astar_6d = trials[(trials["scenario"] == "paper_6dof") & (trials["planner_label"] == "astar")]
    assert (astar_6d["status"] == "timeout").all()

    report = build_report(tmp_path / "run")
    assert len(report.summary) == 4
    spec_order = [("paper_2dof", "astar"), ("paper_2dof", "rrt_connect"), ("paper_6dof", "astar"),
                  ("paper_6dof", "rrt_connect")]
    assert list(zip(report.summary["scenario"], report.summary["planner_label"])) == spec_order
    lines = (tmp_path / "run" / "trials.jsonl").read_text().splitlines()  # trials finished in another order
    (tmp_path / "run" / "trials.jsonl").write_text("\n".join(reversed(lines)) + "\n")
    again = build_report(tmp_path / "run", figures=False, arena=False)
    assert list(zip(again.summary["scenario"], again.summary["planner_label"])) == spec_order  # the spec's order
    assert {"success_rate", "planning_time_median_s", "planning_time_p95_s", "censored"} <= set(report.summary)
    assert report.summary.set_index(["scenario", "planner_label"]).loc[("paper_6dof", "astar"), "censored"] == 2
    for name in ("summary.md", "summary.csv", "summary.tex", "planning_time.png", "success_rate.png",
                 "time_to_solution.png"):
        assert (tmp_path / "run" / name).stat().st_size > 0
    db = sqlite3.connect(tmp_path / "run" / "arena" / "benchmark.db")
    assert db.execute("select count(*) from runs").fetchone()[0] == 8
    assert db.execute("select count(*) from experiments").fetchone()[0] == 2
    assert {r[0] for r in db.execute("select name from plannerConfigs")} == {"geometric_astar", "geometric_rrt_connect"}
    columns = {r[1] for r in db.execute("pragma table_info(runs)")}
    assert {"time", "solved", "status", "solution_length", "states_checked"} <= columns
    meta = json.loads((tmp_path / "run" / "meta.json").read_text())
    assert {"spec", "versions", "git_commit", "host", "cpu", "started", "fingerprint"} <= set(meta)
    assert meta["versions"]["ompl"] != "not installed" and meta["versions"]["numba"] != "not installed"
    summary_md = (tmp_path / "run" / "summary.md").read_text()
    head = summary_md.split("\n\n")[:2]
    assert head[0] == f"# Benchmark {spec.name}" and meta["fingerprint"] in head[1] and "backend fast" in head[1]
    assert f"commit {str(meta['git_commit'])[:10]}" in head[1] and meta["host"] in head[1]
    pairs = (tmp_path / "run" / "pairwise.csv").read_text().splitlines()
    assert len(pairs) == 1 + 2 and "not distinguishable at 2/2 seeds" in summary_md  # one pair per scenario


@dataclass(frozen=True)
class _NoOptions:
    pass


class _Hang(BasePlanner):
    """Ignores its deadline: sleeps far beyond any time limit."""

    name = "test_hang"
    Options = _NoOptions

    def _solve(self, start, goal, deadline, seed):
        time.sleep(3600)
        return SolveOutcome(PlanStatus.TIMEOUT)


class _Crash(BasePlanner):
    """Takes its worker process down."""

    name = "test_crash"
    Options = _NoOptions

    def _solve(self, start, goal, deadline, seed):
        os._exit(3)


@pytest.fixture
def misbehaving_planners():
    register_planner("test_hang", _Hang, _Hang.Options)
    register_planner("test_crash", _Crash, _Crash.Options)
    yield
    unregister_planner("test_hang")
    unregister_planner("test_crash")


@pytest.mark.slow
def test_hanging_and_crashing_planners_are_recorded_and_the_sweep_goes_on(tmp_path, misbehaving_planners):
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["test_hang", "test_crash", "astar"],
                              "runs": 1, "time_limit_s": 0.5, "trajectory": False})
    started = time.perf_counter()
    trials = run_benchmark(spec, tmp_path / "run", workers=2, grace_s=3.0).set_index("planner_label")
    assert time.perf_counter() - started < 60
    assert trials.loc["test_hang", "status"] == "timeout" and "watchdog" in trials.loc["test_hang", "message"]
    assert trials.loc["test_crash", "status"] == "crash" and "exit code 3" in trials.loc["test_crash", "message"]
    assert trials.loc["astar", "status"] == "solved"


def _spec_file(tmp_path):
    path = tmp_path / "spec.yaml"
    path.write_text(textwrap.dedent("""\
        name: resumable
        scenarios: [paper_2dof]
        planners: [astar, rrt_connect, {planner: rrt_connect, label: rrtc_short, options: {range: 0.3}}]
        runs: 2
        time_limit_s: 2.0
        trajectory: false
        """))
    return path


@pytest.mark.slow
def test_an_interrupted_sweep_resumes_to_the_same_table(tmp_path):
    spec_path = _spec_file(tmp_path)
    cmd = [sys.executable, "-m", "harvestbench.cli", "bench", str(spec_path), "--workers", "1", "--no-report"]
    run_benchmark(load_spec(spec_path), tmp_path / "full", workers=2)  # the uninterrupted reference
    cut = tmp_path / "cut"
    proc = subprocess.Popen(cmd + ["--out", str(cut)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.time() + 120
    while time.time() < deadline and len(RunStore(cut).rows()) < 2:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    interrupted = RunStore(cut).rows()
    assert 2 <= len(interrupted) < 6
    resumed = subprocess.run(cmd + ["--out", str(cut), "--resume"], capture_output=True, text=True, timeout=subprocess_timeout_s())
    assert resumed.returncode == 0, resumed.stderr
    a = {r["trial_id"]: r for r in RunStore(tmp_path / "full").rows()}
    b_rows = RunStore(cut).rows()
    b = {r["trial_id"]: r for r in b_rows}
    assert len(b_rows) == len(b) == len(a) == 6  # nothing lost, nothing run twice
    for key in a:
        assert (a[key]["status"], a[key]["path"]) == (b[key]["status"], b[key]["path"])


@pytest.mark.slow
def test_a_new_run_never_overwrites_a_finished_one(tmp_path):
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["astar"], "runs": 1, "trajectory": False})
    run_benchmark(spec, tmp_path / "run")
    with pytest.raises(hb.HarvestBenchError, match="--resume"):
        run_benchmark(spec, tmp_path / "run")
    other = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["astar"], "runs": 2, "trajectory": False})
    with pytest.raises(hb.HarvestBenchError, match="another spec"):
        run_benchmark(other, tmp_path / "run", resume=True)
    assert len(RunStore(tmp_path / "run").rows()) == 1


@pytest.mark.parametrize("change, message", [
    ({"planners": ["astar", "rrt_magic"]}, "unknown planner 'rrt_magic'"),
    ({"planners": [{"planner": "rrt_connect", "options": {"rnage": 1.0}}]}, "rnage"),
    ({"scenarios": ["paper_2dof", "no_such_file.yaml"]}, "no_such_file.yaml"),
    ({"time_limt_s": 3}, "time_limt_s"),
    ({"planners": ["astar", {"planner": "astar"}]}, "label 'astar' is used twice"),
])
def test_bad_specs_fail_before_any_trial_runs(tmp_path, change, message):
    with pytest.raises(BenchSpecError, match=message):
        spec_from_mapping({**TINY, **change})
    path = tmp_path / "bad.yaml"
    path.write_text(json.dumps({**TINY, **change}))  # JSON is YAML
    from harvestbench.cli import main

    assert main(["bench", str(path), "--out", str(tmp_path / "never")]) == 2  # an error, not a traceback
    assert not (tmp_path / "never").exists()


@pytest.mark.slow
def test_spec_file_with_a_generated_row_family(tmp_path):
    path = tmp_path / "rows.yaml"
    path.write_text("planners: [rrt_connect]\nfamilies: [{type: greenhouse_row, seed: 5, length_m: 1.6}]\n"
                    "runs: 1\n")
    spec = load_spec(path)
    assert spec.scenarios and all(s.startswith("row:5:") for s in spec.scenarios)
    trials = run_benchmark(spec, tmp_path / "run", workers=2)
    assert len(trials) == len(spec.scenarios) and trials["success"].all()
    assert any(name.endswith("retreat") for name in trials["scenario"])


def test_seeds_take_effect_after_the_caller_used_ompl(tmp_path):
    s = hb.load_scenario("paper_2dof")
    for seed in (0, 1):  # a library user plans in this process first (OMPL's random source is now used)
        hb.make_planner("rrt_connect", s.context()).plan(s.start, s.goal, seed=seed)
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["rrt_connect"], "runs": 3,
                              "time_limit_s": 20.0, "trajectory": False})
    trials = run_benchmark(spec, tmp_path / "run", workers=2)
    assert trials["success"].all() and trials["seed_took_effect"].all()
    assert len({json.dumps(p) for p in trials["path"]}) == 3  # three seeds, three different paths
    assert build_report(tmp_path / "run", figures=False, arena=False).warning == ""


def _written_run(folder, outcome) -> None:
    """A run of paper_2dof x rrt_connect x 3 seeds in `folder` whose rows are written by hand:
    `outcome(k)` gives the columns of trial k."""
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["rrt_connect"], "runs": 3})
    store = RunStore(folder)
    store.start(spec, resume=False)
    for k, trial in enumerate(spec.trials()):
        store.append(base_row(trial) | outcome(k))


def test_the_report_flags_trials_whose_seed_did_not_take_effect(tmp_path):
    _written_run(tmp_path / "run", lambda k: dict(status="solved", success=True, planning_time_s=0.1,
                                                  seed_took_effect=k == 0, reproducible=True))
    report = build_report(tmp_path / "run", figures=False, arena=False)
    assert "in 2 of 3 trials the seed did not take effect" in report.warning
    assert report.markdown.startswith("**WARNING") and report.summary["seed_not_effective"].iloc[0] == 2


def test_the_failures_list_names_the_failed_runs_only(tmp_path):
    _written_run(tmp_path / "run", lambda k: dict(status="solved" if k == 0 else "timeout", success=k == 0,
                                                  planning_time_s=0.1 if k == 0 else 1.0))
    markdown = build_report(tmp_path / "run", figures=False, arena=False).markdown
    assert "- paper_2dof / rrt_connect: timeout 2\n" in markdown + "\n" and "solved 1" not in markdown


def test_a_misspelt_option_fails_before_any_trial(tmp_path, capsys):
    from harvestbench.cli import main

    out = tmp_path / "never"
    assert main(["bench", "--planner", "rrt_connect", "--option", "rnage=0.3", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "rnage" in err and "rrt_connect" in err and not out.exists()
    # an option that fits only some planners goes to those that have it
    spec = spec_from_mapping(dict(TINY)).with_overrides(options={"resolution_deg": 10.0})
    assert {p.planner: p.options for p in spec.planners} == {"astar": {"resolution_deg": 10.0}, "rrt_connect": {}}


@pytest.mark.parametrize("content, message", [
    ("robot: planar_2r\nstart: [0, 0]\ngoal: [1, 1]\nobstacels: []\n", "obstacels"),
    ("robot: planar_2r\nstart: [9, 0]\ngoal: [1, 1]\n", r"start\[0\].*outside its limits"),
])
def test_a_spec_naming_a_broken_scenario_fails_before_the_first_trial(tmp_path, content, message):
    (tmp_path / "broken.yaml").write_text(content)
    (tmp_path / "spec.yaml").write_text("scenarios: [paper_2dof, broken.yaml]\nplanners: [astar]\n")
    with pytest.raises(BenchSpecError, match=f"scenarios\\[1\\].*{message}"):
        load_spec(tmp_path / "spec.yaml")


def crash_on_seed_1(spec, resolver=None):
    """A trial function whose worker dies on seed 1 (module level: trial processes import it)."""
    if spec.seed == 1:
        os._exit(7)
    return run_trial(spec, resolver)


@pytest.mark.slow
def test_a_resume_runs_exactly_the_crashed_trial_again(tmp_path, capsys):
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["astar"], "runs": 3, "trajectory": False})
    first = run_benchmark(spec, tmp_path / "run", trial_fn=crash_on_seed_1)
    assert list(first["status"]) == ["solved", "crash", "solved"]
    store = RunStore(tmp_path / "run")
    assert store.crashed_ids() == {"paper_2dof|astar|1"}
    again = run_benchmark(spec, tmp_path / "run", resume=True, progress=sys.stdout)
    assert "1 of them crashed before" in capsys.readouterr().out
    assert list(again["status"]) == ["solved"] * 3 and list(again["seed"]) == [0, 1, 2]
    history = store.all_rows()
    assert len(history) == 4 and history[-1]["trial_id"] == "paper_2dof|astar|1"  # only it ran again
    assert not store.crashed_ids()


def test_a_row_holds_the_plan_calls_cpu_time_and_a_portfolios_winning_seed():
    rows = {name: run_trial(TrialSpec(scenario="harvest_approach", planner=name, seed=4, time_limit_s=5.0,
                                      trajectory=False))
            for name in ("rrt_connect_native", "rrt_connect_portfolio")}
    for row in rows.values():
        assert row["status"] == "solved" and row["plan_cpu_time_s"] > 0.0
    assert rows["rrt_connect_native"]["winner_seed"] is None
    from harvestbench.planners._native_rrt import thread_seed

    assert rows["rrt_connect_portfolio"]["winner_seed"] in {thread_seed(4, k) for k in range(2)}


@pytest.mark.slow
def test_a_run_loads_its_compiled_planners_kernels_before_its_trials_and_says_so(tmp_path):
    """The compiled kernels are compiled (or loaded) once in the caller before any trial process starts,
    saying so, so that no trial compiles them inside its watchdog; a run of OMPL planners only makes no
    planner in the caller (OMPL's seeding stays untouched there)."""
    import io

    out = io.StringIO()
    spec = spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["rrt_connect_native", "rrt_connect"],
                              "runs": 1, "trajectory": False})
    rows = run_benchmark(spec, tmp_path / "run", progress=out)
    assert list(rows["status"]) == ["solved", "solved"]
    assert "loading the compiled collision kernels and the planners' (rrt_connect_native)" in out.getvalue()
    out = io.StringIO()
    run_benchmark(spec_from_mapping({"scenarios": ["paper_2dof"], "planners": ["rrt_connect"], "runs": 1,
                                     "trajectory": False}), tmp_path / "ompl", progress=out)
    assert "loading the compiled collision kernels (the first run" in out.getvalue()


@pytest.mark.parametrize("text", ["row:3:1.6:fruit_2:retreat",
                                  "moveit:panda_mbm:0.0:box_panda-0007:/data/mbm/box_panda",
                                  "moveit:panda:0.005:cage-0001:relative/folder:with:colons"])
def test_a_family_reference_is_parsed_by_one_typed_reader_and_reads_back_as_its_text(text):
    from harvestbench.benchmark._families import MoveItReference, RowReference, parse_reference, reference_name

    reference = parse_reference(text)
    assert str(reference) == text and reference_name(text) == reference.name
    if isinstance(reference, RowReference):
        assert (reference.seed, reference.length_m, reference.leg, reference.name) == (3, 1.6, "retreat",
                                                                                       "row3-fruit_2-retreat")
    else:
        assert isinstance(reference, MoveItReference) and reference.number == reference.problem[-4:]
    assert parse_reference("scenarios/harvest_approach.yaml") is None


@pytest.mark.parametrize("text, message", [
    ("row:3:long:fruit_2:retreat", r"expected row:SEED:LENGTH_M:FRUIT:LEG"),
    ("row:3:1.6:fruit_2:lunch", r"leg 'lunch' is not one of"),
    ("moveit:panda:0.0:nonumber:/f", r"expected moveit:ROBOT:PADDING_M:FOLDER-NNNN:FOLDER"),
    ("moveit:panda:wide:cage-0001:/f", r"expected moveit:ROBOT:PADDING_M:FOLDER-NNNN:FOLDER"),
])
def test_a_malformed_family_reference_names_the_form_it_expected(text, message):
    from harvestbench.benchmark._families import parse_reference

    with pytest.raises(hb.HarvestBenchError, match=message):
        parse_reference(text)


def test_the_time_left_leaves_out_the_start_up_that_only_the_first_trial_paid(monkeypatch):
    """The first trial's time holds the trial processes' start (imports, kernels: seconds, minutes on a
    first run): the estimate comes from the trials after it, and there is none before a second ends."""
    from harvestbench.benchmark import _run

    clock = iter([0.0, 100.0, 101.0, 102.0])
    monkeypatch.setattr(_run.time, "perf_counter", lambda: next(clock))
    out = io.StringIO()
    bar = _run.Progress(5, out)
    rows = [{"success": True, "scenario": "s", "planner_label": "p", "status": "solved"}] * 3
    for row in rows:
        bar(row)
    assert bar.remaining_s(102.0) == pytest.approx(2.0)  # 1 s a trial since the first, 2 to go (not 68)
    lines = out.getvalue().splitlines()
    assert "estimating" in lines[0] and "~   2 s left" in lines[2]
    clock = iter([0.0, 100.0, 100.1, 101.0, 102.0])  # two workers: both first trials paid the start
    bar = _run.Progress(6, io.StringIO(), workers=2)
    for row in rows + rows[:1]:
        bar(row)
    assert bar.remaining_s(102.0) == pytest.approx(1.9 / 2 * 2)  # from the trials after the first two


def test_a_run_stores_its_scenario_files_resolved_and_notices_an_edited_one(tmp_path, monkeypatch):
    """A spec's relative scenario file is stored as an absolute path with its file's fingerprint: `view`
    finds it from any folder and says when the file changed since; resuming over an edited file is
    refused (its rows would mix two versions of the scenario)."""
    from harvestbench.viewer._content import trial_content

    shipped = Path(hb.__file__).resolve().parents[1] / "scenarios" / "paper_2dof.yaml"
    (tmp_path / "specs").mkdir()
    scenario = tmp_path / "specs" / "arm.yaml"
    scenario.write_text(shipped.read_text().replace("name: paper_2dof", "name: arm"))
    (tmp_path / "specs" / "spec.yaml").write_text("name: mine\nscenarios: [arm.yaml]\nplanners: [rrt_connect_native]\n"
                                                  "runs: 1\ntime_limit_s: 300\ntrajectory: false\n")
    monkeypatch.chdir(tmp_path / "specs")
    spec = load_spec("spec.yaml")
    written = {"status": "solved", "success": True, "planning_time_s": 0.1, "path": [[0.35, -0.17], [0.65, 1.25]]}
    store = RunStore(tmp_path / "run")
    store.start(spec, resume=False)
    store.append(base_row(spec.trials()[0]) | written)
    store.unlock()
    meta = json.loads((tmp_path / "run" / "meta.json").read_text())
    assert meta["spec"]["scenarios"] == [str(scenario)] and list(meta["scenario_files"]) == [str(scenario)]
    monkeypatch.chdir(tmp_path)  # another folder: the relative name would not be found here
    assert not any("changed since" in n for n in trial_content(tmp_path / "run").notes)
    scenario.write_text(scenario.read_text() + "\n# edited\n")
    assert "arm.yaml has changed since the run" in trial_content(tmp_path / "run").notes[0]
    with pytest.raises(hb.HarvestBenchError, match=r"scenario file\(s\) changed since the run started.*arm.yaml"):
        RunStore(tmp_path / "run").start(spec, resume=True)


def test_a_runs_fingerprints_cover_a_scenarios_cloud_file_and_moveit_members_files(tmp_path):
    """What a run's problems are read from is fingerprinted: a scenario's PLY cloud (edited: noticed) and
    each MoveIt member's scene and request files."""
    from harvestbench.benchmark._store import changed_scenarios, scenario_fingerprints
    from harvestbench.perception import write_ply

    write_ply(np.array([[0.5, 0.4, 0.0], [0.52, 0.4, 0.0]]), tmp_path / "cloud.ply")
    shipped = (Path(hb.__file__).resolve().parents[1] / "scenarios" / "paper_2dof.yaml").read_text()
    (tmp_path / "arm.yaml").write_text(shipped.replace("name: paper_2dof", "name: arm").replace(
        "obstacles:\n", "obstacles:\n  - {name: seen, kind: other, shape: point_cloud, file: cloud.ply}\n", 1))
    mbm = Path(__file__).parent / "data" / "mbm" / "table"
    (tmp_path / "spec.yaml").write_text(f"name: mine\nscenarios: [arm.yaml]\nplanners: [rrt_connect_native]\nruns: 1\n"
                                        f"families: [{{type: moveit, dir: {mbm}, robot: panda, count: 2}}]\n")
    spec = load_spec(tmp_path / "spec.yaml")
    assert any(o.name.startswith("seen/") for o in spec.resolver.resolve(spec.scenarios[0]).scene)
    recorded = scenario_fingerprints(spec)
    assert {Path(p).name for p in recorded} == {"arm.yaml", "cloud.ply", "scene0001.yaml", "request0001.yaml",
                                                "scene0002.yaml", "request0002.yaml"}
    assert changed_scenarios({"scenario_files": recorded}) == []
    write_ply(np.array([[0.5, 0.4, 0.0]]), tmp_path / "cloud.ply")
    assert [Path(p).name for p in changed_scenarios({"scenario_files": recorded})] == ["cloud.ply"]


def _many_scenario_run(folder, names: list[str]) -> None:
    """A run of scenario files `names` (copies of paper_2dof) x two planners x two seeds whose rows are
    written by hand."""
    shipped = (Path(hb.__file__).resolve().parents[1] / "scenarios" / "paper_2dof.yaml").read_text()
    (folder / "scenarios").mkdir(parents=True)
    for name in names:
        (folder / "scenarios" / f"{name}.yaml").write_text(shipped.replace("name: paper_2dof", f"name: {name}"))
    spec = spec_from_mapping({"scenarios": [str(folder / "scenarios" / f"{n}.yaml") for n in names],
                              "planners": ["rrt_connect", "prm"], "runs": 2})
    store = RunStore(folder / "run")
    store.start(spec, resume=False)
    for k, trial in enumerate(spec.trials()):
        solved = k % 7 != 0
        store.append(base_row(trial) | {"status": "solved" if solved else "timeout", "success": solved,
                                        "planning_time_s": 0.001 * (1 + k % 5) if solved else 1.0})
    store.unlock()


def _overlapping_texts(fig) -> list[tuple[str, str]]:
    """Pairs of visible text boxes of `fig` that overlap: the title, the panels' titles, axis labels and
    tick labels (each panel's own against the others' and the title)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    boxes = [("suptitle", fig._suptitle.get_window_extent(renderer))] if fig._suptitle else []
    for i, ax in enumerate(a for a in fig.axes if a.get_visible()):
        texts = [ax.title, ax.xaxis.label, ax.yaxis.label]
        for axis, limits in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):  # the drawn ticks' labels
            texts += [t.label1 for t in axis.get_major_ticks() if min(limits) <= t.get_loc() <= max(limits)]
        boxes += [(f"panel {i}: {t.get_text()}", t.get_window_extent(renderer)) for t in texts
                  if t.get_visible() and t.get_text()]
    return [(a, b) for k, (a, box_a) in enumerate(boxes) for b, box_b in boxes[k + 1:]
            if a.split(":")[0] != b.split(":")[0] and box_a.overlaps(box_b)]


@pytest.mark.parametrize("names, panels", [
    ([f"{scene}-{k:04d}" for scene in ("bookshelf_small_panda", "cage_panda", "table_under_pick_panda")
      for k in range(20)], 3),                                      # a MoveIt family of 3 folders: one panel each
    ([f"scene_{k:02d}" for k in range(60)], 16),                    # 60 scenarios of their own: the first 16
])
def test_a_sixty_scenario_runs_report_is_readable(tmp_path, monkeypatch, names, panels):
    """60 scenarios drew 60 overlapping panels in one 3600 x 396 px strip and printed a 240-row table:
    families are pooled into a panel each (and a table per family leads the report), panels sit in a
    grid of at most 4 columns and 16 panels, and no text box of a figure overlaps another panel's."""
    from harvestbench.benchmark import _report

    _many_scenario_run(tmp_path, names)
    drawn = {}
    original = _report.save_figure

    def keep(fig, out, *args, **kwargs):
        path = original(fig, out, *args, **kwargs)
        drawn[Path(out).name] = fig
        return path

    monkeypatch.setattr(_report, "save_figure", keep)
    report = build_report(tmp_path / "run", arena=False)
    for name in ("planning_time.png", "success_rate.png", "time_to_solution.png"):
        fig = drawn[name]
        visible = [a for a in fig.axes if a.get_visible()]
        width, height = fig.get_size_inches() * 90
        assert len(visible) == panels and width <= 4 * 4.5 * 90 and height <= 4 * 4.4 * 90 + 60, name
        assert not _overlapping_texts(fig), (name, _overlapping_texts(fig)[:3])
    if panels == 3:
        assert report.brief.startswith("Per family:")
        assert re.search(r"\| cage_panda +\| rrt_connect +\| 20 +\| 35/40 .*\| timeout 5 +\|", report.brief), report.brief
        assert "Per problem:" in report.markdown and "Per problem:" not in report.brief
        assert report.brief.count("\n|") == 2 + 3 * 2  # header, rule, 3 families x 2 planners
    else:
        assert "(the first 16 of 60 panels)" in drawn["success_rate.png"]._suptitle.get_text()
        assert report.brief == report.markdown
