"""The harvest task: the approach + retreat cycle, greenhouse rows fruit by fruit."""

from __future__ import annotations

import argparse
import functools
import sys
import warnings
from pathlib import Path

from .._errors import HarvestBenchError
from .._paths import writable_folder
from .._limits import MAX_ROW_LENGTH_M, MIN_SPEED_SCALE
from ._args import (SECONDS, SEED, length_list, names, number, parse_options, plural, progress_printer,
                    seed_list, speed_list, viewer_flags)
from ._scenes import serve

REPEATS = number(int, 1, 100, what="a whole number of runs from 1 to 100")


def add_cycle(sub) -> None:
    p = sub.add_parser("cycle", help="approach + retreat as executable trajectories, against the 10 s cycle")
    p.add_argument("--planner", action="append", default=[],
                   help="planner(s), comma-separated (default: rrt_connect_native, the compiled RRT-Connect)")
    p.add_argument("--approach", default="harvest_approach", help="approach scenario")
    p.add_argument("--retreat", default="harvest_retreat", help="retreat scenario (carrying the fruit)")
    p.add_argument("--time-limit", type=SECONDS, default=10.0, help="planning budget per leg [s]")
    p.add_argument("--seed", type=SEED, default=0, help="random seed")
    p.add_argument("--repeats", type=REPEATS, default=3,
                   help="plan each cycle this many times: the verdict against 10 s is their range's (default 3)")
    p.add_argument("--retreat-scale", type=number(float, MIN_SPEED_SCALE, 1.0, what=f"a fraction in [{MIN_SPEED_SCALE:g}, 1]"),
                   help="velocity/acceleration scale with the fruit (default: the retreat scenario's speed_scale)")
    p.add_argument("--plot-dir", type=Path, help="write joint position/velocity figures here (default: none)")
    p.set_defaults(func=cmd_cycle)


def add_harvest_row(sub) -> None:
    from ..harvest._problem import IK_CHOICES

    p = sub.add_parser("harvest-row", help="harvest a seeded greenhouse row, fruit by fruit")
    p.add_argument("--seed", type=SEED, default=0, help="row and planner seed")
    p.add_argument("--length", type=number(float, 0.0, MAX_ROW_LENGTH_M, low_open=True,
                                            what="a positive length in metres"), default=3.2, help="row length [m]")
    p.add_argument("--planner", default="rrt_connect_native", help="planner of every planned leg")
    p.add_argument("--option", action="append", default=[], metavar="KEY=VALUE", help="planner option (repeatable)")
    p.add_argument("--time-limit", type=SECONDS, default=5.0, help="planning budget per leg [s]")
    p.add_argument("--no-smooth", dest="smooth", action="store_false",
                   help="do not shortcut planned paths before parametrisation (smoothing is on by default)")
    p.add_argument("--chain", action="store_true", help="from the crate straight to the next fruit at the same stop")
    p.add_argument("--pipeline", action="store_true", help="plan each leg (and the next fruit's IK) while the one "
                   "before it moves")
    p.add_argument("--ik-choice", choices=IK_CHOICES, default="margin",
                   help="IK solution by joint-limit margin or by the quickest approach + retreat")
    p.add_argument("--carry-scale", type=number(float, MIN_SPEED_SCALE, 1.0, what=f"a fraction in "
                   f"[{MIN_SPEED_SCALE:g}, 1]"), default=0.5, help="speed and acceleration scale of the retreat "
                   "with the fruit (an assumption)")
    p.add_argument("--all-options", action="store_true", help="smoothing, --chain, --pipeline and --ik-choice time")
    p.set_defaults(smooth=True)
    p.add_argument("--seeds", type=seed_list, help="several rows, e.g. 0-9: a summary across them (default: the "
                   "one row of --seed)")
    p.add_argument("--speed-sweep", type=speed_list, metavar="K,K,...",
                   help="with --seeds: the cycle if the arm were K times as fast, e.g. 0.5,1,1.5,2")
    p.add_argument("--waterfall", action="store_true", help="the rows once per option added in turn, from the "
                   "options given to all of them")
    p.add_argument("--out", type=Path, help="folder for fruits.csv, row.png, breakdown.png and pick_cycle.png (with --seeds: "
                   "fruits.csv, breakdown.png; --waterfall: waterfall.png) (default: no files)")
    p.add_argument("--view", action="store_true", help="then show the row in the browser: fruits coloured by outcome, "
                   "any fruit's pick cycle replayed")
    p.add_argument("--leaves", type=number(int, 0, 20, what="an integer in [0, 20]"), default=0, metavar="N",
                   help="N more leaves per stem in the fruit zone (a row not yet de-leafed; the stems and fruits "
                        "stay those of the seed)")
    p.add_argument("--camera", action="store_true",
                   help="plan on what the vehicle's camera sees at each stop (fruits localised from its noisy "
                        "cloud, stems and leaves as the cloud's boxes), then move every harvested fruit's legs in "
                        "the true row: true collisions, grasps that miss, fruits not detected")
    p.add_argument("--camera-noise", type=length_list(0.2), default="0.005", metavar="M[,M...]",
                   help="with --camera: depth noise at 1 m [m], growing with the square of the range (several, or "
                        "--seeds: a table over rows, noises and paddings)")
    p.add_argument("--camera-padding", type=length_list(0.5), default="0", metavar="M[,M...]",
                   help="with --camera: clearance kept from what was seen [m], on top of the cycle's 5 mm (several: "
                        "as --camera-noise)")
    p.add_argument("--look-after-cut", action="store_true",
                   help="with --camera: the camera looks again once a fruit is cut, and the retreat and the way home "
                        "are planned on that view (what the fruit hid is seen then)")
    p.add_argument("--camera-dropout", type=number(float, 0.0, 0.9, what="a fraction"), default=0.0,
                   metavar="F", help="with --camera: fraction of pixels without a return")
    viewer_flags(p)
    p.set_defaults(func=cmd_harvest_row)


def shared_seed_expected(command):
    """A command that plans many legs in one process on purpose: an OMPL planner's seed takes effect
    for the first plan and later plans continue its random stream (said in the output), so the
    library's `SeedWarning` about it is not shown while the command runs."""
    @functools.wraps(command)
    def run(args: argparse.Namespace) -> int:
        from ..planners import SeedWarning

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SeedWarning)
            return command(args)
    return run


@shared_seed_expected
def cmd_cycle(args: argparse.Namespace) -> int:
    import numpy as np

    from .._context import same_robot
    from ..benchmark._summary import cycle_verdict
    from ..harvest import LegsCycle, plan_leg
    from .._scenario import load_scenario
    from ..pipeline import Problem

    approach, retreat = load_scenario(args.approach), load_scenario(args.retreat)
    if not same_robot(approach.robot, retreat.robot):
        raise HarvestBenchError(f"--approach {approach.name} and --retreat {retreat.name} move different robots "
                                f"({approach.robot.name}, {retreat.robot.name}); a cycle needs one robot")
    if args.plot_dir:
        writable_folder(args.plot_dir, "--plot-dir")
    planners = names(args.planner, "--planner") or ["rrt_connect_native"]
    retreat_scale = args.retreat_scale if args.retreat_scale is not None else retreat.speed_scale
    from ..harvest import CYCLE_BUDGET_S as budget

    from ..harvest import CycleSettings

    fixed = CycleSettings().fixed_time_s
    print(f"approach {approach.name} + retreat {retreat.name} (retreat at {retreat_scale:g} of the limits), "
          f"seed {args.seed}, planning limit {args.time_limit} s")
    print(f"cycle = motion (both trajectories; the same on any computer) + cut and release ({fixed:g} s, assumed)\n"
          f"        + computation (planning and trajectory computation as measured here; the robot waits for it)")
    header = (f"{'planner':18s} {'smoothed':8s} {'approach [s]':>12s} {'retreat [s]':>11s} {'cut+rel. [s]':>12s} "
              f"{'planning [s]':>12s} {'trajectory [s]':>14s} {'cycle [s]':>9s} {'range [s]':>11s} "
              f"{'vs ' + format(budget, 'g') + ' s':>9s} {'compute':>7s}")
    print(f"(approach, retreat: motion; planning, trajectory: computation; medians of {args.repeats} "
          f"run{'s' if args.repeats != 1 else ''} of each, the same seed; range: their cycles' lowest and highest "
          f"(timing noise, and the motions where the planner is not seed-reproducible in one process), and the "
          f"verdict the range's: within or over where all of it is, undecided where it holds {budget:g} s or from "
          "one run; compute: its share of the median run's cycle)")
    print(header)
    for planner in planners:
        for smooth in (False, True):
            runs, failed = [], ""
            for _ in range(args.repeats):
                legs = [plan_leg("approach", Problem(approach.context(), approach.start, approach.goal,
                                                     args.time_limit, args.seed), planner, smooth=smooth),
                        plan_leg("retreat", Problem(retreat.context().replace(speed_scale=retreat_scale),
                                                    retreat.start, retreat.goal, args.time_limit, args.seed),
                                 planner, smooth=smooth)]
                if not all(leg.success for leg in legs):
                    failed = "; ".join(leg.message for leg in legs if not leg.success)
                    break
                runs.append((legs, LegsCycle.of(legs, fixed)))
            if failed:
                print(f"{planner:18s} {'yes' if smooth else 'no':8s} failed: {failed}")
                continue
            totals = [c.total_s for _, c in runs]
            legs, c = runs[int(np.argsort(totals)[(len(totals) - 1) // 2])]  # the median run (its legs are plotted)
            approach_s, retreat_s = (float(np.median([r[0][k].duration_s for r in runs])) for k in (0, 1))
            planning_s, trajectory_s = (float(np.median([getattr(r[1], f) for r in runs]))
                                        for f in ("planning_s", "trajectory_compute_s"))
            verdict = cycle_verdict(min(totals), max(totals), budget, runs=len(totals))
            print(f"{planner:18s} {'yes' if smooth else 'no':8s} {approach_s:12.3f} {retreat_s:11.3f} {fixed:12.2f} "
                  f"{planning_s:12.3f} {trajectory_s:14.3f} {float(np.median(totals)):9.2f} "
                  f"{f'{min(totals):.2f}-{max(totals):.2f}':>11s} {verdict:>9s} {100 * c.compute_share:5.0f} %")
            if args.plot_dir:
                from ..trajectory import plot_trajectory

                for leg in legs:
                    out = Path(args.plot_dir) / f"trajectory_{planner}_{leg.name}_{'smooth' if smooth else 'raw'}.png"
                    plot_trajectory(approach.robot, leg.trajectory, out)
    return 0


@shared_seed_expected
def cmd_harvest_row(args: argparse.Namespace) -> int:
    from ..harvest import (CYCLE_BUDGET_S, PAPER_FIELD_CYCLE_S, PAPER_FIELD_SUCCESS, ROW_ROBOT, CycleSettings,
                          generate_row, simulate_row)
    from ..harvest._figures import draw_breakdown, draw_pick_cycle, draw_row
    from ..planners import planner_entry
    from ..planners._options import build_options
    from .._robot import load_robot

    options = parse_options(args.option)
    build_options(planner_entry(args.planner).options, args.planner, options)
    if args.out:
        writable_folder(args.out, "--out")
    settings = CycleSettings(planner=args.planner, options=options, time_limit_s=args.time_limit, seed=args.seed,
                             smooth=args.smooth, chain_fruits=args.chain, pipeline=args.pipeline,
                             ik_choice=args.ik_choice, carry_scale=args.carry_scale)
    if args.all_options:
        from ..harvest import all_options

        settings = all_options(settings)
    if args.speed_sweep and args.seeds is None:
        raise HarvestBenchError("--speed-sweep: give the rows with --seeds (e.g. --seeds 0-9)")
    camera_flags = [flag for flag, given in (("--camera-noise", args.camera_noise != [0.005]),
                                             ("--camera-padding", args.camera_padding != [0.0]),
                                             ("--camera-dropout", args.camera_dropout != 0.0),
                                             ("--look-after-cut", args.look_after_cut)) if given]
    if camera_flags and not args.camera:
        raise HarvestBenchError(f"{', '.join(camera_flags)}: with --camera only (the row is otherwise known exactly)")
    if args.seeds is not None or args.waterfall:
        if args.view:
            raise HarvestBenchError("--view shows one row: leave out --seeds and --waterfall (or view a row with --seed)")
        if args.camera and args.seeds is not None and not args.waterfall and not args.speed_sweep:
            return _harvest_camera_rows(args, settings)
        if args.camera:
            raise HarvestBenchError("--camera takes --seeds (a table over rows), not --waterfall or --speed-sweep")
        if args.leaves:
            raise HarvestBenchError("--leaves runs with one row, or with --camera (and --seeds)")
        return _harvest_rows(args, settings)
    row = generate_row(args.seed, length_m=args.length, fruit_zone_leaves=args.leaves)
    print(f"row seed {args.seed}: {args.length} m, {len(row.fruits)} fruits, {len(row.stops)} vehicle stops"
          f"{f', {args.leaves} more leaves a stem in the fruit zone' if args.leaves else ''}; "
          f"planner {args.planner}, {args.time_limit} s per leg")
    if args.camera:
        if args.view:
            raise HarvestBenchError("--view does not show a row planned on the camera's view yet: leave out --view")
        if len(args.camera_noise) > 1 or len(args.camera_padding) > 1:
            args.seeds = [args.seed]
            return _harvest_camera_rows(args, settings)
        return _harvest_row_seen(args, row, settings)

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
    medians = result.harvested_medians()
    if medians is not None:
        m = medians
        print(f"| per harvested fruit, medians: motion / cut+release / IK / planning and trajectory computation "
              f"(what the robot waits for) | {m['motion_s']:.1f} / {m['fixed_s']:.1f} / {m['ik_s']:.2f} / "
              f"{m['compute_s']:.2f} s | | |")
        print(f"| motion + cut+release alone (what a faster computer cannot shrink) | {m['motion_s'] + m['fixed_s']:.1f} s "
              f"| | {CYCLE_BUDGET_S:.0f} s |")
    from ..planners import OMPL_PLANNERS

    if args.planner in {p.name for p in OMPL_PLANNERS}:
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
        from ..viewer import row_content

        return serve(row_content(result), args)
    return 0


def _harvest_row_seen(args: argparse.Namespace, row, settings) -> int:
    """harvest-row --camera: the row planned on the vehicle camera's view, then moved in the true row."""
    import numpy as np

    from ..harvest import ROW_ROBOT, simulate_row
    from ..harvest._seen import check_in_truth, perceive_row, truth_table
    from ..perception import DepthNoise
    from .._robot import load_robot

    noise = DepthNoise(args.camera_noise[0], dropout=args.camera_dropout, seed=args.seed)
    seen = perceive_row(row, noise, padding_m=args.camera_padding[0], look_after_cut=args.look_after_cut)
    missed = len(seen.missed)
    print(f"the vehicle's camera at {plural(len(seen.views), 'stop')}: {len(seen.fruits)} of {len(row.fruits)} fruits detected "
          f"({missed} with fewer than {seen.settings['min_returns']} returns), {args.camera_noise[0] * 1000:g} mm depth "
          f"noise at 1 m, {args.camera_dropout:.0%} dropout, {args.camera_padding[0] * 1000:g} mm padding on what was seen"
          f"{', looking again after each cut' if args.look_after_cut else ''}",
          flush=True)
    robot = load_robot(ROW_ROBOT)
    result = simulate_row(robot, seen, settings)
    truths = check_in_truth(result, robot)
    table = truth_table(result, truths)
    cycle = {p.fruit: p.cycle_time_s for p in result.picks}
    table["cycle_time_s"] = [cycle.get(name) for name in table["fruit"]]
    for column in ("grasp_error_across_m", "grasp_error_along_m"):
        table[column.replace("_m", "_mm")] = (table.pop(column) * 1000).round(1)
    print(table.drop(columns=["true_first_contact"]).round(3).to_markdown(index=False))
    contacts = table[table["true_first_contact"] != ""]
    for name, contact in zip(contacts["fruit"], contacts["true_first_contact"]):
        print(f"  {name}: {contact}")
    outcome = table["true_outcome"].value_counts()
    harvested = [p for p in result.picks if next(t for t in truths if t.fruit == p.fruit).outcome == "harvested"]
    median = np.median([p.cycle_time_s for p in harvested]) if harvested else float("nan")
    print(f"\nin the true row: {outcome.get('harvested', 0)} of {len(row.fruits)} harvested (planned: "
          f"{sum(p.success for p in result.picks)}), {outcome.get('collides in truth', 0)} collide, "
          f"{outcome.get('grasp misses the fruit', 0)} grasps miss the fruit, {outcome.get('not detected', 0)} not detected; "
          f"median cycle of the truly harvested {median:.1f} s")
    if args.out:
        _write_tables(Path(args.out), {"fruits_seen.csv": table})
    return 0


def _write_tables(folder: Path, tables: dict) -> None:
    """Each {file name: DataFrame} as a CSV file in `folder` (made where missing), said on stdout."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, table in tables.items():
        table.to_csv(folder / name, index=False)
        print(f"wrote {folder / name}")


def _harvest_camera_rows(args: argparse.Namespace, settings) -> int:
    """harvest-row --camera over rows (--seeds), noises and paddings: the table of what sensing error costs."""
    from ..harvest import ROW_ROBOT
    from ..harvest._seen import camera_rows, camera_summary
    from .._robot import load_robot

    seeds = args.seeds
    print(f"rows {_seed_text(seeds)} ({args.length} m{f', {args.leaves} more leaves a stem' if args.leaves else ''}) "
          f"on the vehicle camera's view: noise {', '.join(f'{n * 1000:g}' for n in args.camera_noise)} mm at 1 m x "
          f"padding {', '.join(f'{p * 1000:g}' for p in args.camera_padding)} mm, planner {args.planner}"
          f"{', looking again after each cut' if args.look_after_cut else ''}", flush=True)
    progress = progress_printer("rows")
    rows = camera_rows(load_robot(ROW_ROBOT), seeds, args.length, args.camera_noise, args.camera_padding, settings,
                       args.leaves, args.camera_dropout, args.look_after_cut, progress)
    table = camera_summary(rows)
    print("| noise at 1 m [mm] | padding [mm] | fruits | detected | planned harvested | truly harvested | collide in "
          "truth (95 % interval) | grasps that miss | median cycle, truly harvested [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in table.itertuples():
        rate = "-" if r.planned_harvested == 0 else (f"{r.collide_in_truth} ({100 * r.collision_rate:.0f} %, "
                                                     f"{100 * r.collision_rate_low:.0f}-{100 * r.collision_rate_high:.0f} %)")
        print(f"| {1000 * r.noise_at_1m_m:g} | {1000 * r.padding_m:g} | {r.fruits} | {r.detected} | {r.planned_harvested} "
              f"| {r.truly_harvested} | {rate} | {r.grasps_missed} | "
              f"{'-' if r.median_cycle_s != r.median_cycle_s else f'{r.median_cycle_s:.1f}'} |")
    if args.out:
        _write_tables(Path(args.out), {"fruits_seen.csv": rows, "camera_summary.csv": table})
    return 0


def _seed_text(seeds: list[int]) -> str:
    """'0-4' for a run of seeds, else '0, 3, 5'."""
    if len(seeds) > 1 and seeds == list(range(seeds[0], seeds[-1] + 1)):
        return f"{seeds[0]}-{seeds[-1]}"
    return ", ".join(map(str, seeds))


def _harvest_rows(args: argparse.Namespace, settings) -> int:
    """harvest-row over several seeded rows (--seeds), or the option-by-option waterfall (--waterfall)."""
    from ..harvest import CYCLE_BUDGET_S, CYCLE_OPTIONS, ROW_ROBOT, simulate_rows, summarize_rows, waterfall
    from ..harvest._figures import draw_breakdown, draw_waterfall
    from ..harvest._rows import option_on, rows_table
    from .._robot import load_robot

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
                          lambda label: print(f"  {label}: done", file=sys.stderr, flush=True))
        print("| cycle | harvested / reachable | median cycle [s] | 90th percentile [s] | change of the median [s] |")
        print("|---|---|---|---|---|")
        for k, (label, summary) in enumerate(steps):
            change = "" if k == 0 else f"{summary.cycle_median_s - steps[k - 1][1].cycle_median_s:+.2f}"
            print(f"| {label} | {summary.harvested}/{summary.reachable} | {summary.cycle_median_s:.2f} | "
                  f"{summary.cycle_p90_s:.2f} | {change} |")
        if out is not None:
            print(f"wrote {draw_waterfall(steps, out / 'waterfall.png')}")
        return 0

    def progress(k, n, result):  # all of a row's fruits here; the summary below counts the reachable ones
        from ..harvest import HarvestOutcome

        s = result.summary()
        reachable = sum(p.outcome is not HarvestOutcome.UNREACHABLE for p in result.picks)
        print(f"  row {result.row.seed} ({k}/{n}): {s['harvested']}/{s['fruits']} fruits harvested "
              f"({s['harvested']}/{reachable} reachable), median cycle {s['cycle_time_median_s']:.1f} s",
              file=sys.stderr if not args.verbose else sys.stdout)

    results = simulate_rows(robot, seeds, args.length, settings, progress)
    summary = summarize_rows(results)
    print(rows_table(summary))
    print()
    print("mean parts of a harvested fruit's cycle: " + ", ".join(f"{name} {value:.2f} s"
                                                                 for name, value in summary.parts_s.items()))
    print("failures among the reachable fruits: " + ("; ".join(summary.failures) or "none"))
    if args.speed_sweep:
        from ..harvest._rows import speed_sweep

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
