"""The README's Python blocks run as written, in order, in one namespace (as a reader pastes them)."""

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"


def python_blocks() -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", README.read_text(), flags=re.S | re.M)


def test_the_readme_has_python_blocks():
    assert len(python_blocks()) >= 4


@pytest.mark.slow
def test_every_python_block_of_the_readme_runs_in_order(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # whatever a block writes lands here
    namespace: dict = {"__name__": "readme"}
    for number, block in enumerate(python_blocks(), start=1):
        try:
            exec(compile(block, f"README.md python block {number}", "exec"), namespace)
        except Exception as exc:  # name the block, so the failure points at the README
            raise AssertionError(f"README.md python block {number} fails: {type(exc).__name__}: {exc}\n{block}") from exc


def test_the_readmes_own_robot_config_loads(tmp_path):
    """The README's `config.yaml` of one's own URDF and SRDF, with example-robot-data's UR5 files in
    place of `my_arm.urdf` and `my_arm.srdf`, loads as written (its fields, units and defaults)."""
    import harvestbench as hb

    block = README.read_text().split("Your own URDF and SRDF")[1].split("```yaml\n")[1].split("```")[0]
    share = "package://example-robot-data/robots/ur_description"
    (tmp_path / "config.yaml").write_text(block.replace("my_arm.urdf", f"{share}/urdf/ur5_robot.urdf")
                                          .replace("my_arm.srdf", f"{share}/srdf/ur5.srdf"))
    robot = hb.load_robot(tmp_path)
    assert robot.name == "my_arm" and robot.dof == 6 and list(robot.acceleration) == [5, 5, 5, 10, 10, 10]
    assert robot.home[1] == -1.57 and "acceleration" in robot.assumptions
