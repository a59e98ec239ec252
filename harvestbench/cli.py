"""The `harvestbench` command line."""

from __future__ import annotations

import argparse
import dataclasses
import logging
import os
import platform
import signal
import sys
from pathlib import Path

import numpy as np

from ._errors import HarvestBenchError, Terminated
from ._paths import FIGURE_SUFFIXES, writable_file, writable_folder
from ._limits import (DEFAULT_MEMORY_MB, MAX_MEMORY_MB, MAX_PADDING_M, MAX_ROW_LENGTH_M, MAX_RUNS, MAX_SEED,
                      MAX_TIME_LIMIT_S, MAX_WORKERS, MIN_MEMORY_MB, MIN_SPEED_SCALE)
from ._resources import scenarios_dir
from .collision import BACKENDS, DEFAULT_BACKEND

log = logging.getLogger("harvestbench.cli")


def _parse_configs(scenario, spec: str) -> tuple[list[np.ndarray], list[str]]:
    configs, labels = [], []
    for item in spec.split(","):
        item = item.strip()
        if not item:
            continue
        try:
            configs.append(scenario.configuration(item))
        except KeyError as exc:
            raise HarvestBenchError(str(exc.args[0])) from None
        labels.append(item)
    return configs, labels


def cmd_show(args: argparse.Namespace) -> int:
    from ._render import draw_scene
    from ._scenario import load_scenario

    scenario = load_scenario(args.scenario)
    configs, labels = _parse_configs(scenario, args.config)
    checker = scenario.checker()
    for q, label in zip(configs, labels):
        print(f"{label}: {np.round(q, 4).tolist()}  -> {checker.explain(q)}")
    out = writable_file(args.out or OUTPUT_DIR / "show" / f"{scenario.name}.png", "--out", FIGURE_SUFFIXES)
    attached = scenario.attached if not args.no_attached else None
    draw_scene(scenario.robot, scenario.scene, configs, out, attached=attached,
               title=f"{scenario.name}: {scenario.description}", labels=labels)
    print(f"wrote {out}")
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from .viewer import content_of, export_gif, export_html

    for flag, value, suffix in (("--export", args.export, (".html",)), ("--gif", args.gif, (".gif",))):
        if value is not None:
            writable_file(value, flag, suffix)
    content = content_of(args.target, trial=args.trial, planner=None if args.no_plan else args.planner,
                         seed=args.seed, time_limit_s=args.time_limit)
    for note in content.notes:
        print(note.replace("**", ""))
    if args.export or args.gif:
        if args.export:
            print(f"wrote {export_html(content, args.export, visual=args.visual)}")
        if args.gif:
            print(f"wrote {export_gif(content, args.gif)}")
        return 0
    return _serve(content, args)


def _serve(content, args: argparse.Namespace) -> int:
    """Serve `content` in the browser until Ctrl-C."""
    from .viewer import Viewer

    viewer = Viewer(content, host=args.host, port=args.port, visual=getattr(args, "visual", False))
    if viewer.port != args.port:
        print(f"viewer: port {args.port} is taken; serving on {viewer.port} instead", flush=True)
    print(f"viewer: open {viewer.url} in a browser (over SSH: ssh -L {viewer.port}:localhost:{viewer.port} HOST); "
          "Ctrl-C stops it", flush=True)
    viewer.wait()
    return 0


def cmd_check_speed(args: argparse.Namespace) -> int:
    from .collision._throughput import compare_backends, measure_throughput
    from ._scenario import load_scenario

    scenario = load_scenario(args.scenario)
    print(f"scenario {scenario.name}: robot {scenario.robot.name} ({scenario.robot.dof} DOF, "
          f"{len(scenario.robot.geometries)} collision shapes), {len(scenario.scene)} obstacles")
    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}; "
          f"{args.samples} seeded random configurations (seed {args.seed}), medians of {args.repeats} repeats")
    stats = {}
    for backend in args.backend.split(","):
        stats[backend] = measure_throughput(scenario.checker(backend=backend), samples=args.samples,
                                            seed=args.seed, repeats=args.repeats)
        st = stats[backend]
        print(f"  {backend:5s} single : {st['states_per_s_single']:10.0f} states/s ({st['us_per_state_single']:.1f} us)"
              f"   batched : {st['states_per_s_batch']:10.0f} states/s   invalid {100 * st['collision_fraction']:.1f} %")
    if {"fcl", "fast"} <= set(stats):
        ratio = stats["fast"]["states_per_s_batch"] / stats["fcl"]["states_per_s_single"]
        print(f"  fast batched / fcl single throughput: {ratio:.1f}x")
        agreement = compare_backends(scenario.checker(), samples=args.samples, seed=args.seed)
        print(f"  agreement: {agreement['agree']}/{agreement['samples']}, misses {agreement['misses']}, "
              f"false positives {agreement['false_positives']} ({100 * agreement['false_positive_rate']:.3f} % "
              f"of the valid ones)")
    return 0


def cmd_speed(args: argparse.Namespace) -> int:
    from .benchmark._speed import block_speeds, format_blocks, format_speed, speed_report

    print(f"CPU time per state, the block kernel and the one-at-a-time kernel, {args.block_samples:,} seeded uniform "
          f"states a scene, on {platform.processor() or platform.machine()} ({os.cpu_count()} cores, load "
          f"{os.getloadavg()[0]:.1f})", flush=True)
    print(format_blocks(block_speeds(args.block_samples)), flush=True)
    if args.blocks:
        return 0
    print(f"\nboth checker backends, {args.runs} seeded runs each")
    print(format_speed(speed_report(runs=args.runs, astar_limit_s=args.astar_limit)))
    return 0


def _progress_printer(what: str):
    """progress(done, total): one line on stderr, rewritten in place on a terminal, every tenth elsewhere."""
    def progress(done: int, total: int) -> None:
        if sys.stderr.isatty():
            print(f"\r\033[K  {done}/{total} {what}", end="\n" if done == total else "", file=sys.stderr, flush=True)
        elif done == total or done % max(1, total // 10) == 0:
            print(f"  {done}/{total} {what}", file=sys.stderr, flush=True)
    return progress


def cmd_mbm(args: argparse.Namespace) -> int:
    from .benchmark._mbm import summarise, warm_planning

    planners = [p.strip() for p in args.planners.split(",") if p.strip()]
    print(f"MotionBenchMaker's Panda problems ({args.per_scene or 100} a scene, 7 scenes), robot panda_mbm, "
          f"{', '.join(planners)}, {args.time_limit:g} s, one warm process, on {platform.processor() or platform.machine()} "
          f"({os.cpu_count()} cores, load {os.getloadavg()[0]:.1f} at the start)", flush=True)
    progress = _progress_printer("problems")
    rows = warm_planning(planners, args.per_scene, args.time_limit, args.seed, progress)
    print(f"load {os.getloadavg()[0]:.1f} at the end")
    print("| planner | solved | median planning [ms] | p95 [ms] | median CPU, plan + re-validation [ms] | failures |")
    print("|---|---|---|---|---|---|")
    for r in summarise(rows):
        failures = ", ".join(f"{k} {v}" for k, v in sorted(r["failures"].items())) or "-"
        print(f"| {r['planner']} | {r['solved']}/{r['problems']} | {1000 * r['median_s']:.2f} | {1000 * r['p95_s']:.1f} "
              f"| {1000 * r['median_cpu_s']:.2f} | {failures} |")
    if args.out:
        import pandas as pd

        args.out.parent.mkdir(parents=True, exist_ok=True)
        pd.DataFrame(rows).to_csv(args.out, index=False)
        print(f"rows: {args.out}")
    return 0


def cmd_check_agreement(args: argparse.Namespace) -> int:
    from .collision._throughput import compare_backends
    from ._scenario import load_scenario

    print(f"fast backend against python-fcl, {args.samples} seeded configurations per scenario and sampling "
          f"(seed {args.seed}): uniform in the joint limits, and normal (0.05 rad / m) around the goal")
    print("| scenario | sampling | agree | misses | false positives | false-positive rate | invalid |")
    print("|---|---|---|---|---|---|---|")
    worst = 0
    for path in sorted(scenarios_dir().glob("*.yaml")):
        s = load_scenario(path)
        for label, around in (("uniform", None), ("near the goal", s.goal)):
            a = compare_backends(s.checker(backend="fast"), samples=args.samples, seed=args.seed, around=around)
            worst = max(worst, a["misses"])
            print(_agreement_row(s.name, label, a))
    if args.mbm_problems:
        from .benchmark._mbm import mbm_agreement

        print(f"\nMotionBenchMaker's scenes, robot panda_mbm: its sphere model (fast) against its meshes (python-fcl), "
              f"no padding; uniform on each scene's first problem, and near the goals of its first {args.mbm_problems} "
              "problem(s). Misses here are the sphere model's approximation (VAMP's model of this robot), not a "
              "fault of the kernels: reported, not counted in the exit status")
        print("| scene | sampling | agree | misses | false positives | false-positive rate | invalid |")
        print("|---|---|---|---|---|---|---|")
        for r in mbm_agreement(args.samples, args.seed, args.mbm_problems):
            for label, a in (("uniform", r.uniform), ("near the goals", r.near_goals)):
                print(_agreement_row(r.scene, label, a))
    return 1 if worst else 0


def _agreement_row(name: str, sampling: str, a: dict) -> str:
    """One Markdown row of `compare_backends`' answer `a`."""
    return (f"| {name} | {sampling} | {a['agree']}/{a['samples']} | {a['misses']} | {a['false_positives']} | "
            f"{100 * a['false_positive_rate']:.3f} % | {100 * a['invalid_fraction']:.1f} % |")


def cmd_scenarios(args: argparse.Namespace) -> int:
    from ._scenario import load_scenario

    for path in sorted(scenarios_dir().glob("*.yaml")):
        s = load_scenario(path)
        c = s.checker()
        print(f"{s.name:18s} {s.robot.name:12s} {s.robot.dof} DOF  {len(s.scene):3d} obstacles  "
              f"start {'valid' if c.is_valid(s.start) else 'INVALID'}  goal {'valid' if c.is_valid(s.goal) else 'INVALID'}"
              f"{'  carrying ' + s.attached.name if s.attached else ''}  - {s.description}")
    return 0


def _parse_options(pairs: list[str]) -> dict:
    import yaml

    from ._fields import parse_value

    options = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key.strip() or len(pair) > 1000:
            raise HarvestBenchError(f"--option expects KEY=VALUE (at most 1000 characters), got {pair[:80]!r}")
        try:
            options[key.strip()] = parse_value(value)  # numbers, true/false, lists as YAML writes them
        except yaml.YAMLError:
            options[key.strip()] = value  # a text; the planner's options say whether it fits
    return options


def _print_result(result) -> None:
    print(f"status          : {result.status.value}")
    print(f"message         : {result.message}")
    print(f"planning time   : {result.planning_time_s:.3f} s")
    print(f"states checked  : {result.states_checked}")
    print(f"iterations      : {result.iterations}")
    if len(result.path):
        print(f"path            : {len(result.path)} waypoints, length {result.path_length:.3f} (joint space)")
        print(f"re-validated    : {'passed' if result.revalidated else 'FAILED'} at a finer resolution")


def cmd_plan(args: argparse.Namespace) -> int:
    from .planners import make_planner
    from ._scenario import load_scenario

    scenario = load_scenario(args.scenario)
    if args.out:
        writable_file(args.out, "--out", FIGURE_SUFFIXES)
    context = scenario.context()
    planner = make_planner(args.planner, context, **_parse_options(args.option))
    print(f"{args.planner} on {scenario.name} ({scenario.robot.dof} DOF), time limit {args.time_limit} s, "
          f"seed {args.seed}")
    from .pipeline import Problem, Simplify, solve

    solution = solve(Problem(context, scenario.start, scenario.goal, args.time_limit, args.seed), planner,
                     [Simplify(args.simplify)] if args.simplify else [])
    result, simplified = solution.plan, solution.simplification
    _print_result(result)
    if simplified is not None:
        print(f"simplified      : length {simplified.raw_length:.3f} -> {simplified.length:.3f}, "
              f"{len(result.path)} -> {len(simplified.path)} waypoints, {simplified.time_s:.3f} s, "
              f"{simplified.states_checked} states, re-validation {'passed' if simplified.revalidated else 'FAILED'}")
    if args.out and len(result.path):
        from ._render import draw_scene

        picks = np.linspace(0, len(result.path) - 1, min(6, len(result.path))).round().astype(int)
        draw_scene(scenario.robot, scenario.scene, [result.path[i] for i in picks], args.out,
                   attached=scenario.attached, title=f"{args.planner} on {scenario.name}",
                   labels=[("start" if i == 0 else "goal" if i == len(result.path) - 1 else f"waypoint {i}")
                           for i in picks])
        print(f"wrote {args.out}")
    return 0


def cmd_planners(args: argparse.Namespace) -> int:
    from .planners import available_planners

    for name, info in available_planners().items():
        print(f"{name}: {info['description']}")
        for key, default in info["options"].items():
            print(f"    {key} = {default!r}")
    return 0


def cmd_paper(args: argparse.Namespace) -> int:
    from . import _paper_examples as paper_examples

    if args.example == "fig7":
        fig = paper_examples.figure7(writable_folder(args.out, "--out"), resolution_deg=args.resolution_deg)
        print("Fig. 7 (paper_2dof, grid A* at {:g} deg)".format(args.resolution_deg))
        print(f"{'search':10s} {'iterations':>10s} {'paper':>7s} {'states checked':>15s} {'path length [rad]':>18s}")
        for name, result in (("forward", fig.forward), ("backward", fig.backward)):
            print(f"{name:10s} {result.iterations:10d} {paper_examples.PAPER_ITERATIONS[name]:7d} "
                  f"{result.states_checked:15d} {result.path_length:18.3f}")
        ratio = fig.backward.iterations / fig.forward.iterations
        print(f"backward / forward iterations: {ratio:.2f} here, "
              f"{paper_examples.PAPER_ITERATIONS['backward'] / paper_examples.PAPER_ITERATIONS['forward']:.2f} in the paper")
        for f in fig.files:
            print(f"wrote {f}")
    else:
        print(f"grid A* on paper_6dof, {args.resolution_deg:g} deg grid, {args.direction} search, "
              f"time limit {args.time_limit:g} s each")
        rows = paper_examples.example2_variants(args.time_limit, args.resolution_deg, args.direction)
        print(f"| {'A*':44s} | status   | iterations | nodes/s   | states checked | time [s] | path cost [rad] |")
        print(f"|{'-' * 46}|----------|------------|-----------|----------------|----------|-----------------|")
        for label, r in rows:
            cost = r.details.get("cost")
            print(f"| {label:44s} | {r.status.value:8s} | {r.iterations:10,d} | {r.iterations / r.planning_time_s:9,.0f} | "
                  f"{r.states_checked:14,d} | {r.planning_time_s:8.3f} | {'-' if cost is None else f'{cost:.3f}':>15s} |")
        print("(path cost in the scaled grid space, one step = one grid step; Manhattan A* is optimal on the grid, "
              "weighted A* within w times the optimum)")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    import time

    from .benchmark import build_report, default_spec, load_spec, run_benchmark
    from .benchmark._run import default_out_dir

    if args.import_:
        from .benchmark._spec import import_plugins

        import_plugins(args.import_)
    spec = load_spec(args.spec) if args.spec else default_spec()
    flagged = not args.spec and (args.scenario or args.planner or args.option)
    spec = spec.with_overrides(
        name="bench" if flagged else None, scenarios=_names(args.scenario, "--scenario"),
        planners=_names(args.planner, "--planner"),
        options=_parse_options(args.option), smooth=args.smooth,
        trajectory=False if args.no_trajectory else None, runs=args.runs, seed=args.seed,
        time_limit_s=args.time_limit, workers=args.workers, simplify_s=args.simplify, backend=args.backend,
        memory_limit_mb=args.memory_limit, source=args.spec or "<flags>")
    out = writable_folder(args.out or default_out_dir(spec), "--out")
    trials = spec.trials()
    print(f"benchmark '{spec.name}': {len(spec.scenarios)} scenarios x {len(spec.planners)} planners x "
          f"{spec.runs} runs = {len(trials)} trials, {spec.time_limit_s:g} s limit, "
          f"{args.workers or spec.workers} worker(s) -> {out}")
    started = time.perf_counter()
    run_benchmark(spec, out, workers=args.workers, resume=args.resume, progress=sys.stderr,
                  executor="dask" if args.scheduler else args.executor, scheduler=args.scheduler)
    wall = time.perf_counter() - started
    if not args.no_report:
        report = build_report(out)
        _print_report(report)
        print(f"report: {', '.join(str(f) for f in report.files if f.suffix in ('.md', '.png', '.db'))}")
    print(f"{len(trials)} trials, {wall:.1f} s wall time with {args.workers or spec.workers} worker(s)")
    return 0


def _print_report(report) -> None:
    """The report's tables, its warning (if any) first and in red on a terminal."""
    text = report.markdown
    if report.warning:
        text = text.split("\n\n", 1)[1]
        print(f"\033[1;31m{report.warning}\033[0m" if sys.stdout.isatty() else report.warning)
        print()
    print(text)


def _names(items: list[str] | None, flag: str) -> list[str]:
    """The comma-separated names of a repeatable flag; a flag given with no name in it is an error."""
    if not items:
        return []
    names = [n.strip() for item in items for n in item.split(",") if n.strip()]
    if not names:
        raise HarvestBenchError(f"{flag}: expected one or more names separated by commas, got {','.join(items)!r}")
    return names


def cmd_report(args: argparse.Namespace) -> int:
    from .benchmark import build_report

    report = build_report(args.run_dir, figures=not args.no_figures, arena=not args.no_arena)
    _print_report(report)
    for f in report.files:
        print(f"wrote {f}")
    return 0


def cmd_cycle(args: argparse.Namespace) -> int:
    from ._context import same_robot
    from .harvest import plan_leg
    from ._scenario import load_scenario
    from .pipeline import Problem

    approach, retreat = load_scenario(args.approach), load_scenario(args.retreat)
    if not same_robot(approach.robot, retreat.robot):
        raise HarvestBenchError(f"--approach {approach.name} and --retreat {retreat.name} move different robots "
                                f"({approach.robot.name}, {retreat.robot.name}); a cycle needs one robot")
    if args.plot_dir:
        writable_folder(args.plot_dir, "--plot-dir")
    planners = _names(args.planner, "--planner") or ["rrt_connect"]
    from .planners._base import expect_shared_seed

    expect_shared_seed()  # the legs share one process: the first uses the seed, later ones continue its stream
    retreat_scale = args.retreat_scale if args.retreat_scale is not None else retreat.speed_scale
    from .harvest import CYCLE_BUDGET_S as budget

    from .harvest import CycleSettings

    fixed = CycleSettings().fixed_time_s
    print(f"approach {approach.name} + retreat {retreat.name} (retreat at {retreat_scale:g} of the limits), "
          f"seed {args.seed}, planning limit {args.time_limit} s")
    print(f"cycle = motion (both trajectories; the same on any computer) + cut and release ({fixed:g} s, assumed)\n"
          f"        + computation (planning and trajectory computation as measured here; the robot waits for it)")
    header = (f"{'planner':12s} {'smoothed':8s} {'approach [s]':>12s} {'retreat [s]':>11s} {'cut+rel. [s]':>12s} "
              f"{'planning [s]':>12s} {'trajectory [s]':>14s} {'cycle [s]':>9s} {'vs ' + format(budget, 'g') + ' s':>7s} "
              f"{'compute':>7s}")
    print("(approach, retreat: motion; planning, trajectory: computation; compute: its share of the cycle)")
    print(header)
    for planner in planners:
        for smooth in (False, True):
            legs = [plan_leg("approach", Problem(approach.context(), approach.start, approach.goal, args.time_limit,
                                                 args.seed), planner, smooth=smooth),
                    plan_leg("retreat", Problem(retreat.context().replace(speed_scale=retreat_scale), retreat.start,
                                                retreat.goal, args.time_limit, args.seed), planner, smooth=smooth)]
            if not all(leg.success for leg in legs):
                failed = "; ".join(leg.message for leg in legs if not leg.success)
                print(f"{planner:12s} {'yes' if smooth else 'no':8s} failed: {failed}")
                continue
            motion = sum(leg.duration_s for leg in legs)
            computation = sum(leg.time_s - leg.duration_s for leg in legs)
            planning = sum(leg.planning_time_s for leg in legs)
            total = motion + fixed + computation
            print(f"{planner:12s} {'yes' if smooth else 'no':8s} {legs[0].duration_s:12.3f} {legs[1].duration_s:11.3f} "
                  f"{fixed:12.2f} {planning:12.3f} {computation - planning:14.3f} {total:9.2f} "
                  f"{'within' if total <= budget else 'OVER':>7s} {100 * computation / total:5.0f} %")
            if args.plot_dir:
                from .trajectory import plot_trajectory

                for leg in legs:
                    out = Path(args.plot_dir) / f"trajectory_{planner}_{leg.name}_{'smooth' if smooth else 'raw'}.png"
                    plot_trajectory(approach.robot, leg.trajectory, out)
    return 0


def cmd_import_moveit(args: argparse.Namespace) -> int:
    from ._moveit import describe_problems, import_moveit, save_scenario
    from ._robot import load_robot

    out = writable_file(args.out, "-o/--out", (".yaml", ".yml"))
    problem = import_moveit(args.scene, args.request, load_robot(args.robot), name=out.stem, padding_m=args.padding)
    print(describe_problems([problem]))
    if problem.scenario is None:
        print(f"harvestbench: error: {problem.refused}", file=sys.stderr)
        return 2
    save_scenario(problem.scenario, out, args.robot)
    print(f"wrote {out}")
    return 0


def cmd_export_moveit(args: argparse.Namespace) -> int:
    from ._moveit import write_moveit
    from ._scenario import load_scenario

    scenario = load_scenario(args.scenario)
    if args.no_attached and scenario.attached is not None:
        print(f"not exported: the carried object '{scenario.attached.name}'")
        scenario = dataclasses.replace(scenario, attached=None)
    for path in write_moveit(scenario, writable_folder(args.out, "-o/--out"), args.number):
        print(f"wrote {path}")
    return 0


def cmd_check_moveit(args: argparse.Namespace) -> int:
    from .benchmark._moveit_check import check_moveit_folder, format_moveit_checks
    from ._robot import load_robot

    robot = load_robot(args.robot)
    print(f"robot {robot.name}: starts and goals on python-fcl (the reference) and the fast backend; "
          f"{args.samples} seeded samples (seed {args.seed}) normal around each goal")
    rows = [check_moveit_folder(folder, robot, args.samples, args.seed, args.padding) for folder in args.folders]
    print(format_moveit_checks(rows))
    return 1 if any(r["misses"] or r["valid_reference"] < r["postures"] for r in rows) else 0


def cmd_harvest_row(args: argparse.Namespace) -> int:
    from .harvest import (CYCLE_BUDGET_S, PAPER_FIELD_CYCLE_S, PAPER_FIELD_SUCCESS, ROW_ROBOT, CycleSettings,
                          generate_row, simulate_row)
    from .harvest._figures import draw_breakdown, draw_pick_cycle, draw_row
    from .planners import planner_entry
    from .planners._base import expect_shared_seed
    from .planners._options import build_options
    from ._robot import load_robot

    options = _parse_options(args.option)
    build_options(planner_entry(args.planner).options, args.planner, options)
    if args.out:
        writable_folder(args.out, "--out")
    settings = CycleSettings(planner=args.planner, options=options, time_limit_s=args.time_limit, seed=args.seed,
                             smooth=args.smooth, chain_fruits=args.chain, pipeline=args.pipeline,
                             ik_choice=args.ik_choice, carry_scale=args.carry_scale)
    if args.all_options:
        from .harvest import all_options

        settings = all_options(settings)
    expect_shared_seed()
    if args.speed_sweep and args.seeds is None:
        raise HarvestBenchError("--speed-sweep: give the rows with --seeds (e.g. --seeds 0-9)")
    if args.seeds is not None or args.waterfall:
        if args.view:
            raise HarvestBenchError("--view shows one row: leave out --seeds and --waterfall (or view a row with --seed)")
        return _harvest_rows(args, settings)
    row = generate_row(args.seed, length_m=args.length)
    print(f"row seed {args.seed}: {args.length} m, {len(row.fruits)} fruits, {len(row.stops)} vehicle stops; "
          f"planner {args.planner}, {args.time_limit} s per leg")

    def progress(i, n, pick):  # one line, rewritten in place on a terminal (the table below has the details)
        if args.verbose:  # beside the log: a line a fruit
            print(f"  fruit {i}/{n}: {pick.fruit} {pick.outcome} ({pick.cycle_time_s:.1f} s)", file=sys.stderr)
        elif sys.stderr.isatty():
            end = "\n" if i == n else ""
            print(f"\r\033[K  fruit {i}/{n}: {pick.fruit} {pick.outcome} ({pick.cycle_time_s:.1f} s)", end=end,
                  file=sys.stderr, flush=True)

    result = simulate_row(load_robot(ROW_ROBOT), row, settings, progress)
    table = result.table()
    cols = [c for c in ("fruit", "category", "outcome", "ik_time_s", "planning_time_s", "trajectory_duration_s",
                        "cycle_time_s", "reason") if c in table]
    print(table[cols].round(3).to_markdown(index=False))
    s = result.summary()
    print()
    print("| measure | harvestbench (simulated) | IMAG field test 2001 | requirement |")
    print("|---|---|---|---|")
    print(f"| harvest success | {100 * s['success_rate']:.0f} % ({s['harvested']}/{s['fruits']}) | "
          f"{100 * PAPER_FIELD_SUCCESS:.0f} % | |")
    print(f"| cycle time per harvested fruit, mean / median | {s['cycle_time_mean_s']:.1f} / "
          f"{s['cycle_time_median_s']:.1f} s | {PAPER_FIELD_CYCLE_S:.0f} s | {CYCLE_BUDGET_S:.0f} s |")
    print(f"| fruits per hour (all attempts counted) | {s['fruits_per_hour']:.0f} | "
          f"{3600 * PAPER_FIELD_SUCCESS / PAPER_FIELD_CYCLE_S:.0f} | |")
    harvested = [p for p in result.picks if p.success]
    if harvested:
        def median(values):
            return float(np.median(values))
        motion = median([p.trajectory_duration_s for p in harvested])
        ik = median([p.exposed_ik_s for p in harvested])
        compute = median([p.exposed_compute_time_s for p in harvested])
        fixed = median([p.fixed_time_s for p in harvested])
        print(f"| per harvested fruit, medians: motion / cut+release / IK / planning and trajectory computation "
              f"(what the robot waits for) | {motion:.1f} / {fixed:.1f} / {ik:.2f} / {compute:.2f} s | | |")
        print(f"| motion + cut+release alone (what a faster computer cannot shrink) | {motion + fixed:.1f} s | | "
              f"{CYCLE_BUDGET_S:.0f} s |")
    print("(OMPL's seed takes effect once per process: the first planned leg uses it, later legs continue its "
          "random stream)")
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        table.to_csv(out / "fruits.csv", index=False)
        print(f"wrote {out / 'fruits.csv'}")
        print(f"wrote {draw_row(result, out / 'row.png')}")
        if any(p.success for p in result.picks):
            print(f"wrote {draw_breakdown([result], out / 'breakdown.png')}")
        first = next((p for p in result.picks if p.success), None)
        if first is not None:
            stop = next(f.stop for f in row.fruits if f.fruit.name == first.fruit)
            print(f"wrote {draw_pick_cycle(load_robot(ROW_ROBOT), row, first, stop, out / 'pick_cycle.png')}")
    if args.view:
        from .viewer import row_content

        return _serve(row_content(result), args)
    return 0


def _harvest_rows(args: argparse.Namespace, settings) -> int:
    """harvest-row over several seeded rows (--seeds), or the option-by-option waterfall (--waterfall)."""
    from .harvest import CYCLE_BUDGET_S, CYCLE_OPTIONS, ROW_ROBOT, simulate_rows, summarize_rows, waterfall
    from .harvest._figures import draw_breakdown, draw_waterfall
    from .harvest._rows import option_on, rows_table
    from ._robot import load_robot

    seeds = args.seeds if args.seeds is not None else [args.seed]
    robot = load_robot(ROW_ROBOT)
    out = Path(args.out) if args.out else None
    on = [label for label, change in CYCLE_OPTIONS if option_on(settings, change)]
    print(f"rows {seeds[0]}-{seeds[-1]} ({len(seeds)}), {args.length} m each; planner {args.planner}, "
          f"{args.time_limit} s per leg; retreat at {settings.carry_scale:g} of the limits; options on: "
          f"{', '.join(on) or 'none'}")
    if args.waterfall and args.speed_sweep:
        raise HarvestBenchError("--speed-sweep and --waterfall: one at a time")
    if args.waterfall:
        steps = waterfall(robot, seeds, args.length, settings,
                          lambda label: print(f"  {label} done", file=sys.stderr) if sys.stderr.isatty() else None)
        print("| cycle | harvested / reachable | median cycle [s] | 90th percentile [s] | change of the median [s] |")
        print("|---|---|---|---|---|")
        for k, (label, summary) in enumerate(steps):
            change = "" if k == 0 else f"{summary.cycle_median_s - steps[k - 1][1].cycle_median_s:+.2f}"
            print(f"| {label} | {summary.harvested}/{summary.reachable} | {summary.cycle_median_s:.2f} | "
                  f"{summary.cycle_p90_s:.2f} | {change} |")
        if out is not None:
            print(f"wrote {draw_waterfall(steps, out / 'waterfall.png')}")
        return 0

    def progress(k, n, result):
        s = result.summary()
        print(f"  row {result.row.seed}: {s['harvested']}/{s['fruits']} harvested, median cycle "
              f"{s['cycle_time_median_s']:.1f} s", file=sys.stderr if not args.verbose else sys.stdout)

    results = simulate_rows(robot, seeds, args.length, settings, progress)
    summary = summarize_rows(results)
    print(rows_table(summary))
    print()
    print("mean parts of a harvested fruit's cycle: " + ", ".join(f"{name} {value:.2f} s"
                                                                 for name, value in summary.parts_s.items()))
    print("failures among the reachable fruits: " + ("; ".join(summary.failures) or "none"))
    if args.speed_sweep:
        from .harvest._rows import speed_sweep

        print()
        print("what the hardware would need: the same motions with an arm k times as fast (velocity limits x k, "
              "acceleration limits x k^2)")
        print(f"| arm speed k | median cycle [s] | 90th percentile [s] | harvested fruits within {CYCLE_BUDGET_S:g} s |")
        print("|---|---|---|---|")
        for speed, median, p90, within in speed_sweep(results, args.speed_sweep):
            print(f"| {speed:g}x | {median:.2f} | {p90:.2f} | {100 * within:.0f} % |")
    if out is not None:
        import pandas as pd

        rows = [dict(row_seed=r.row.seed, **p.record()) for r in results for p in r.picks]
        pd.DataFrame(rows).to_csv(out / "fruits.csv", index=False)
        print(f"wrote {out / 'fruits.csv'}")
        print(f"wrote {draw_breakdown(results, out / 'breakdown.png')}")
    return 0


def _speed_list(text: str) -> list[float]:
    """'0.5,1,2' as a list of positive speed factors."""
    try:
        speeds = [float(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected factors like 0.5,1,2, got {text!r}") from None
    if not speeds or not all(0.05 <= k <= 20 for k in speeds):
        raise argparse.ArgumentTypeError(f"expected factors in [0.05, 20] like 0.5,1,2, got {text!r}")
    return speeds


def _seed_list(text: str) -> list[int]:
    """'0-9' or '0,3,5' (or both, '0-4,7') as a list of seeds."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        low, _, high = part.partition("-")
        try:
            first, last = int(low), int(high) if high else int(low)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected seeds like 0-9 or 0,3,5, got {text!r}") from None
        if first < 0 or last < first or last > MAX_SEED or last - first > 1000:
            raise argparse.ArgumentTypeError(f"expected seeds like 0-9 or 0,3,5, got {text!r}")
        seeds.extend(range(first, last + 1))
    seen: set[int] = set()
    for seed in seeds:
        if seed in seen:
            raise argparse.ArgumentTypeError(f"seed {seed} is listed twice in {text!r} (its row would run and count "
                                             "twice)")
        seen.add(seed)
    return seeds


def _number(kind: type, low: float | None = None, high: float | None = None, low_open: bool = False,
            what: str = "number"):
    """An argparse type: a finite `kind` (int or float) in its range; else an error that says what it expects."""
    def parse(text: str):
        try:
            value = kind(text)
        except (TypeError, ValueError):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if kind is float and not np.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        if low is not None and (value <= low if low_open else value < low):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        if high is not None and value > high:
            raise argparse.ArgumentTypeError(f"expected {what} of at most {high:g}, got {text!r}")
        return value
    return parse


SECONDS = _number(float, 0.0, MAX_TIME_LIMIT_S, low_open=True, what="a positive number of seconds")
SECONDS_OR_ZERO = _number(float, 0.0, MAX_TIME_LIMIT_S, what="a number of seconds of at least 0")
SEED = _number(int, 0, MAX_SEED, what="an integer seed of at least 0")
COUNT = _number(int, 1, 1_000_000, what="a positive integer")


def _port(text: str) -> int:
    """An argparse type: a TCP port a user may open (1024-65535)."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if not 1024 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"expected a port number from 1024 to 65535, got {text!r}")
    return value


class _Help(argparse.HelpFormatter):
    """Help that shows every option's default (unless its text already says it)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        unset = action.default is None or action.default is False or action.default == [] \
            or action.default is argparse.SUPPRESS
        if "default" not in text and not unset and action.option_strings:
            text += " (default: %(default)s)"
        return text


#: where commands write when not told otherwise (ignored by git: never over the repository's files)
OUTPUT_DIR = Path("reports") / "runs"


def build_parser() -> argparse.ArgumentParser:
    from .harvest._problem import IK_CHOICES

    parser = argparse.ArgumentParser(prog="harvestbench", description=__doc__, formatter_class=_Help)
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="log progress (-v: what the library does, -vv: debug messages)")
    subparsers = parser.add_subparsers(dest="command", required=True)

    class _Sub:  # every command's parser shows its defaults
        @staticmethod
        def add_parser(name: str, **kwargs) -> argparse.ArgumentParser:
            return subparsers.add_parser(name, formatter_class=_Help, **kwargs)

    sub = _Sub()

    p = sub.add_parser("show", help="draw a scenario's scene and robot postures to a PNG")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--config", default="start,goal",
                   help="comma-separated configuration names: start, goal, home or the scenario's own")
    p.add_argument("--out", type=Path, help="PNG (or .pdf / .svg) file (default: reports/runs/show/SCENARIO.png)")
    p.add_argument("--no-attached", action="store_true", help="do not draw the carried object")
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("view", help="an interactive 3-D view in the browser of a scenario (planned) or of a trial of a run")
    p.add_argument("target", help="scenario file or shipped scenario name, or a benchmark run folder (with --trial)")
    p.add_argument("--trial", help="trial id of the run folder, SCENARIO|PLANNER_LABEL|SEED (quote it in the shell; "
                   "the run's trials.jsonl lists them, and a wrong id lists the nearest)")
    p.add_argument("--planner", default="rrt_connect", help="planner of a scenario's motion")
    p.add_argument("--no-plan", action="store_true", help="show the scenario's start and goal only")
    p.add_argument("--seed", type=SEED, default=0, help="planner seed")
    p.add_argument("--time-limit", type=SECONDS, default=30.0, help="planning budget [s]")
    p.add_argument("--visual", action="store_true", help="draw the URDF's visual meshes (where it has them): beside "
                   "the collision geometry in the viewer (a checkbox), instead of it in --export")
    p.add_argument("--export", type=Path, metavar="FILE.html", help="write a self-contained page of the motion "
                   "(no server, no network needed to view it) instead of serving")
    p.add_argument("--gif", type=Path, metavar="FILE.gif", help="write an animated GIF of the motion instead of serving")
    _viewer_flags(p)
    p.set_defaults(func=cmd_view)

    p = sub.add_parser("check-speed", help="print the collision checker's throughput on a scenario")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--samples", type=COUNT, default=5000, help="seeded random configurations to check")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--backend", default="fcl,fast", help="backends to measure, comma-separated")
    p.add_argument("--repeats", type=_number(int, 1, 1000, what="a positive integer"), default=3,
                   help="repeats (medians are printed)")
    p.set_defaults(func=cmd_check_speed)

    p = sub.add_parser("speed", help="both checker backends on the speed targets (throughput, RRT-Connect, A*)")
    p.add_argument("--runs", type=_number(int, 1, MAX_RUNS, what="a positive integer"), default=20,
                   help="seeded runs per measure")
    p.add_argument("--astar-limit", type=SECONDS, default=10.0, help="A* budget on paper_6dof [s]")
    p.add_argument("--block-samples", type=COUNT, default=100_000, help="seeded states per scene of the block table")
    p.add_argument("--blocks", action="store_true", help="print only the block table")
    p.set_defaults(func=cmd_speed)

    p = sub.add_parser("mbm", help="plan MotionBenchMaker's 700 Panda problems in one warm process (the field's table)")
    p.add_argument("--planners", default="rrt_connect_native", help="planners, comma-separated")
    p.add_argument("--per-scene", type=_number(int, 1, 100, what="an integer in [1, 100]"), default=None,
                   help="problems per scene, the first ones (default: all 100)")
    p.add_argument("--time-limit", type=SECONDS, default=1.0, help="planning budget per problem [s]")
    p.add_argument("--seed", type=SEED, default=0, help="seed of the first problem (+1 for each next one)")
    p.add_argument("--out", type=Path, help="write every (problem, planner) row to this CSV file")
    p.set_defaults(func=cmd_mbm)

    p = sub.add_parser("check-agreement", help="fast backend vs python-fcl on every shipped scenario and MBM scene")
    p.add_argument("--samples", type=COUNT, default=10000, help="random configurations per scenario")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--mbm-problems", type=_number(int, 0, 100, what="0 to 100 problems"), default=1, metavar="N",
                   help="also the MotionBenchMaker scenes (sphere model vs meshes), near the goals of their first N "
                        "problems (0: skip them)")
    p.set_defaults(func=cmd_check_agreement)

    p = sub.add_parser("scenarios", help="list the shipped scenarios")
    p.set_defaults(func=cmd_scenarios)

    p = sub.add_parser("plan", help="plan one scenario with one planner and print the result")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--planner", default="astar", help="registered planner name (see `harvestbench planners`)")
    p.add_argument("--option", action="append", default=[], metavar="KEY=VALUE", help="planner option (repeatable)")
    p.add_argument("--time-limit", type=SECONDS, default=10.0, help="planning time budget [s]")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--simplify", type=SECONDS_OR_ZERO, default=0.0, metavar="SECONDS",
                   help="then simplify the path for up to SECONDS [s] (reported separately; 0: no simplification)")
    p.add_argument("--out", type=Path, help="draw postures along the path into this PNG (default: no figure)")
    p.set_defaults(func=cmd_plan)

    p = sub.add_parser("bench", help="run scenarios x planners x seeds (no arguments: the default suite)")
    p.add_argument("spec", nargs="?", help="benchmark spec (YAML); flags below override it")
    p.add_argument("--scenario", action="append", help="scenario(s), comma-separated or repeated")
    p.add_argument("--planner", action="append", help="planner(s), comma-separated or repeated")
    p.add_argument("--import", dest="import_", action="append", default=[], metavar="MODULE_OR_FILE",
                   help="import a module or .py file that registers your own planners (repeatable)")
    p.add_argument("--option", action="append", default=[], metavar="KEY=VALUE",
                   help="planner option, applied to the planners that have it")
    p.add_argument("--runs", type=_number(int, 1, MAX_RUNS, what="a positive integer"),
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
    p.add_argument("--workers", type=_number(int, 1, MAX_WORKERS, what="a positive integer"),
                   help="trials run in parallel, each in its own process (default: the spec's; 1 without one)")
    p.add_argument("--memory-limit", type=_number(int, MIN_MEMORY_MB, MAX_MEMORY_MB, what=f"megabytes, at least {MIN_MEMORY_MB}"),
                   metavar="MB", help=f"address-space limit of each trial process [MB] (default: the spec's; "
                   f"{DEFAULT_MEMORY_MB} without one)")
    p.add_argument("--executor", choices=("local", "dask"), default="local",
                   help="local child processes or Dask (a LocalCluster of --workers processes)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run the trials on the Dask cluster at this address")
    p.add_argument("--out", type=Path, help="run folder (default: reports/runs/NAME-DATE-TIME)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out, skipping finished trials")
    p.add_argument("--no-report", action="store_true", help="do not build the report at the end")
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("report", help="tables, figures and the Planner Arena database of a run folder")
    p.add_argument("run_dir", type=Path, help="a folder written by `harvestbench bench`")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument("--no-arena", action="store_true", help="skip the Planner Arena export")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("cycle", help="approach + retreat as executable trajectories, against the 10 s cycle")
    p.add_argument("--planner", action="append", default=[], help="planner(s), comma-separated (default: rrt_connect)")
    p.add_argument("--approach", default="harvest_approach", help="approach scenario")
    p.add_argument("--retreat", default="harvest_retreat", help="retreat scenario (carrying the fruit)")
    p.add_argument("--time-limit", type=SECONDS, default=10.0, help="planning budget per leg [s]")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--retreat-scale", type=_number(float, MIN_SPEED_SCALE, 1.0, what=f"a fraction in [{MIN_SPEED_SCALE:g}, 1]"),
                   help="velocity/acceleration scale with the fruit (default: the retreat scenario's speed_scale)")
    p.add_argument("--plot-dir", type=Path, help="write joint position/velocity figures here (default: none)")
    p.set_defaults(func=cmd_cycle)

    p = sub.add_parser("harvest-row", help="harvest a seeded greenhouse row, fruit by fruit")
    p.add_argument("--seed", type=SEED, default=0, help="row and planner seed")
    p.add_argument("--length", type=_number(float, 0.0, MAX_ROW_LENGTH_M, low_open=True,
                                            what="a positive length in metres"), default=3.2, help="row length [m]")
    p.add_argument("--planner", default="rrt_connect", help="planner of every planned leg")
    p.add_argument("--option", action="append", default=[], metavar="KEY=VALUE", help="planner option (repeatable)")
    p.add_argument("--time-limit", type=SECONDS, default=5.0, help="planning budget per leg [s]")
    p.add_argument("--no-smooth", dest="smooth", action="store_false",
                   help="do not shortcut planned paths before parametrisation (smoothing is on by default)")
    p.add_argument("--chain", action="store_true", help="from the crate straight to the next fruit at the same stop")
    p.add_argument("--pipeline", action="store_true", help="plan each leg (and the next fruit's IK) while the one "
                   "before it moves")
    p.add_argument("--ik-choice", choices=IK_CHOICES, default="margin",
                   help="IK solution by joint-limit margin or by the quickest approach + retreat")
    p.add_argument("--carry-scale", type=_number(float, MIN_SPEED_SCALE, 1.0, what=f"a fraction in "
                   f"[{MIN_SPEED_SCALE:g}, 1]"), default=0.5, help="speed and acceleration scale of the retreat "
                   "with the fruit (an assumption)")
    p.add_argument("--all-options", action="store_true", help="smoothing, --chain, --pipeline and --ik-choice time")
    p.set_defaults(smooth=True)
    p.add_argument("--seeds", type=_seed_list, help="several rows, e.g. 0-9: a summary across them (default: the "
                   "one row of --seed)")
    p.add_argument("--speed-sweep", type=_speed_list, metavar="K,K,...",
                   help="with --seeds: the cycle were the arm K times as fast, e.g. 0.5,1,1.5,2")
    p.add_argument("--waterfall", action="store_true", help="the rows once per option added in turn, from the "
                   "options given to all of them")
    p.add_argument("--out", type=Path, help="folder for fruits.csv, row.png, breakdown.png and pick_cycle.png (with --seeds: "
                   "fruits.csv, breakdown.png; --waterfall: waterfall.png) (default: no files)")
    p.add_argument("--view", action="store_true", help="then show the row in the browser: fruits coloured by outcome, "
                   "any fruit's pick cycle replayed")
    _viewer_flags(p)
    p.set_defaults(func=cmd_harvest_row)

    p = sub.add_parser("import-moveit", help="a MoveIt planning scene and motion plan request -> a scenario file")
    p.add_argument("scene", type=Path, help="moveit_msgs/PlanningScene YAML (e.g. MotionBenchMaker's sceneNNNN.yaml)")
    p.add_argument("request", type=Path, help="moveit_msgs/MotionPlanRequest YAML with a joint goal")
    p.add_argument("-o", "--out", type=Path, required=True, help="scenario file to write (.yaml)")
    p.add_argument("--robot", default="panda", help="robot the joints are matched to by name (default: panda)")
    p.add_argument("--padding", type=_number(float, 0.0, MAX_PADDING_M, what="a padding in metres in [0, 0.5]"),
                   default=0.0, help="the scenario's padding_m [m] (default: 0, MoveIt's)")
    p.set_defaults(func=cmd_import_moveit)

    p = sub.add_parser("check-moveit", help="folders of MoveIt problems: imports, start and goal validity per backend, "
                                             "agreement near the goals")
    p.add_argument("folders", nargs="+", type=Path, help="folders of sceneNNNN.yaml / requestNNNN.yaml")
    p.add_argument("--robot", default="panda", help="robot the joints are matched to by name (default: panda)")
    p.add_argument("--padding", type=_number(float, 0.0, MAX_PADDING_M, what="a padding in metres in [0, 0.5]"),
                   default=0.0, help="obstacle padding [m] (default: 0, as MoveIt)")
    p.add_argument("--samples", type=COUNT, default=100, help="samples around each goal (default: 100)")
    p.add_argument("--seed", type=SEED, default=0, help="random seed (default: 0)")
    p.set_defaults(func=cmd_check_moveit)

    p = sub.add_parser("export-moveit", help="a scenario -> a MoveIt planning scene and motion plan request")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("-o", "--out", type=Path, default=OUTPUT_DIR / "moveit", help="folder for sceneNNNN.yaml and "
                   "requestNNNN.yaml")
    p.add_argument("--number", type=COUNT, default=1, help="the NNNN of the file names (default: 1)")
    p.add_argument("--no-attached", action="store_true", help="leave out the carried object (MoveIt would need "
                   "the link it is attached to)")
    p.set_defaults(func=cmd_export_moveit)

    p = sub.add_parser("planners", help="list the registered planners and their options")
    p.set_defaults(func=cmd_planners)

    p = sub.add_parser("paper", help="reproduce the paper's examples")
    examples = p.add_subparsers(dest="example", required=True, metavar="{fig7,example2}")
    grid = _number(float, 0.0, 90.0, low_open=True, what="a positive angle in degrees")
    e = examples.add_parser("fig7", help="the 2-DOF example (Fig. 7): A* forward and backward, its figures",
                            formatter_class=_Help)
    e.add_argument("--out", type=Path, default=OUTPUT_DIR / "paper_fig7", help="folder for the Fig. 7 figures")
    e.add_argument("--resolution-deg", type=grid, default=5.0, help="A* grid step [deg]")
    e.set_defaults(func=cmd_paper)
    e = examples.add_parser("example2", help="the 6-DOF example: the paper's A* (Python and compiled) and "
                            "three improved variants", formatter_class=_Help)
    e.add_argument("--resolution-deg", type=grid, default=5.0, help="A* grid step [deg]")
    e.add_argument("--time-limit", type=SECONDS, default=10.0, help="time budget of each A* [s]")
    e.add_argument("--direction", choices=("forward", "backward"), default="forward", help="search direction")
    e.set_defaults(func=cmd_paper)
    return parser


def _public_logger_names(record: logging.LogRecord) -> bool:
    """Log records under the public module name (harvestbench.benchmark, not harvestbench.benchmark._report)."""
    if record.name.startswith("harvestbench."):
        record.name = ".".join(part for part in record.name.split(".") if not part.startswith("_"))
    return True


def _viewer_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--port", type=_port, default=8080, help="viewer port (the next free one if it is taken)")
    p.add_argument("--host", default="127.0.0.1", help="viewer address (0.0.0.0: reachable from other machines)")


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
        from .planners._ompl_adapter import release_ompl_output

        release_ompl_output()
        logging.shutdown()
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(os.open(os.devnull, os.O_WRONLY), 2)
    sys.exit(code)


if __name__ == "__main__":
    run()
