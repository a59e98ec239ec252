"""Figures of the harvest task: one pick cycle in snapshots, and a row coloured by outcome."""

from __future__ import annotations

from pathlib import Path


from .._render import draw_snapshots, new_figure, save_figure
from .._robot import Robot
from ._cycle import PickResult, RowResult, holding_links
from ._row import GreenhouseRow

OUTCOME_COLOURS = {"harvested": "#2ca02c", "unreachable": "#7f7f7f", "colliding": "#d62728",
                   "planning_failed": "#ff7f0e", "trajectory_failed": "#9467bd", "no_drop_pose": "#8c564b"}


def draw_pick_cycle(robot: Robot, row: GreenhouseRow, pick: PickResult, stop: int, out: str | Path) -> Path:
    """Snapshots of a harvested fruit's cycle: home, pre-grasp, grasp, at the crate (with the fruit), home."""
    placed = robot.with_base_pose(row.vehicle_pose(stop))
    fruit = next(f.fruit for f in row.fruits if f.fruit.name == pick.fruit)
    held = fruit.held(holding_links(placed))
    c = pick.configurations
    retreat = next((leg for leg in pick.legs if leg.name == "retreat"), None)
    mid = retreat.trajectory.sample(retreat.duration_s / 2)[0] if retreat and retreat.trajectory else c["drop"]
    configs = [c["home"], c["pregrasp"], c["grasp"], mid, c["drop"]]
    labels = ["home", "pre-grasp", "grasp and cut", "retreat with the fruit", "over the crate"]
    attached = [None, None, None, held, held]
    scene = row.scene_at(stop, without=(fruit.name,))
    target = next(o for o in row.scene_at(stop) if o.name == fruit.name)
    return draw_snapshots(placed, scene, configs, labels, out, attached,
                          title=f"pick cycle of {pick.fruit} ({pick.category}): {pick.cycle_time_s:.1f} s",
                          target=target)


def draw_row(result: RowResult, out: str | Path) -> Path:
    """Top view of the row: stems, leaves, vehicle stops, each fruit coloured by its outcome."""
    from matplotlib.lines import Line2D

    row = result.row
    fig = new_figure(figsize=(max(8.0, 2.6 * row.length_m), 7.5))
    side, top = fig.subplots(2, 1, sharex=True)
    for o in row.crop:
        x, y, z = o.pose[:3, 3]
        if o.kind == "stem":
            top.plot(x, y, "o", color="#3a7d2c", ms=4)
            side.plot([x, x], [0, 2.6], "-", color="#3a7d2c", lw=1)
        elif o.kind == "leaf":
            top.plot(x, y, "s", color="#7cc464", ms=7, alpha=0.4)
    outcome = {p.fruit: p.outcome for p in result.picks}
    for item in row.fruits:
        f = item.fruit
        colour = OUTCOME_COLOURS.get(outcome.get(f.name, ""), "#000000")
        top.plot(*f.centre[:2], "o", color=colour, ms=9, mec="k")
        side.plot([f.peduncle[0]] * 2, [f.peduncle[2], f.peduncle[2] - f.length], "-", color=colour, lw=5)
        side.annotate(f"{f.name}\n{item.category}", (f.peduncle[0], f.peduncle[2] + 0.04), fontsize=7, ha="center")
    for x in row.stops:
        top.plot([x - 0.5, x + 0.5], [0.15, 0.15], "-", color="#4f6d8f", lw=6, alpha=0.35)
        top.plot(x, 0.15, "|", color="#4f6d8f", ms=14)
    top.set_ylabel("y toward the crop [m]")
    top.set_xlabel("x along the rail [m] (bars: slide reach at each vehicle stop)")
    top.set_ylim(-0.1, 1.5)
    side.set_ylabel("height above the rail [m]")
    side.set_ylim(0, 2.8)
    s = result.summary()
    side.set_title(f"row seed {row.seed}: {s['harvested']}/{s['fruits']} harvested "
                   f"({100 * s['success_rate']:.0f} %), median cycle {s['cycle_time_median_s']:.1f} s")
    handles = [Line2D([], [], marker="o", ls="", color=c, mec="k", label=k) for k, c in OUTCOME_COLOURS.items()]
    top.legend(handles=handles, loc="upper right", fontsize=7, ncol=3)
    for ax in (side, top):
        ax.grid(alpha=0.3)
    return save_figure(fig, out)
