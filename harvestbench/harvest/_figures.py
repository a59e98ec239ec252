"""Figures of the harvest task: one pick cycle in snapshots, and a row coloured by outcome."""

from __future__ import annotations

from pathlib import Path


from .._render import draw_snapshots, new_figure, save_figure
from .._robot import Robot
from ._cycle import CYCLE_BUDGET_S, PickResult, RowResult, holding_links
from ._problem import HarvestOutcome
from ._row import GreenhouseRow
from ._rows import RowsSummary, cycle_parts

#: the colour of each outcome a pick can end with (keys: `HarvestOutcome`, equal to their words)
OUTCOME_COLOURS = {HarvestOutcome.HARVESTED: "#2ca02c", HarvestOutcome.UNREACHABLE: "#7f7f7f",
                   HarvestOutcome.COLLIDING: "#d62728", HarvestOutcome.PLANNING_FAILED: "#ff7f0e",
                   HarvestOutcome.TRAJECTORY_FAILED: "#9467bd", HarvestOutcome.NO_DROP_POSE: "#8c564b"}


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


def draw_breakdown(results: list[RowResult], out: str | Path) -> Path:
    """A stacked bar per harvested fruit (rows side by side): the motion of each leg, cut and release,
    exposed IK and exposed computation, against the 10 s requirement."""
    picks = [(r.row.seed, p) for r in results for p in r.picks if p.success]
    parts = [cycle_parts(p) for _, p in picks]
    names = list(dict.fromkeys(name for part in parts for name in part))
    colours = dict(zip(names, ["#1f77b4", "#aec7e8", "#ff7f0e", "#ffbb78", "#2ca02c", "#98df8a", "#d62728",
                               "#9467bd", "#8c564b"]))
    fig = new_figure(figsize=(max(8.0, 0.32 * len(picks) + 3), 5.0))
    ax = fig.add_subplot(1, 1, 1)
    bottom = [0.0] * len(picks)
    for name in names:
        values = [part.get(name, 0.0) for part in parts]
        ax.bar(range(len(picks)), values, bottom=bottom, color=colours.get(name, "#7f7f7f"), label=name, width=0.8)
        bottom = [b + v for b, v in zip(bottom, values)]
    ax.axhline(CYCLE_BUDGET_S, color="black", ls="--", lw=1)
    ax.text(len(picks) - 0.5, CYCLE_BUDGET_S, f"{CYCLE_BUDGET_S:g} s requirement", ha="right", va="bottom", fontsize=8)
    ax.set_xticks(range(len(picks)), [f"{seed}:{p.fruit.split('_')[-1]}" for seed, p in picks], rotation=90, fontsize=7)
    ax.set_xlabel("harvested fruit (row seed : fruit)")
    ax.set_ylabel("cycle time [s]")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(alpha=0.3, axis="y")
    ax.set_title("where each harvested fruit's cycle goes")
    return save_figure(fig, out)


def draw_waterfall(steps: list[tuple[str, RowsSummary]], out: str | Path) -> Path:
    """The median cycle per harvested fruit, option by option: a bar per step, each change drawn from
    the level before it (green: faster, red: slower)."""
    fig = new_figure(figsize=(1.6 * len(steps) + 2, 4.6))
    ax = fig.add_subplot(1, 1, 1)
    levels = [s.cycle_median_s for _, s in steps]
    for k, (label, summary) in enumerate(steps):
        if k == 0 or k == len(steps) - 1:
            ax.bar(k, levels[k], color="#4f6d8f", width=0.6)
        if k > 0:
            change = levels[k] - levels[k - 1]
            ax.bar(k, change, bottom=levels[k - 1], color="#d62728" if change > 0 else "#2ca02c", width=0.6)
            ax.text(k, max(levels[k], levels[k - 1]) + 0.15, f"{change:+.2f} s", ha="center", fontsize=8)
        ax.text(k, 0.3, f"{levels[k]:.1f} s\n{summary.harvested}/{summary.reachable}", ha="center", fontsize=8,
                color="white" if k in (0, len(steps) - 1) else "black")
    ax.axhline(CYCLE_BUDGET_S, color="black", ls="--", lw=1, label=f"{CYCLE_BUDGET_S:g} s requirement")
    ax.set_xticks(range(len(steps)), [label for label, _ in steps], rotation=20, fontsize=8)
    ax.set_ylabel("median cycle per harvested fruit [s]")
    ax.set_ylim(0, max(levels + [CYCLE_BUDGET_S]) * 1.15)
    ax.legend(fontsize=8)
    ax.set_title("from today's cycle to the time-aware one, option by option (harvested / reachable under the bars)")
    return save_figure(fig, out)
