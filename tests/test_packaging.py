"""The wheel's configuration ships every robot and scenario (a new robot folder needs its package entry)."""

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _unshipped(root: str) -> list[Path]:
    """The files under ROOT/root that no package-data pattern ships (a file belongs to the package of
    its folder, harvestbench.<root>.<sub.folders>)."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    missing = []
    for f in (ROOT / root).rglob("*"):
        if not f.is_file() or "__pycache__" in f.parts:
            continue
        name = ".".join(["harvestbench", root, *f.parent.relative_to(ROOT / root).parts])
        if name not in config["packages"] or not any(f.match(p) for p in config["package-data"].get(name, [])):
            missing.append(f)
    return missing


def test_every_robot_folder_is_a_package_with_its_files():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    folders = sorted(p.name for p in (ROOT / "robots").iterdir() if (p / "config.yaml").is_file())
    listed = sorted({p.split(".")[2] for p in config["packages"] if p.startswith("harvestbench.robots.")})
    assert folders == listed
    assert _unshipped("robots") == []


def test_every_scenario_file_is_in_the_wheel():
    assert len(list((ROOT / "scenarios" / "mbm_panda").rglob("*.yaml"))) == 1401  # 700 problems and the spec
    assert _unshipped("scenarios") == []


def test_the_licence_is_an_spdx_expression_with_its_file():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "BSD-3-Clause" and project["license-files"] == ["LICENSE"]
    assert "BSD 3-Clause License" in (ROOT / "LICENSE").read_text()


def test_every_python_subpackage_is_in_the_wheel():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    folders = sorted("harvestbench." + p.parent.name for p in (ROOT / "harvestbench").glob("*/__init__.py"))
    assert set(folders) <= set(config["packages"]), set(folders) - set(config["packages"])
