"""Benchmarks: run a spec, report a run folder."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from .._errors import HarvestBenchError
from .._paths import writable_folder
from .._limits import DEFAULT_MEMORY_MB, MAX_MEMORY_MB, MAX_RUNS, MAX_WORKERS, MIN_MEMORY_MB
from ..collision import BACKENDS, DEFAULT_BACKEND
from ._args import SECONDS, SECONDS_OR_ZERO, SEED, names, number, parse_options, plural, command_age_s


def add_bench(sub) -> None:
    p = sub.add_parser("bench", help="run scenarios x planners x seeds (no arguments: the default suite)")
    p.add_argument("spec", nargs="?", help="benchmark spec (YAML); flags below override it")
    p.add_argument("--scenario", action="append", help="scenario(s), comma-separated or repeated")
    p.add_argument("--planner", action="append", help="planner(s), comma-separated or repeated")
    p.add_argument("--import", dest="import_", action="append", default=[], metavar="MODULE_OR_FILE",
                   help="import a module or .py file that registers your own planners (repeatable)")
    p.add_argument("--option", action="append", default=[], metavar="KEY=VALUE",
                   help="planner option, applied to the planners that have it")
    p.add_argument("--runs", type=number(int, 1, MAX_RUNS, what="a positive integer"),
                   help="seeds per scenario x planner (default: the spec's; 3 without a spec)")
    p.add_argument("--seed", type=SEED, help="first seed (default: the spec's; 0 without a spec)")
    p.add_argument("--time-limit", type=SECONDS, help="planning time budget per trial [s] (default: the spec's; "
                   "5 without a spec)")
    p.add_argument("--simplify", type=SECONDS_OR_ZERO, metavar="SECONDS",
                   help="simplify solved paths for up to SECONDS [s] (default: the spec's; 0, none, without a spec)")
    p.add_argument("--smooth", choices=("yes", "both"), help="shortcut paths in the trajectory stage "
                   "(both: each planner with and without, under two labels; default: the spec's, no without one)")
    p.add_argument("--no-trajectory", action="store_true", help="skip time parametrisation")
    p.add_argument("--backend", choices=BACKENDS, help=f"collision checker backend (default: the spec's; "
                   f"{DEFAULT_BACKEND} without one)")
    p.add_argument("--workers", type=number(int, 1, MAX_WORKERS, what="a positive integer"),
                   help="trials run in parallel, each in its own process (default: the spec's; 1 without one)")
    p.add_argument("--memory-limit", type=number(int, MIN_MEMORY_MB, MAX_MEMORY_MB, what=f"megabytes, at least {MIN_MEMORY_MB}"),
                   metavar="MB", help=f"address-space limit of each trial process [MB] (default: the spec's; "
                   f"{DEFAULT_MEMORY_MB} without one)")
    p.add_argument("--executor", choices=("local", "dask"), default="local",
                   help="local child processes or Dask (a LocalCluster of --workers processes)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run the trials on the Dask cluster at this address")
    p.add_argument("--out", type=Path, help="run folder (default: reports/runs/NAME-DATE-TIME)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out, skipping finished trials")
    p.add_argument("--no-report", action="store_true", help="do not build the report at the end")
    p.set_defaults(func=cmd_bench)


def add_report(sub) -> None:
    p = sub.add_parser("report", help="tables, figures and the Planner Arena database of a run folder")
    p.add_argument("run_dir", type=Path, help="a folder written by `harvestbench bench`")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument("--no-arena", action="store_true", help="skip the Planner Arena export")
    p.set_defaults(func=cmd_report)


def cmd_bench(args: argparse.Namespace) -> int:
    import time

    from ..benchmark import build_report, default_spec, load_spec, run_benchmark
    from ..benchmark._run import default_out_dir

    if args.import_:
        from ..benchmark._spec import import_plugins

        import_plugins(args.import_)
    if args.resume and not args.out:  # before anything is loaded or made: no empty run folder
        raise HarvestBenchError("--resume continues a run: give its folder with --out RUN_DIR")
    spec = load_spec(args.spec) if args.spec else default_spec()
    flagged = not args.spec and (args.scenario or args.planner or args.option)
    spec = spec.with_overrides(
        name="bench" if flagged else None, scenarios=names(args.scenario, "--scenario"),
        planners=names(args.planner, "--planner"),
        options=parse_options(args.option), smooth=args.smooth,
        trajectory=False if args.no_trajectory else None, runs=args.runs, seed=args.seed,
        time_limit_s=args.time_limit, workers=args.workers, simplify_s=args.simplify, backend=args.backend,
        memory_limit_mb=args.memory_limit, source=args.spec or "<flags>")
    out = writable_folder(args.out or default_out_dir(spec), "--out")
    trials = spec.trials()
    workers = args.workers or spec.workers
    if workers > (os.cpu_count() or 1):
        print(f"warning: {plural(workers, 'worker')} on {plural(os.cpu_count() or 1, 'core')}: the trials compete for "
              "the cores, so their measured times grow with the load", file=sys.stderr)
    runs_on = (f"the workers of the Dask cluster at {args.scheduler}" if args.scheduler else
               f"{plural(workers, 'Dask worker' if args.executor == 'dask' else 'worker')}")
    print(f"benchmark '{spec.name}': {plural(len(spec.scenarios), 'scenario')} x {plural(len(spec.planners), 'planner')} "
          f"x {plural(spec.runs, 'run')} = {plural(len(trials), 'trial')}, {spec.time_limit_s:g} s limit, "
          f"{runs_on} -> {out}")
    started = time.perf_counter()
    run_benchmark(spec, out, workers=args.workers, resume=args.resume, progress=sys.stderr,
                  executor="dask" if args.scheduler else args.executor, scheduler=args.scheduler)
    wall = time.perf_counter() - started
    if not args.no_report:
        report = build_report(out)
        _print_report(report)
        print(f"report: {', '.join(str(f) for f in report.files if f.suffix in ('.md', '.png', '.db'))}")
    whole = f"; the whole command {command_age_s():.1f} s (start-up and report included)"
    print(f"{plural(len(trials), 'trial')}: {wall:.1f} s of trials on {runs_on}{whole}")
    return 0


def _print_report(report) -> None:
    """The report's tables, its warning (if any) first and in red on a terminal."""
    text = report.brief or report.markdown
    if report.warning:
        text = text.split("\n\n", 1)[1]
        print(f"\033[1;31m{report.warning}\033[0m" if sys.stdout.isatty() else report.warning)
        print()
    print(text)


def cmd_report(args: argparse.Namespace) -> int:
    from ..benchmark import build_report

    report = build_report(args.run_dir, figures=not args.no_figures, arena=not args.no_arena)
    _print_report(report)
    for f in report.files:
        print(f"wrote {f}")
    return 0
