"""The `harvestbench` command line: one module per command group (`_scenes`, `_speed`, `_plan`,
`_bench`, `_harvest`, `_moveit`), each a thin shell over library calls; `_args` holds the shared
argument types, `_main` the parser and `main`."""

from ._main import build_parser, main, run

__all__ = ["build_parser", "main", "run"]
