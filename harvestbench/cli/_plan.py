"""Planning: one scenario with one planner, the registered planners, the paper's examples."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .._paths import FIGURE_SUFFIXES, writable_file, writable_folder
from ._args import OUTPUT_DIR, SECONDS, SECONDS_OR_ZERO, SEED, HelpFormatter, number, parse_options


def add_plan(sub) -> None:
    p = sub.add_parser("plan", help="plan one scenario with one planner and print the result")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--planner", default="rrt_connect_native",
                   help="registered planner name (see `harvestbench planners`; default: the compiled RRT-Connect)")
    p.add_argument("--option", action="append", default=[], metavar="KEY=VALUE", help="planner option (repeatable)")
    p.add_argument("--time-limit", type=SECONDS, default=10.0, help="planning time budget [s]")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--simplify", type=SECONDS_OR_ZERO, default=0.0, metavar="SECONDS",
                   help="then simplify the path for up to SECONDS [s] (reported separately; 0: no simplification)")
    p.add_argument("--out", type=Path, help="draw postures along the path into this PNG (default: no figure)")
    p.set_defaults(func=cmd_plan)


def add_planners(sub) -> None:
    p = sub.add_parser("planners", help="list the registered planners and their options")
    p.set_defaults(func=cmd_planners)


def add_paper(sub) -> None:
    p = sub.add_parser("paper", help="reproduce the paper's examples")
    examples = p.add_subparsers(dest="example", required=True, metavar="{fig7,example2}")
    grid = number(float, 0.0, 90.0, low_open=True, what="a positive angle in degrees")
    e = examples.add_parser("fig7", help="the 2-DOF example (Fig. 7): A* forward and backward, its figures",
                            formatter_class=HelpFormatter)
    e.add_argument("--out", type=Path, default=OUTPUT_DIR / "paper_fig7", help="folder for the Fig. 7 figures")
    e.add_argument("--resolution-deg", type=grid, default=5.0, help="A* grid step [deg]")
    e.set_defaults(func=cmd_paper)
    e = examples.add_parser("example2", help="the 6-DOF example: the paper's A* (Python and compiled) and "
                            "three improved variants", formatter_class=HelpFormatter)
    e.add_argument("--resolution-deg", type=grid, default=5.0, help="A* grid step [deg]")
    e.add_argument("--time-limit", type=SECONDS, default=10.0, help="time budget of each A* [s]")
    e.add_argument("--direction", choices=("forward", "backward"), default="forward", help="search direction")
    e.set_defaults(func=cmd_paper)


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
    from ..planners import make_planner
    from .._scenario import load_scenario

    scenario = load_scenario(args.scenario)
    if args.out:
        writable_file(args.out, "--out", FIGURE_SUFFIXES)
    context = scenario.context()
    planner = make_planner(args.planner, context, **parse_options(args.option))
    print(f"{args.planner} on {scenario.name} ({scenario.robot.dof} DOF), time limit {args.time_limit} s, "
          f"seed {args.seed}")
    from ..pipeline import Problem, Simplify, solve

    solution = solve(Problem(context, scenario.start, scenario.goal, args.time_limit, args.seed), planner,
                     [Simplify(args.simplify)] if args.simplify else [])
    result, simplified = solution.plan, solution.simplification
    _print_result(result)
    if simplified is not None:
        print(f"simplified      : length {simplified.raw_length:.3f} -> {simplified.length:.3f}, "
              f"{len(result.path)} -> {len(simplified.path)} waypoints, {simplified.time_s:.3f} s, "
              f"{simplified.states_checked} states, re-validation {'passed' if simplified.revalidated else 'FAILED'}")
    if args.out and len(result.path):
        from .._render import draw_scene

        picks = np.linspace(0, len(result.path) - 1, min(6, len(result.path))).round().astype(int)
        draw_scene(scenario.robot, scenario.scene, [result.path[i] for i in picks], args.out,
                   attached=scenario.attached, title=f"{args.planner} on {scenario.name}",
                   labels=[("start" if i == 0 else "goal" if i == len(result.path) - 1 else f"waypoint {i}")
                           for i in picks])
        print(f"wrote {args.out}")
    return 0


def cmd_planners(args: argparse.Namespace) -> int:
    from ..planners import available_planners

    for name, info in available_planners().items():
        print(f"{name}: {info['description']}")
        for key, default in info["options"].items():
            takes = info["takes"].get(key)
            print(f"    {key} = {default!r}" + (f"  ({takes})" if takes else ""))
    return 0


def cmd_paper(args: argparse.Namespace) -> int:
    from .. import _paper_examples as paper_examples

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
