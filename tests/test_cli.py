"""The command line: show draws a PNG, check-speed prints figures, bad input exits with a message."""

import numpy as np
import pytest

import harvestbench as hb
from harvestbench.cli import main
from harvestbench._render import shape_mesh


@pytest.mark.slow
def test_show_writes_a_png(tmp_path, capsys):
    out = tmp_path / "scene.png"
    assert main(["show", "harvest_retreat", "--config", "start,goal", "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000
    assert "start:" in capsys.readouterr().out


def test_check_speed_prints_throughput(capsys):
    assert main(["check-speed", "paper_2dof", "--samples", "200", "--seed", "3"]) == 0
    out = capsys.readouterr().out
    assert "states/s" in out and "invalid" in out and "200 seeded" in out


def test_scenarios_lists_every_shipped_file(capsys):
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    for name in ("paper_2dof", "paper_6dof", "harvest_approach", "harvest_retreat", "no_path"):
        assert name in out


def test_unknown_configuration_is_a_clear_error(tmp_path, capsys):
    assert main(["show", "paper_2dof", "--config", "pregrasp", "--out", str(tmp_path / "x.png")]) == 2
    assert "no configuration 'pregrasp'" in capsys.readouterr().err


def test_missing_scenario_is_a_clear_error(capsys):
    assert main(["check-speed", "no_such_scenario"]) == 2
    assert "no_such_scenario" in capsys.readouterr().err


def test_meshes_enclose_their_shapes():
    T = hb.pose([1.0, 2.0, 3.0])
    for shape, extent in [(hb.Box((0.2, 0.4, 0.6)), [0.1, 0.2, 0.3]), (hb.Cylinder(0.1, 1.0), [0.1, 0.1, 0.5]),
                          (hb.Sphere(0.2), [0.2, 0.2, 0.2]), (hb.Capsule(0.1, 0.4), [0.1, 0.1, 0.3])]:
        verts, faces = shape_mesh(shape, T)
        assert np.abs(verts - [1.0, 2.0, 3.0]).max(axis=0) == pytest.approx(extent, abs=1e-9)
        assert all(max(f) < len(verts) for f in faces)


def test_plan_defaults_to_the_compiled_rrt_connect(capsys):
    """A 6-DOF `plan` with grid A* as the default timed out after 10 s: the default is the compiled
    RRT-Connect."""
    assert main(["plan", "paper_6dof", "--time-limit", "300"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("rrt_connect_native on paper_6dof") and "status          : solved" in out


def test_the_whole_commands_time_starts_when_harvestbench_does_not_when_the_shell_line_did():
    """`bench`'s "the whole command" counts from harvestbench's import: a process that a shell line forked
    seconds earlier (`(sleep 3; harvestbench ...)` runs it in the subshell's process) does not charge
    those seconds to the command."""
    import subprocess
    import sys

    probe = ("from harvestbench.cli._args import command_age_s; "
             "stat = open('/proc/self/stat').read().rsplit(')', 1)[1].split(); import os; "
             "forked = float(open('/proc/uptime').read().split()[0]) - int(stat[19]) / os.sysconf('SC_CLK_TCK'); "
             "print(command_age_s(), forked)")
    out = subprocess.run(["bash", "-c", f"sleep 3; exec {sys.executable} -c \"{probe}\""], capture_output=True,
                         text=True, check=True).stdout.split()
    age, forked = float(out[0]), float(out[1])
    assert forked - age > 2.5  # the 3 s of sleep are in the fork's age, not in the command's
