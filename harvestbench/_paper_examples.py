"""The paper's two examples, reproduced: Fig. 7 (2-DOF grid A*) and the 6-DOF A* run.

`figure7` regenerates the panels of Van Henten et al. (2003), Fig. 7, for `paper_2dof.yaml`:
(b) the configuration-space map with the configuration obstacles (a full scan of the 5-degree grid,
for the figure only), (c) the nodes the forward search evaluated, (d) the optimal path, (e) six
workspace snapshots of the motion, (f) the nodes the backward search evaluated.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._errors import InputError
from .planners import PlanResult, make_planner
from ._render import new_figure, save_figure
from ._scenario import Scenario, load_scenario

log = logging.getLogger(__name__)

#: Iterations the paper reports for its Fig. 7 example (forward and backward search).
PAPER_ITERATIONS = {"forward": 146, "backward": 117}


@dataclass(frozen=True)
class Figure7:
    """What `figure7` computed and wrote."""

    forward: PlanResult
    backward: PlanResult
    obstacle_map: np.ndarray          # (n1, n2) bool, True where the grid node is in collision
    axes_deg: tuple[np.ndarray, np.ndarray]
    files: list[Path]


def configuration_map(scenario: Scenario, resolution_deg: float = 5.0) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """Full scan of a 2-DOF scenario's grid: (n1, n2) bool map of collisions, and the two axes in degrees."""
    robot = scenario.robot
    if robot.dof != 2:
        raise InputError(f"configuration_map needs a 2-DOF robot, '{robot.name}' has {robot.dof}")
    context = scenario.context()
    checker = context.planning
    grid = make_planner("astar", context, resolution_deg=resolution_deg).grid
    axes = tuple(np.degrees(grid.lower[j] + np.arange(grid.shape[j]) * grid.step[j]) for j in range(2))
    Q = np.array([[a, b] for a in np.radians(axes[0]) for b in np.radians(axes[1])])
    occupied = ~checker.is_valid_batch(Q)
    return occupied.reshape(grid.shape), axes


def figure7(out_dir: str | Path, scenario: str | Path = "paper_2dof", resolution_deg: float = 5.0,
            time_limit_s: float = 60.0) -> Figure7:
    """Run forward and backward A* on the 2-DOF scenario and write the Fig. 7 panels as PNGs to `out_dir`."""
    s = load_scenario(scenario)
    results = {}
    for direction in ("forward", "backward"):
        planner = make_planner("astar", s.context(), resolution_deg=resolution_deg, direction=direction)
        results[direction] = planner.plan(s.start, s.goal, time_limit_s=time_limit_s)
    occupied, axes = configuration_map(s, resolution_deg)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    start, goal = np.degrees(s.start), np.degrees(s.goal)
    step = resolution_deg

    def cspace(ax, title):
        extent = (axes[0][0] - step / 2, axes[0][-1] + step / 2, axes[1][0] - step / 2, axes[1][-1] + step / 2)
        ax.imshow(occupied.T, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.6,
                  interpolation="nearest", aspect="auto")
        ax.plot(*start, "o", color="#1f77b4", ms=8, label="start S")
        ax.plot(*goal, "*", color="#d62728", ms=12, label="goal G")
        ax.set_xlabel(f"{s.robot.joint_names[0]} [deg]")
        ax.set_ylabel(f"{s.robot.joint_names[1]} [deg]")
        ax.set_title(title)

    def nodes(ax, result, colour):
        expanded = np.degrees(result.details.get("expanded", np.empty((0, 2))))
        rejected = np.degrees(result.details.get("rejected", np.empty((0, 2))))
        ax.plot(expanded[:, 0], expanded[:, 1], ".", color=colour, ms=4,
                label=f"expanded ({result.iterations} iterations)")
        if len(rejected):
            ax.plot(rejected[:, 0], rejected[:, 1], "x", color="#ff7f0e", ms=4, label="rejected (collide)")

    def path(ax, result):
        p = np.degrees(result.path)
        ax.plot(p[:, 0], p[:, 1], "-", color="#2ca02c", lw=2, label=f"path (length {result.path_length:.2f} rad)")

    panels = {
        "fig7b_cspace.png": ("(b) configuration space, C-obstacles in grey", lambda ax: None),
        "fig7c_forward_nodes.png": ("(c) nodes evaluated by forward A*",
                                    lambda ax: nodes(ax, results["forward"], "#1f77b4")),
        "fig7d_path.png": ("(d) the optimal grid path", lambda ax: path(ax, results["forward"])),
        "fig7f_backward_nodes.png": ("(f) nodes evaluated by backward A*",
                                     lambda ax: nodes(ax, results["backward"], "#9467bd")),
    }
    files = []
    combined = new_figure(figsize=(22, 5.5))
    grid_axes = combined.subplots(1, 4)
    for ax_c, (name, (title, draw)) in zip(grid_axes, panels.items()):
        fig = new_figure(figsize=(6, 5.5))
        ax = fig.subplots()
        for a in (ax, ax_c):
            cspace(a, title)
            draw(a)
            a.legend(loc="upper left", fontsize=7, framealpha=0.85)
        files.append(save_figure(fig, out / name, dpi=100))
    files.append(save_figure(combined, out / "fig7_cspace_panels.png", dpi=80))
    files.append(_snapshots(s, results["forward"], out / "fig7e_snapshots.png"))
    log.info("figure 7 written to %s", out)
    return Figure7(results["forward"], results["backward"], occupied, axes, files)


def _snapshots(s: Scenario, result: PlanResult, path: Path, count: int = 6) -> Path:
    """(e) six top-view snapshots of the arm along the path."""
    from matplotlib.patches import Polygon
    from scipy.spatial import ConvexHull

    from ._render import KIND_COLOURS, ROBOT_COLOUR, shape_mesh

    picks = np.linspace(0, len(result.path) - 1, count).round().astype(int)
    fig = new_figure(figsize=(3.2 * count, 4.3))
    axes = fig.subplots(1, count)
    for k, (ax, i) in enumerate(zip(axes, picks)):
        for o in s.scene:
            v, _ = shape_mesh(o.shape, o.pose)
            ax.add_patch(Polygon(v[ConvexHull(v[:, :2]).vertices, :2], color=KIND_COLOURS[o.kind], alpha=0.8))
        poses, tcp = s.robot.collision_poses(result.path[i])
        for g, T in zip(s.robot.geometries, poses):
            v, _ = shape_mesh(g.shape, T)
            ax.add_patch(Polygon(v[ConvexHull(v[:, :2]).vertices, :2], color=ROBOT_COLOUR, alpha=0.85))
        ax.plot(*s.robot.tcp_pose(s.goal)[:2, 3], "*", color="#d62728", ms=10)
        ax.set_xlim(-0.5, 1.0)
        ax.set_ylim(-0.5, 1.0)
        ax.set_aspect("equal")
        ax.set_title(f"({k + 1}) waypoint {i}/{len(result.path) - 1}", fontsize=9)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("x [m]", fontsize=8)
        if k == 0:
            ax.set_ylabel("y [m]", fontsize=8)
        ax.grid(alpha=0.3)
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], marker="s", ls="", color=KIND_COLOURS[kind], label=f"{kind}s (seen from above)")
               for kind in sorted({o.kind for o in s.scene})]
    handles += [Line2D([], [], color=ROBOT_COLOUR, lw=6, label="arm (two links)"),
                Line2D([], [], marker="*", ls="", color="#d62728", ms=10, label="cucumber (the goal's tool point)")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle("(e) workspace snapshots along the forward A* path (top view)")
    return save_figure(fig, path, rect=(0, 0.13, 1, 0.95))


def example2(time_limit_s: float = 10.0, resolution_deg: float = 5.0, direction: str = "forward") -> PlanResult:
    """Grid A* on the paper's 6-DOF example (`paper_6dof.yaml`) within a time budget."""
    return example2_variants(time_limit_s, resolution_deg, direction)[0][1]


#: The A* runs of `example2_variants`: label, planner, options (those beyond the paper marked so).
EXAMPLE2_VARIANTS = (
    ("paper's A* (Python reference)", "astar", {}),
    ("paper's A* (compiled)", "astar_native", {}),
    ("beyond the paper: Manhattan heuristic", "astar_native", {"heuristic": "manhattan"}),
    ("beyond the paper: weighted A*, w = 2", "astar_native", {"weight": 2.0}),
    ("beyond the paper: bidirectional, Manhattan", "astar_native", {"bidirectional": True, "heuristic": "manhattan"}),
)


def example2_variants(time_limit_s: float = 10.0, resolution_deg: float = 5.0, direction: str = "forward",
                      variants=EXAMPLE2_VARIANTS) -> list[tuple[str, PlanResult]]:
    """The paper's 6-DOF example with the paper's A* (Python and compiled) and with the options beyond
    it, each within `time_limit_s`: [(label, result)]."""
    s = load_scenario("paper_6dof")
    context = s.context()
    out = []
    for label, name, options in variants:
        planner = make_planner(name, context, resolution_deg=resolution_deg, direction=direction, record_nodes=False,
                               **options)
        out.append((label, planner.plan(s.start, s.goal, time_limit_s=time_limit_s)))
    return out
