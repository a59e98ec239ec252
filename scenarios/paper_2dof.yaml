# The paper's first example (Van Henten et al. 2003, Fig. 7): a planar arm with two revolute joints,
# seen from above, moves its tool point from the path to a cucumber hanging behind a stem.
# The stems have a square cross-section. The straight line from start to goal in configuration
# space collides; the goal lies in a narrow pocket between stems, which favours backward search.
# World frame: x along the path, y toward the crop row, z up; the arm moves in the plane z = 0.
name: paper_2dof
description: "2-DOF planar arm from the path to a cucumber behind a square stem (paper Fig. 7)"
robot: planar_2r
joint_units: deg
start: [20, -10]            # tool point on the path side of the row, at (0.86, 0.24) m
goal: [37.1, 71.7]          # tool point at the cucumber, (0.27, 0.68) m, behind stem_3
expected: {start_valid: true, goal_valid: true, solvable: true, straight_line_valid: false}
# Planners keep 5 mm from every obstacle; paths are re-validated against the exact geometry.
padding_m: 0.005
resolution: {angle_rad: 0.01, distance_m: 0.01}
assumptions:
  stems: "square stems 40 x 40 mm, 0.30 m apart in a row 0.55 m from the arm base (the paper gives no dimensions)"
  cucumber: "the target cucumber is the goal of the tool point, not an obstacle"
obstacles:
  - {name: stem_1, kind: stem, shape: box, size: [0.04, 0.04, 2.0], xyz: [-0.35, 0.55, 0]}
  - {name: stem_2, kind: stem, shape: box, size: [0.04, 0.04, 2.0], xyz: [-0.05, 0.55, 0]}
  - {name: stem_3, kind: stem, shape: box, size: [0.04, 0.04, 2.0], xyz: [0.25, 0.55, 0]}
  - {name: stem_4, kind: stem, shape: box, size: [0.04, 0.04, 2.0], xyz: [0.55, 0.55, 0]}
