# A Panda reaching into a shelf of cans: four boards, two sides and a back (boxes) and 36 standing
# cans (cylinders) on the lower three boards, 43 obstacles. The goal puts the hand between the cans
# of the middle shelf, 6 cm inside its front edge (found with harvestbench.harvest.solve_ik; 71 mm of
# clearance). The scene for the fast backend's throughput target (at least 40 boxes and cylinders)
# and for planners on a standard manipulation problem, with example-robot-data's sphere-and-cylinder
# Panda (the primitive kernels' benchmark since issue 14; `robot: panda` gives the mesh model, whose
# fitted spheres and hulls cost about 11 us a state). Units: metres, radians.
name: panda_shelf
description: "Panda: from home into a shelf of 36 cans (43 boxes and cylinders)"
robot: panda_spheres
start: home
goal: [1.523, 1.4166, -2.0311, -2.2675, 2.5042, 2.2829, 2.6767]
expected: {start_valid: true, goal_valid: true, solvable: true}
padding_m: 0.005
resolution: {angle_rad: 0.02, distance_m: 0.01}
assumptions:
  shelf: "boards 36 cm deep and 90 cm wide, 30 cm apart, 72 cm in front of the robot's base (made up)"
  cans: "cans 66 mm in diameter and 120 mm tall"
obstacles:
  - {name: board_1, kind: construction, shape: box, size: [0.36, 0.9, 0.02], xyz: [0.72, 0.0, 0.11]}
  - {name: board_2, kind: construction, shape: box, size: [0.36, 0.9, 0.02], xyz: [0.72, 0.0, 0.41]}
  - {name: board_3, kind: construction, shape: box, size: [0.36, 0.9, 0.02], xyz: [0.72, 0.0, 0.71]}
  - {name: board_4, kind: construction, shape: box, size: [0.36, 0.9, 0.02], xyz: [0.72, 0.0, 1.01]}
  - {name: side_left, kind: construction, shape: box, size: [0.36, 0.02, 1.04], xyz: [0.72, 0.46, 0.52]}
  - {name: side_right, kind: construction, shape: box, size: [0.36, 0.02, 1.04], xyz: [0.72, -0.46, 0.52]}
  - {name: back, kind: construction, shape: box, size: [0.02, 0.94, 1.04], xyz: [0.91, 0.0, 0.52]}
  - {name: can_1, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.39, 0.18]}
  - {name: can_2, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.27, 0.18]}
  - {name: can_3, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.15, 0.18]}
  - {name: can_4, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.15, 0.18]}
  - {name: can_5, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.27, 0.18]}
  - {name: can_6, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.39, 0.18]}
  - {name: can_7, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.39, 0.18]}
  - {name: can_8, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.27, 0.18]}
  - {name: can_9, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.15, 0.18]}
  - {name: can_10, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.15, 0.18]}
  - {name: can_11, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.27, 0.18]}
  - {name: can_12, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.39, 0.18]}
  - {name: can_13, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.39, 0.48]}
  - {name: can_14, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.27, 0.48]}
  - {name: can_15, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.15, 0.48]}
  - {name: can_16, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.15, 0.48]}
  - {name: can_17, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.27, 0.48]}
  - {name: can_18, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.39, 0.48]}
  - {name: can_19, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.39, 0.48]}
  - {name: can_20, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.27, 0.48]}
  - {name: can_21, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.15, 0.48]}
  - {name: can_22, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.15, 0.48]}
  - {name: can_23, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.27, 0.48]}
  - {name: can_24, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.39, 0.48]}
  - {name: can_25, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.39, 0.78]}
  - {name: can_26, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.27, 0.78]}
  - {name: can_27, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, -0.15, 0.78]}
  - {name: can_28, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.15, 0.78]}
  - {name: can_29, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.27, 0.78]}
  - {name: can_30, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.77, 0.39, 0.78]}
  - {name: can_31, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.39, 0.78]}
  - {name: can_32, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.27, 0.78]}
  - {name: can_33, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, -0.15, 0.78]}
  - {name: can_34, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.15, 0.78]}
  - {name: can_35, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.27, 0.78]}
  - {name: can_36, kind: other, shape: cylinder, radius: 0.033, length: 0.12, xyz: [0.86, 0.39, 0.78]}
