"""`python -m harvestbench.cli`: the `harvestbench` command."""

from ._main import run

run()
