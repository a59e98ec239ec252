"""Every command on tiny inputs: exit 0, the files it promises exist, and its figures are real pictures
(the expected size, not blank)."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import harvestbench as hb
from harvestbench.cli import main
from harvestbench._resources import scenarios_dir


def assert_figure(path: Path, min_width: int = 400, min_height: int = 250) -> None:
    """A PNG of at least the given size [px] whose pixels are not one colour."""
    from matplotlib.image import imread

    assert path.is_file(), path
    image = imread(path)
    assert image.shape[1] >= min_width and image.shape[0] >= min_height, (path, image.shape)
    rgb = image[..., :3]
    assert rgb.std() > 0.05, f"{path} looks blank"
    # more than a few percent of the pixels differ from the background (white)
    assert (np.abs(rgb - 1.0).sum(axis=-1) > 0.1).mean() > 0.02, f"{path} is almost empty"


@pytest.mark.slow
def test_show(tmp_path, capsys):
    assert main(["show", "harvest_approach", "--out", str(tmp_path / "s.png")]) == 0
    assert_figure(tmp_path / "s.png", 1200, 600)
    assert "start:" in capsys.readouterr().out


@pytest.mark.slow
def test_show_writes_under_reports_runs_by_default(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["show", "paper_2dof"]) == 0
    assert (tmp_path / "reports" / "runs" / "show" / "paper_2dof.png").is_file()
    assert not (tmp_path / "reports" / "paper_2dof.png").exists()


@pytest.mark.slow
def test_plan(tmp_path, capsys):
    assert main(["plan", "harvest_retreat", "--planner", "rrt_connect", "--out", str(tmp_path / "p.png")]) == 0
    assert_figure(tmp_path / "p.png", 1200, 600)
    lines = dict(line.split(" : ", 1) for line in capsys.readouterr().out.splitlines() if " : " in line)
    assert lines["status         "] == "solved" and lines["re-validated   "].startswith("passed")
    assert int(lines["path           "].split()[0]) >= 2  # waypoints


@pytest.mark.slow
def test_cycle(tmp_path, capsys):
    assert main(["cycle", "--time-limit", "5", "--plot-dir", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    rows = [line.split() for line in out.splitlines() if line.startswith("rrt_connect_native ")]  # the default
    assert len(rows) == 2 and "cut+rel." in out and "range [s]" in out
    for row in rows:  # the verdict is the range's: lowest <= median <= highest
        low, high = (float(x) for x in "".join(row[8:-3]).split("-"))
        assert low <= float(row[7]) <= high and row[-3] == ("within" if high <= 10 else "over" if low > 10 else
                                                            "undecided"), row
    figures = sorted(tmp_path.glob("trajectory_*.png"))
    assert len(figures) == 4
    for f in figures:
        assert_figure(f, 1200, 400)


@pytest.mark.slow
def test_harvest_row(tmp_path, capsys):
    assert main(["harvest-row", "--length", "1.6", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    fruits = pd.read_csv(tmp_path / "fruits.csv")
    assert len(fruits) == 2
    success = next(line for line in out.splitlines() if line.startswith("| harvest success |"))
    harvested = int((fruits["outcome"] == "harvested").sum())
    assert f"({harvested}/2)" in success and "motion + cut+release alone" in out
    assert_figure(tmp_path / "row.png", 600, 500)
    assert_figure(tmp_path / "pick_cycle.png", 1000, 700)


def test_harvest_row_on_the_cameras_view(tmp_path, capsys):
    """`harvest-row --camera`: the row planned on what the vehicle's camera saw, moved in the true row."""
    assert main(["harvest-row", "--seed", "5", "--length", "1.6", "--camera", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    fruits = pd.read_csv(tmp_path / "fruits_seen.csv")
    assert list(fruits["fruit"]) == ["fruit_2", "fruit_3"] and fruits["detected"].all()
    truly = int((fruits["true_outcome"] == "harvested").sum())
    assert f"in the true row: {truly} of 2 harvested" in out and "2 of 2 fruits detected" in out


@pytest.mark.slow
def test_paper_fig7(tmp_path, capsys):
    assert main(["paper", "fig7", "--out", str(tmp_path)]) == 0
    assert "forward" in capsys.readouterr().out
    for name in ("fig7_cspace_panels.png", "fig7e_snapshots.png"):
        assert_figure(tmp_path / name, 1000, 300)


@pytest.mark.slow
def test_paper_example2(capsys):
    assert main(["paper", "example2", "--time-limit", "0.2"]) == 0
    out = capsys.readouterr().out
    assert "paper's A* (compiled)" in out and "Manhattan" in out


@pytest.mark.slow
@pytest.mark.parametrize("argv, expect", [
    (["speed", "--runs", "1", "--astar-limit", "0.2"], "RRT-Connect"),
    (["check-agreement", "--samples", "50", "--mbm-problems", "0"], "| harvest_approach |"),
    (["check-speed", "paper_2dof", "--samples", "200", "--repeats", "1"], "agreement"),
])
def test_printing_commands(argv, expect, capsys):
    assert main(argv) == 0
    assert expect in capsys.readouterr().out


def test_scenarios_lists_every_shipped_scenario_with_valid_start_and_goal(capsys):
    assert main(["scenarios"]) == 0
    lines = capsys.readouterr().out.splitlines()
    shipped = sorted(p.stem for p in scenarios_dir().glob("*.yaml"))
    assert [line.split()[0] for line in lines] == shipped
    assert all("start valid" in line and "goal valid" in line for line in lines)


def test_planners_lists_every_registered_planner_with_its_options(capsys):
    assert main(["planners"]) == 0
    out = capsys.readouterr().out
    listed = [line.split(":")[0] for line in out.splitlines() if not line.startswith(" ")]
    assert listed == sorted(hb.available_planners())
    assert "    range = 1.0  (a number, positive, or null)" in out  # rrt_connect_native's, with what it takes


@pytest.mark.slow
def test_check_agreement_reports_the_mbm_scenes_sphere_model_against_their_meshes(capsys):
    assert main(["check-agreement", "--samples", "40", "--mbm-problems", "2"]) == 0
    out = capsys.readouterr().out
    mbm = out[out.index("MotionBenchMaker's scenes"):]
    for scene in ("bookshelf_small_panda", "box_panda", "cage_panda", "table_under_pick_panda"):
        for sampling in ("uniform", "near the goals"):
            row = next(line for line in mbm.splitlines() if line.startswith(f"| {scene} | {sampling} |"))
            agree, misses, false_positives = row.split("|")[3:6]
            assert int(agree.split("/")[0]) + int(misses) + int(false_positives) == int(agree.split("/")[1]) == 40


@pytest.mark.slow
def test_bench_and_report(tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["bench", "--scenario", "paper_2dof", "--planner", "rrt_connect,prm", "--runs", "2",
                 "--out", str(run)]) == 0
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line.startswith("| paper_2dof")]
    assert len(rows) == 2 and all("2/2 [" in r for r in rows)
    assert "1 scenario x 2 planners x 2 runs = 4 trials" in out  # counted in words, singular where one
    assert "4 trials: " in out and "the whole command" in out  # the trials' time and the whole command's
    for name in ("summary.md", "summary.csv", "pairwise.md", "trials.jsonl", "meta.json", "arena/benchmark.db"):
        assert (run / name).is_file(), name
    for name in ("planning_time.png", "success_rate.png", "time_to_solution.png"):
        assert_figure(run / name, 400, 300)
    (run / "summary.md").unlink()
    assert main(["report", str(run)]) == 0
    assert (run / "summary.md").read_text().startswith("# Benchmark bench")


@pytest.mark.slow
def test_more_workers_than_cores_is_a_warning(tmp_path, capsys, monkeypatch):
    import harvestbench.cli._bench as bench

    monkeypatch.setattr(bench.os, "cpu_count", lambda: 1)
    assert main(["bench", "--scenario", "paper_2dof", "--planner", "rrt_connect_native", "--runs", "2", "--workers",
                 "2", "--no-report", "--out", str(tmp_path / "run")]) == 0
    err = capsys.readouterr().err
    assert "warning: 2 workers on 1 core: the trials compete for the cores" in err
