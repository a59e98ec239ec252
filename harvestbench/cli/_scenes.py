"""Scenes: draw one, view it (or a trial) in the browser, list the shipped ones."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .._errors import HarvestBenchError
from .._paths import FIGURE_SUFFIXES, writable_file
from .._resources import scenarios_dir
from ._args import OUTPUT_DIR, SECONDS, SEED, viewer_flags


def add_show(sub) -> None:
    p = sub.add_parser("show", help="draw a scenario's scene and robot postures to a PNG")
    p.add_argument("scenario", help="scenario file or shipped scenario name")
    p.add_argument("--config", default="start,goal",
                   help="comma-separated configuration names: start, goal, home or the scenario's own")
    p.add_argument("--out", type=Path, help="PNG (or .pdf / .svg) file (default: reports/runs/show/SCENARIO.png)")
    p.add_argument("--no-attached", action="store_true", help="do not draw the carried object")
    p.set_defaults(func=cmd_show)


def add_view(sub) -> None:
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
    viewer_flags(p)
    p.set_defaults(func=cmd_view)


def add_scenarios(sub) -> None:
    p = sub.add_parser("scenarios", help="list the shipped scenarios")
    p.set_defaults(func=cmd_scenarios)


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
    from .._render import draw_scene
    from .._scenario import load_scenario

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
    from ..viewer import content_of, export_gif, export_html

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
    return serve(content, args)


def serve(content, args: argparse.Namespace) -> int:
    """Serve `content` in the browser until Ctrl-C."""
    from ..viewer import Viewer

    viewer = Viewer(content, host=args.host, port=args.port, visual=getattr(args, "visual", False))
    if viewer.port != args.port:
        print(f"viewer: port {args.port} is taken; serving on {viewer.port} instead", flush=True)
    print(f"viewer: open {viewer.url} in a browser (over SSH: ssh -L {viewer.port}:localhost:{viewer.port} HOST); "
          "Ctrl-C stops it", flush=True)
    viewer.wait()
    return 0


def cmd_scenarios(args: argparse.Namespace) -> int:
    from .._scenario import load_scenario

    for path in sorted(scenarios_dir().glob("*.yaml")):
        s = load_scenario(path)
        c = s.checker()
        print(f"{s.name:18s} {s.robot.name:12s} {s.robot.dof} DOF  {len(s.scene):3d} obstacles  "
              f"start {'valid' if c.is_valid(s.start) else 'INVALID'}  goal {'valid' if c.is_valid(s.goal) else 'INVALID'}"
              f"{'  carrying ' + s.attached.name if s.attached else ''}  - {s.description}")
    return 0
