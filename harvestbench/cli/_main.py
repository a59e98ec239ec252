"""Entry points of the command line: the parser (every command group adds its commands, in this
order) and `main`."""

from __future__ import annotations

import argparse
import logging
import os
import signal
import sys

from .._errors import HarvestBenchError, Terminated
from . import _bench, _harvest, _moveit, _plan, _scenes, _speed
from ._args import HelpFormatter

#: the root help's description
DESCRIPTION = "The `harvestbench` command line."


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="harvestbench", description=DESCRIPTION, formatter_class=HelpFormatter)
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="log progress (-v: what the library does, -vv: debug messages)")
    subparsers = parser.add_subparsers(dest="command", required=True)

    class _Sub:  # every command's parser shows its defaults
        @staticmethod
        def add_parser(name: str, **kwargs) -> argparse.ArgumentParser:
            return subparsers.add_parser(name, formatter_class=HelpFormatter, **kwargs)

    sub = _Sub()
    _scenes.add_show(sub)
    _scenes.add_view(sub)
    _speed.add_check_speed(sub)
    _speed.add_speed(sub)
    _speed.add_mbm(sub)
    _speed.add_check_agreement(sub)
    _scenes.add_scenarios(sub)
    _plan.add_plan(sub)
    _bench.add_bench(sub)
    _bench.add_report(sub)
    _harvest.add_cycle(sub)
    _harvest.add_harvest_row(sub)
    _moveit.add_import_moveit(sub)
    _moveit.add_check_moveit(sub)
    _moveit.add_export_moveit(sub)
    _plan.add_planners(sub)
    _plan.add_paper(sub)
    return parser


def _public_logger_names(record: logging.LogRecord) -> bool:
    """Log records under the public module name (harvestbench.benchmark, not harvestbench.benchmark._report)."""
    if record.name.startswith("harvestbench."):
        record.name = ".".join(part for part in record.name.split(".") if not part.startswith("_"))
    return True


def _show_progress_notes():
    """The library's notes on long one-time work (`harvestbench._warm.progress`: a kernel compile, a
    sphere fit) on stderr at every verbosity, as plain lines, while the command runs; returns what puts
    the logger back as it was (a program that calls `main` keeps its own logging)."""
    from .._warm import progress

    handler = _StderrNow()
    handler.setFormatter(logging.Formatter("%(message)s"))
    level, propagate = progress.level, progress.propagate
    progress.addHandler(handler)
    progress.setLevel(logging.INFO)
    progress.propagate = False

    def restore() -> None:
        progress.removeHandler(handler)
        progress.setLevel(level)
        progress.propagate = propagate

    return restore


class _StderrNow(logging.StreamHandler):
    """A handler that writes to whatever `sys.stderr` is when a record comes (main may run many times
    in one process, each with its own stderr)."""

    @property
    def stream(self):
        return sys.stderr

    @stream.setter
    def stream(self, value) -> None:  # (StreamHandler sets it once; the property answers sys.stderr)
        pass


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    handler = logging.StreamHandler()
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    handler.addFilter(_public_logger_names)
    level = {0: logging.WARNING, 1: logging.INFO}.get(args.verbose, logging.DEBUG)
    logging.basicConfig(level=level, handlers=[handler])  # a no-op where logging is set up already
    if args.verbose < 2:
        for chatty in ("toppra", "matplotlib", "numba", "distributed"):
            logging.getLogger(chatty).setLevel(logging.WARNING)
    shown = _show_progress_notes()
    previous = _terminate_as_interrupt()
    try:
        return args.func(args)
    except HarvestBenchError as exc:
        print(f"harvestbench: error: {exc}", file=sys.stderr)
        return 2
    except Terminated:
        print("harvestbench: terminated", file=sys.stderr)
        return 143
    except KeyboardInterrupt:
        print("harvestbench: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # a failure no check named: still one line (the traceback with -vv)
        logging.getLogger("harvestbench").debug("unexpected failure", exc_info=True)
        print(f"harvestbench: error: {type(exc).__name__}: {str(exc)[:500]} (unexpected; run with -vv for the "
              "traceback)", file=sys.stderr)
        return 2
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
        shown()


def _terminate_as_interrupt():
    """Make SIGTERM raise `Terminated` in the main thread (returns the previous handler; None where
    signals cannot be set, off the main thread)."""
    def handler(signum, frame):
        raise Terminated()

    try:
        return signal.signal(signal.SIGTERM, handler)
    except ValueError:
        return None


def run() -> None:
    """Console-script entry point.

    OMPL's Python bindings keep a few objects alive by design (BIT*'s graph), and nanobind reports
    them as leaks at interpreter exit; after a command that used OMPL, stderr is closed for that last
    moment. The exit itself is a normal one, so every exit handler runs (trial servers stop, temporary
    folders go).
    """
    code = main()
    if "harvestbench.planners._ompl_adapter" in sys.modules:
        from ..planners._ompl_adapter import release_ompl_output

        release_ompl_output()
        logging.shutdown()
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(os.open(os.devnull, os.O_WRONLY), 2)
    sys.exit(code)
