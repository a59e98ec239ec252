# A goal that is enclosed: the planar arm's goal posture lies in a pocket closed off by two stems
# standing next to the arm base, at 0 and 90 degrees. Link 1 cannot pass either stem, whatever the
# elbow does, so no collision-free path joins start and goal. Complete planners must report
# "no solution"; sampling planners can only time out.
# World frame as in paper_2dof.yaml.
name: no_path
description: "2-DOF arm whose goal pocket is closed off by two stems: no path exists"
robot: planar_2r
joint_units: deg
start: [-60, 30]
goal: [45, 30]
expected: {start_valid: true, goal_valid: true, solvable: false}
# Planners keep 5 mm from every obstacle; paths are re-validated against the exact geometry.
padding_m: 0.005
resolution: {angle_rad: 0.01, distance_m: 0.01}
assumptions:
  stems: "square stems 40 x 40 mm, 0.25 m from the arm base"
obstacles:
  - {name: stem_east, kind: stem, shape: box, size: [0.04, 0.04, 2.0], xyz: [0.25, 0.0, 0]}
  - {name: stem_north, kind: stem, shape: box, size: [0.04, 0.04, 2.0], xyz: [0.0, 0.25, 0]}
