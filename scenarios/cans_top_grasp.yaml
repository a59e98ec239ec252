# A top-down grasp, the standard pick: the 6-DOF arm's gripper (the 60 x 60 x 150 mm end-effector box)
# points straight down 10 mm above the top of a standing can, among two rows of cans on a table.
# The goal posture is valid (10 mm of clearance); a checker that tests a cylinder as the capsule
# around it (a hemisphere of the can's radius above its flat top) would call it a collision. Used by
# the agreement tests of the fast backend, which sample postures around the goal on purpose.
# Units: metres, degrees for the postures.
name: cans_top_grasp
description: "6-DOF arm: a top-down grasp 10 mm above a standing can, among 14 cans on a table"
robot: rv_e2
joint_units: deg
start: [0, -30, 60, 0, 60, 0]
goal: [0, 0, 90, 0, 90, 0]          # tool straight down over can_4, its box 10 mm above the can's top
expected: {start_valid: true, goal_valid: true, solvable: true}
padding_m: 0.0
resolution: {angle_rad: 0.02, distance_m: 0.01}
assumptions:
  cans: "cans 66 mm in diameter and 120 mm tall (a 330 ml can is about 66 x 115 mm)"
obstacles:
  - {name: table, kind: construction, shape: box, size: [0.5, 0.7, 0.04], xyz: [0.33, 0.0, 0.205]}
  - {name: can_1, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.27, -0.225, 0.285]}
  - {name: can_2, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.27, -0.15, 0.285]}
  - {name: can_3, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.27, -0.075, 0.285]}
  - {name: can_4, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.27, 0.0, 0.285]}
  - {name: can_5, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.27, 0.075, 0.285]}
  - {name: can_6, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.27, 0.15, 0.285]}
  - {name: can_7, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.27, 0.225, 0.285]}
  - {name: can_8, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.36, -0.225, 0.285]}
  - {name: can_9, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.36, -0.15, 0.285]}
  - {name: can_10, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.36, -0.075, 0.285]}
  - {name: can_11, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.36, 0.0, 0.285]}
  - {name: can_12, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.36, 0.075, 0.285]}
  - {name: can_13, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.36, 0.15, 0.285]}
  - {name: can_14, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.36, 0.225, 0.285]}
