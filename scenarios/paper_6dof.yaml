# The paper's second example: the 6-DOF RV-E2 among vertical posts (stems), reaching a cucumber that
# hangs behind a stem. From a posture in front of the left gap the arm must turn about its vertical
# axis and tilt back to pass stem_2, then reach forward through the right gap while the wrist turns.
# World frame: arm base at the origin, x along the row, y toward the stems, z up. Units: m, deg.
name: paper_6dof
description: "6-DOF arm among vertical posts to a cucumber behind a stem (paper example 2)"
robot: rv_e2
joint_units: deg
start: [143.7, -20.9, 134.0, -106.0, 57.0, 117.9]   # tool at (-0.15, 0.30, 0.45) m, pointing at the row
goal: [66.8, -4.1, 131.5, -35.2, -43.1, 27.2]       # tool at (0.09, 0.40, 0.40) m, in front of the fruit
expected: {start_valid: true, goal_valid: true, solvable: true, straight_line_valid: false}
# Planners keep 5 mm from every obstacle; paths are re-validated against the exact geometry.
padding_m: 0.005
resolution: {angle_rad: 0.02, distance_m: 0.01}
assumptions:
  posts: "three stems 16 mm diameter, 0.30 m apart, 0.42 m in front of the arm base (the paper gives no dimensions)"
obstacles:
  - {name: stem_1, kind: stem, shape: cylinder, radius: 0.008, length: 2.0, xyz: [-0.30, 0.42, 1.0]}
  - {name: stem_2, kind: stem, shape: cylinder, radius: 0.008, length: 2.0, xyz: [0.0, 0.42, 1.0]}
  - {name: stem_3, kind: stem, shape: cylinder, radius: 0.008, length: 2.0, xyz: [0.30, 0.42, 1.0]}
  - {name: fruit_target, kind: fruit, shape: cylinder, radius: 0.021, length: 0.30, xyz: [0.09, 0.50, 0.28]}
