"""The wheel's configuration ships every robot and scenario (a new robot folder needs its package entry)."""

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_robot_folder_is_a_package_with_its_files():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    folders = sorted(p.name for p in (ROOT / "robots").iterdir() if (p / "config.yaml").is_file())
    listed = sorted(p.rsplit(".", 1)[1] for p in config["packages"] if p.startswith("harvestbench.robots."))
    assert folders == listed
    for name in folders:
        patterns = config["package-data"][f"harvestbench.robots.{name}"]
        for f in (ROOT / "robots" / name).rglob("*"):
            if f.is_file() and "__pycache__" not in f.parts:
                assert any(f.match(p) for p in patterns), f"{f} would not be in the wheel"


def test_the_shipped_mbm_set_is_in_the_wheel():
    patterns = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"][
        "harvestbench.scenarios"]
    files = [f for f in (ROOT / "scenarios" / "mbm_panda").rglob("*") if f.is_file()]
    assert len(files) >= 1400
    for f in files:
        assert any(f.match(p) for p in patterns), f"{f} would not be in the wheel"


def test_the_licence_is_an_spdx_expression_with_its_file():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "BSD-3-Clause" and project["license-files"] == ["LICENSE"]
    assert "BSD 3-Clause License" in (ROOT / "LICENSE").read_text()


def test_every_python_subpackage_is_in_the_wheel():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    folders = sorted("harvestbench." + p.parent.name for p in (ROOT / "harvestbench").glob("*/__init__.py"))
    assert set(folders) <= set(config["packages"]), set(folders) - set(config["packages"])
