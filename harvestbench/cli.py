"""The `harvestbench` command line."""

from __future__ import annotations

import argparse
import logging
import platform
import sys
from pathlib import Path

import numpy as np

from .errors import HarvestBenchError
from .resources import scenarios_dir

log = logging.getLogger("harvestbench.cli")


def _parse_configs(scenario, spec: str) -> tuple[list[np.ndarray], list[str]]:
    configs, labels = [], []
    for item in spec.split(";") if ";" in spec else spec.split(","):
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
    from .render import draw_scene
    from .scenario import load_scenario

    scenario = load_scenario(args.scenario)
    configs, labels = _parse_configs(scenario, args.config)
    checker = scenario.checker()
    for q, label in zip(configs, labels):
        print(f"{label}: {np.round(q, 4).tolist()}  -> {checker.explain(q)}")
    out = args.out or Path("reports") / f"{scenario.name}.png"
    attached = scenario.attached if not args.no_attached else None
    draw_scene(scenario.robot, scenario.scene, configs, out, attached=attached,
               title=f"{scenario.name}: {scenario.description}", labels=labels)
    print(f"wrote {out}")
    return 0


def cmd_check_speed(args: argparse.Namespace) -> int:
    from .collision.throughput import measure_throughput
    from .scenario import load_scenario

    scenario = load_scenario(args.scenario)
    checker = scenario.checker()
    stats = measure_throughput(checker, samples=args.samples, seed=args.seed)
    print(f"scenario {scenario.name}: robot {scenario.robot.name} ({scenario.robot.dof} DOF, "
          f"{len(scenario.robot.geometries)} collision shapes), {len(scenario.scene)} obstacles, "
          f"backend {checker.backend}")
    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(f"{stats['samples']} seeded random configurations (seed {args.seed})")
    print(f"  single state : {stats['states_per_s_single']:10.0f} states/s  ({stats['us_per_state_single']:.1f} us/state)")
    print(f"  batched      : {stats['states_per_s_batch']:10.0f} states/s")
    print(f"  invalid      : {100 * stats['collision_fraction']:.1f} % of the samples")
    return 0


def cmd_scenarios(args: argparse.Namespace) -> int:
    from .scenario import load_scenario

    for path in sorted(scenarios_dir().glob("*.yaml")):
        s = load_scenario(path)
        c = s.checker()
        print(f"{s.name:18s} {s.robot.name:12s} {s.robot.dof} DOF  {len(s.scene):3d} obstacles  "
              f"start {'valid' if c.is_valid(s.start) else 'INVALID'}  goal {'valid' if c.is_valid(s.goal) else 'INVALID'}"
              f"{'  carrying ' + s.attached.name if s.attached else ''}  - {s.description}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="harvestbench", description=__doc__)
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug messages")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("show", help="draw a scenario's scene and robot postures to a PNG")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--config", default="start,goal",
                   help="comma-separated configuration names: start, goal, home or the scenario's own")
    p.add_argument("--out", type=Path, help="PNG file (default reports/SCENARIO.png)")
    p.add_argument("--no-attached", action="store_true", help="do not draw the carried object")
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("check-speed", help="print the collision checker's throughput on a scenario")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--samples", type=int, default=5000, help="random configurations to check")
    p.add_argument("--seed", type=int, default=0, help="random seed")
    p.set_defaults(func=cmd_check_speed)

    p = sub.add_parser("scenarios", help="list the shipped scenarios")
    p.set_defaults(func=cmd_scenarios)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.INFO,
                        format="%(levelname)s %(name)s: %(message)s")
    try:
        return args.func(args)
    except HarvestBenchError as exc:
        print(f"harvestbench: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
