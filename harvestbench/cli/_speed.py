"""Speed and agreement: the checker's throughput, the speed targets, MotionBenchMaker's table, fast vs fcl."""

from __future__ import annotations

import argparse
import os
import platform
from pathlib import Path

from .._limits import MAX_RUNS
from .._resources import scenarios_dir
from ._args import COUNT, SECONDS, SEED, number, progress_printer


def add_check_speed(sub) -> None:
    p = sub.add_parser("check-speed", help="print the collision checker's throughput on a scenario")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--samples", type=COUNT, default=5000, help="seeded random configurations to check")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--backend", default="fcl,fast", help="backends to measure, comma-separated")
    p.add_argument("--repeats", type=number(int, 1, 1000, what="a positive integer"), default=3,
                   help="repeats (medians are printed)")
    p.set_defaults(func=cmd_check_speed)


def add_speed(sub) -> None:
    p = sub.add_parser("speed", help="both checker backends on the speed targets (throughput, RRT-Connect, A*)")
    p.add_argument("--runs", type=number(int, 1, MAX_RUNS, what="a positive integer"), default=20,
                   help="seeded runs per measure")
    p.add_argument("--astar-limit", type=SECONDS, default=10.0, help="A* budget on paper_6dof [s]")
    p.add_argument("--block-samples", type=COUNT, default=100_000,
                   help="seeded states per scene of the block table (of the cloud table: at most 20,000)")
    p.add_argument("--blocks", action="store_true", help="print only the block table")
    p.add_argument("--clouds", action="store_true",
                   help="print only the table of point-cloud scenes (each MBM scene and the harvest row as three "
                        "depth cameras see them: 10^5 points)")
    p.set_defaults(func=cmd_speed)


def add_mbm(sub) -> None:
    p = sub.add_parser("mbm", help="plan MotionBenchMaker's 700 Panda problems in one warm process (the field's table)")
    p.add_argument("--planners", default="rrt_connect_native", help="planners, comma-separated")
    p.add_argument("--per-scene", type=number(int, 1, 100, what="an integer in [1, 100]"), default=None,
                   help="problems per scene, the first ones (default: all 100)")
    p.add_argument("--time-limit", type=SECONDS, default=1.0, help="planning budget per problem [s]")
    p.add_argument("--seed", type=SEED, default=0, help="seed of the first problem (+1 for each next one)")
    p.add_argument("--out", type=Path, help="write every (problem, planner) row to this CSV file")
    p.set_defaults(func=cmd_mbm)


def add_check_agreement(sub) -> None:
    p = sub.add_parser("check-agreement", help="fast backend vs python-fcl on every shipped scenario and MBM scene")
    p.add_argument("--samples", type=COUNT, default=10000, help="random configurations per scenario")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--mbm-problems", type=number(int, 0, 100, what="0 to 100 problems"), default=1, metavar="N",
                   help="also the MotionBenchMaker scenes (sphere model vs meshes), near the goals of their first N "
                        "problems (0: skip them)")
    p.add_argument("--clouds", action="store_true",
                   help="only the point-cloud scenes of `speed --clouds` (each MBM scene and the harvest row as three "
                        "depth cameras see them), uniform states")
    p.set_defaults(func=cmd_check_agreement)


def cmd_check_speed(args: argparse.Namespace) -> int:
    from ..collision._throughput import compare_backends, measure_throughput
    from .._scenario import load_scenario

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
    from ..benchmark._speed import block_speeds, format_blocks, format_speed, speed_report

    if args.clouds:
        from ..benchmark._clouds import cloud_speeds, format_cloud_speeds

        samples = min(args.block_samples, 20_000)
        print(f"CPU time per state against point clouds, {samples:,} seeded uniform states a scene, on "
              f"{platform.processor() or platform.machine()} ({os.cpu_count()} cores, load {os.getloadavg()[0]:.1f})",
              flush=True)
        print(format_cloud_speeds(cloud_speeds(samples)))
        return 0
    print(f"CPU time per state, the block kernel and the one-at-a-time kernel, {args.block_samples:,} seeded uniform "
          f"states a scene, on {platform.processor() or platform.machine()} ({os.cpu_count()} cores, load "
          f"{os.getloadavg()[0]:.1f})", flush=True)
    print(format_blocks(block_speeds(args.block_samples)), flush=True)
    if args.blocks:
        return 0
    print(f"\nboth checker backends, {args.runs} seeded runs each")
    print(format_speed(speed_report(runs=args.runs, astar_limit_s=args.astar_limit)))
    return 0


def cmd_mbm(args: argparse.Namespace) -> int:
    from ..benchmark._mbm import summarise, warm_planning

    planners = [p.strip() for p in args.planners.split(",") if p.strip()]
    print(f"MotionBenchMaker's Panda problems ({args.per_scene or 100} a scene, 7 scenes), robot panda_mbm, "
          f"{', '.join(planners)}, {args.time_limit:g} s, one warm process, on {platform.processor() or platform.machine()} "
          f"({os.cpu_count()} cores, load {os.getloadavg()[0]:.1f} at the start)", flush=True)
    progress = progress_printer("problems")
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
    from ..collision._throughput import compare_backends
    from .._scenario import load_scenario

    if args.clouds:
        return _cloud_agreement(args)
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
        from ..benchmark._mbm import mbm_agreement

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


def _cloud_agreement(args: argparse.Namespace) -> int:
    """`check-agreement --clouds`: the cloud scenes, uniform states; the exit status counts the misses of
    robots checked with the same shapes on both backends (not a sphere model's approximation)."""
    from .._context import PlanningContext
    from ..benchmark._clouds import harvest_cloud_scene, mbm_cloud_scenes
    from ..collision._throughput import compare_backends

    print(f"fast backend against python-fcl on point-cloud scenes, {args.samples} seeded configurations uniform in "
          f"the joint limits per scene (seed {args.seed})")
    print("| scene | sampling | agree | misses | false positives | false-positive rate | invalid |")
    print("|---|---|---|---|---|---|---|")
    worst = 0
    for cloud in [*mbm_cloud_scenes(args.seed), harvest_cloud_scene(args.seed)]:
        checker = PlanningContext(cloud.robot, cloud.scene, backend="fast").planning
        a = compare_backends(checker, samples=args.samples, seed=args.seed)
        modelled = cloud.robot.sphere_model is not None
        if not modelled:
            worst = max(worst, a["misses"])
        label = f"{cloud.name} ({cloud.robot.name}{': sphere model vs meshes' if modelled else ''}), " \
                f"{cloud.points:,} points, {len(cloud.scene):,} boxes"
        print(_agreement_row(label, "uniform", a), flush=True)
    print("(a sphere model's misses are its approximation of the meshes, as on MBM's own scenes (`check-agreement`): "
          "reported, not counted in the exit status; the harvest robot is checked as the same primitives on both "
          "backends, so its misses count)")
    return 1 if worst else 0


def _agreement_row(name: str, sampling: str, a: dict) -> str:
    """One Markdown row of `compare_backends`' answer `a`."""
    return (f"| {name} | {sampling} | {a['agree']}/{a['samples']} | {a['misses']} | {a['false_positives']} | "
            f"{100 * a['false_positive_rate']:.3f} % | {100 * a['invalid_fraction']:.1f} % |")
