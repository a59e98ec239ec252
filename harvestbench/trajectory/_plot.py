"""Figure of a trajectory's joint positions and velocities against their limits (matplotlib, lazy)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._render import new_figure, save_figure
from .._robot import Robot
from ._trajectory import Trajectory


def plot_trajectory(robot: Robot, trajectory: Trajectory, out: str | Path, title: str = "") -> Path:
    """Two rows per joint column: position with its position limits, velocity with its (scaled) limit."""
    t = trajectory.times
    dof = robot.dof
    fig = new_figure(figsize=(2.6 * dof, 5.2))
    axes = fig.subplots(2, dof, sharex=True, squeeze=False)
    for j in range(dof):
        prismatic = robot.joint_types[j] == "prismatic"
        scale = 1.0 if prismatic else 180.0 / np.pi
        unit = "m" if prismatic else "deg"
        ax = axes[0, j]
        ax.plot(t, trajectory.positions[:, j] * scale, color="#1f77b4")
        for bound in (robot.lower[j], robot.upper[j]):
            ax.axhline(bound * scale, color="#d62728", ls="--", lw=0.8)
        ax.set_title(f"{robot.joint_names[j]} ({robot.joint_types[j]})", fontsize=9)
        ax.set_ylabel(f"position [{unit}]", fontsize=8)
        ax = axes[1, j]
        ax.plot(t, trajectory.velocities[:, j] * scale, color="#2ca02c")
        for bound in (-trajectory.velocity_limit[j], trajectory.velocity_limit[j]):
            ax.axhline(bound * scale, color="#d62728", ls="--", lw=0.8)
        ax.set_ylabel(f"velocity [{unit}/s]", fontsize=8)
        ax.set_xlabel("time [s]", fontsize=8)
        for a in axes[:, j]:
            a.tick_params(labelsize=7)
            a.grid(alpha=0.3)
    fig.suptitle(title or f"{trajectory.method}: {trajectory.duration:.2f} s, peak velocity "
                 f"{100 * trajectory.max_velocity_fraction:.0f} %, peak acceleration "
                 f"{100 * trajectory.max_acceleration_fraction:.0f} % of the limits (dashed: limits)")
    return save_figure(fig, out)
