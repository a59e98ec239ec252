"""MoveIt problems in and out, and their check."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from .._paths import writable_file, writable_folder
from .._limits import MAX_PADDING_M
from ._args import COUNT, OUTPUT_DIR, SEED, number


def add_import_moveit(sub) -> None:
    p = sub.add_parser("import-moveit", help="a MoveIt planning scene and motion plan request -> a scenario file")
    p.add_argument("scene", type=Path, help="moveit_msgs/PlanningScene YAML (e.g. MotionBenchMaker's sceneNNNN.yaml)")
    p.add_argument("request", type=Path, help="moveit_msgs/MotionPlanRequest YAML with a joint goal")
    p.add_argument("-o", "--out", type=Path, required=True, help="scenario file to write (.yaml)")
    p.add_argument("--robot", default="panda", help="robot the joints are matched to by name (default: panda)")
    p.add_argument("--padding", type=number(float, 0.0, MAX_PADDING_M, what="a padding in metres in [0, 0.5]"),
                   default=0.0, help="the scenario's padding_m [m] (default: 0, MoveIt's)")
    p.set_defaults(func=cmd_import_moveit)


def add_check_moveit(sub) -> None:
    p = sub.add_parser("check-moveit", help="folders of MoveIt problems: imports, start and goal validity per backend, "
                                             "agreement near the goals")
    p.add_argument("folders", nargs="+", type=Path, help="folders of sceneNNNN.yaml / requestNNNN.yaml")
    p.add_argument("--robot", default="panda", help="robot the joints are matched to by name (default: panda)")
    p.add_argument("--padding", type=number(float, 0.0, MAX_PADDING_M, what="a padding in metres in [0, 0.5]"),
                   default=0.0, help="obstacle padding [m] (default: 0, as MoveIt)")
    p.add_argument("--samples", type=COUNT, default=100, help="samples around each goal (default: 100)")
    p.add_argument("--seed", type=SEED, default=0, help="random seed (default: 0)")
    p.set_defaults(func=cmd_check_moveit)


def add_export_moveit(sub) -> None:
    p = sub.add_parser("export-moveit", help="a scenario -> a MoveIt planning scene and motion plan request")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("-o", "--out", type=Path, default=OUTPUT_DIR / "moveit", help="folder for sceneNNNN.yaml and "
                   "requestNNNN.yaml")
    p.add_argument("--number", type=COUNT, default=1, help="the NNNN of the file names (default: 1)")
    p.add_argument("--no-attached", action="store_true", help="leave out the carried object (MoveIt would need "
                   "the link it is attached to)")
    p.set_defaults(func=cmd_export_moveit)


def cmd_import_moveit(args: argparse.Namespace) -> int:
    from .._moveit import describe_problems, import_moveit, save_scenario
    from .._robot import load_robot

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
    from .._moveit import write_moveit
    from .._scenario import load_scenario

    scenario = load_scenario(args.scenario)
    if args.no_attached and scenario.attached is not None:
        print(f"not exported: the carried object '{scenario.attached.name}'")
        scenario = dataclasses.replace(scenario, attached=None)
    for path in write_moveit(scenario, writable_folder(args.out, "-o/--out"), args.number):
        print(f"wrote {path}")
    return 0


def cmd_check_moveit(args: argparse.Namespace) -> int:
    from ..benchmark._moveit_check import check_moveit_folder, format_moveit_checks
    from .._robot import load_robot

    robot = load_robot(args.robot)
    print(f"robot {robot.name}: starts and goals on python-fcl (the reference) and the fast backend; "
          f"{args.samples} seeded samples (seed {args.seed}) normal around each goal")
    rows = [check_moveit_folder(folder, robot, args.samples, args.seed, args.padding) for folder in args.folders]
    print(format_moveit_checks(rows))
    return 1 if any(r["misses"] or r["valid_reference"] < r["postures"] for r in rows) else 0
