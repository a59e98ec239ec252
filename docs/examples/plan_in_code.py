"""Plan with your own scene built in code: no YAML, the shipped 6-DOF arm, two stems and a crate."""

import numpy as np

import harvestbench as hb

robot = hb.load_robot("rv_e2")
scene = hb.Scene([
    hb.Obstacle("stem_a", "stem", hb.Cylinder(0.008, 2.0), hb.pose([0.10, 0.40, 1.0])),
    hb.Obstacle("stem_b", "stem", hb.Cylinder(0.008, 2.0), hb.pose([-0.25, 0.40, 1.0])),
    hb.Obstacle("crate", "crate", hb.Box((0.30, 0.20, 0.15)), hb.pose([0.0, -0.35, 0.075])),
])
# one context for the problem: planners plan against the padded obstacles, shortcuts keep a further
# margin, and every path is re-validated on the exact geometry at 4x the resolution
context = hb.PlanningContext(robot, scene, resolution=hb.MotionResolution(angle_rad=0.02), padding_m=0.005)
start = np.radians([0, 0, 90, 0, 90, 0])
goal = np.radians([80, 20, 100, 0, 60, 0])
print("start valid:", context.planning.is_valid(start), "| goal valid:", context.planning.is_valid(goal))

# plan, then the steps after planning, in order: shortcut the path, make it a trajectory
solution = hb.solve(hb.Problem(context, start, goal, time_limit_s=5.0, seed=0), "rrt_connect",
                    [hb.Smooth(), hb.TimeParametrize()])
result, trajectory = solution.plan, solution.trajectory
print(result.status.value, f"{result.planning_time_s * 1000:.1f} ms,", len(result.path), "waypoints,",
      "re-validated" if result.revalidated else "NOT re-validated")
print(f"trajectory {trajectory.status.value}: {trajectory.duration:.2f} s, peak velocity "
      f"{100 * trajectory.max_velocity_fraction:.0f} % of the limit")
assert solution.success
