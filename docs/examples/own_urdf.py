"""Load your own robot: a URDF with primitive collision shapes, plus an optional config.yaml."""

import tempfile
from pathlib import Path

import numpy as np

import harvestbench as hb

URDF = """\
<robot name="picker3">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.04" length="0.4"/></geometry></collision></link>
  <link name="lower"><collision><origin xyz="0 0 0.15"/><geometry><box size="0.05 0.05 0.3"/></geometry></collision></link>
  <link name="hand"><collision><geometry><sphere radius="0.04"/></geometry></collision></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-3.0" upper="3.0" velocity="2.0" effort="10"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" velocity="2.0" effort="10"/></joint>
  <joint name="wrist" type="revolute"><parent link="lower"/><child link="hand"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" velocity="3.0" effort="10"/></joint>
</robot>
"""
CONFIG = """\
name: picker3
urdf: picker3.urdf
tcp_frame: hand
home: [0.0, 0.5, 0.5]
acceleration: {yaw: 4.0, elbow: 4.0, wrist: 6.0}
assumptions: {everything: "a made-up example robot"}
"""

with tempfile.TemporaryDirectory() as folder:
    (Path(folder) / "picker3.urdf").write_text(URDF)
    (Path(folder) / "config.yaml").write_text(CONFIG)
    robot = hb.load_robot(folder)
print(robot, robot.joint_names, "tool at", np.round(robot.tcp_pose(robot.home)[:3, 3], 3))

scene = hb.Scene([hb.Obstacle("post", "post", hb.Box((0.05, 0.05, 1.0)), hb.pose([0.35, 0.0, 0.5]))])
context = hb.PlanningContext(robot, scene)
start, goal = robot.home, np.array([2.5, 0.5, 0.5])
result = hb.make_planner("rrt_connect", context).plan(start, goal, time_limit_s=5.0, seed=1)
print(result.status.value, len(result.path), "waypoints, re-validated:", result.revalidated)
astar = hb.make_planner("astar", context, resolution_deg=10.0).plan(start, goal, time_limit_s=20.0)
print("grid A*:", astar.status.value, astar.iterations, "iterations")
assert result.success and astar.success
