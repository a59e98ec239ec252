# The 7-DOF approach: from the transport (home) posture in the path to a pre-grasp posture in front
# of a cucumber that hangs behind a stem (stem_4), in a high-wire cucumber row.
# World frame: x along the rail, y across the path toward the crop row, z up from the rail.
# Units: metres and radians.
name: harvest_approach
description: "7-DOF approach from home to pre-grasp at a cucumber behind a stem"
robot: rv_e2_slide
# Planners keep 5 mm from every obstacle; paths are re-validated against the exact geometry.
padding_m: 0.005
resolution: {angle_rad: 0.01, distance_m: 0.005}
assumptions:
  row: "crop row (stem line) 0.60 m from the path centre; stems 0.4 m apart with +-4 cm jitter"
  vehicle: "vehicle body 1.4 x 0.7 m, top 0.78 m above the rail (20 mm below the carriage); crate on the far side of the slide"
  leaves: "thin boxes 4 mm thick; the fruit zone is de-leafed except three low leaves"
configurations:
  pregrasp: [0.1142, 0.941, 0.2506, 2.3077, -0.7178, -1.1096, 0.3707]
  grasp: [0.1261, 1.1509, 0.5278, 1.9111, -0.5294, -0.9395, 0.3325]
start: home
goal: pregrasp
expected: {start_valid: true, goal_valid: true, solvable: true, straight_line_valid: false}
obstacles:
  # heating pipes: the rail (45-51 mm diameter, 500 mm gauge)
  - {name: pipe_left, kind: pipe, shape: cylinder, radius: 0.025, length: 6, xyz: [0, -0.25, -0.025], rpy: [0, 1.5708, 0]}
  - {name: pipe_right, kind: pipe, shape: cylinder, radius: 0.025, length: 6, xyz: [0, 0.25, -0.025], rpy: [0, 1.5708, 0]}
  # the vehicle on the rail, its camera mast and the storage crate
  - {name: vehicle_body, kind: vehicle, shape: box, size: [1.4, 0.7, 0.73], xyz: [0, 0, 0.415]}
  - {name: camera_mast, kind: camera, shape: box, size: [0.05, 0.05, 1.2], xyz: [-0.65, -0.28, 1.395]}
  - {name: camera, kind: camera, shape: box, size: [0.1, 0.12, 0.08], xyz: [-0.62, -0.21, 1.9]}
  - {name: crate, kind: crate, shape: box, size: [0.4, 0.3, 0.2], xyz: [0.45, -0.17, 0.895]}
  # stems of the crop row, about 0.4 m apart, 12 mm diameter (assumption), 4 m high
  - {name: stem_1, kind: stem, shape: cylinder, radius: 0.006, length: 4, xyz: [-0.99, 0.624, 2]}
  - {name: stem_2, kind: stem, shape: cylinder, radius: 0.006, length: 4, xyz: [-0.578, 0.584, 2]}
  - {name: stem_3, kind: stem, shape: cylinder, radius: 0.006, length: 4, xyz: [-0.216, 0.622, 2]}
  - {name: stem_4, kind: stem, shape: cylinder, radius: 0.006, length: 4, xyz: [0.2, 0.6, 2]}
  - {name: stem_5, kind: stem, shape: cylinder, radius: 0.006, length: 4, xyz: [0.56, 0.619, 2]}
  - {name: stem_6, kind: stem, shape: cylinder, radius: 0.006, length: 4, xyz: [1.024, 0.598, 2]}
  - {name: stem_7, kind: stem, shape: cylinder, radius: 0.006, length: 4, xyz: [1.384, 0.587, 2]}
  # leaves 200-300 mm wide: a canopy above the de-leafed fruit zone, and a few left low
  - {name: leaf_1, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [-0.86, 0.564, 1.95], rpy: [-0.044, 0.35, -0.294]}
  - {name: leaf_2, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [-1.12, 0.564, 2.25], rpy: [0.043, 0.35, 0.005]}
  - {name: leaf_3, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [-0.448, 0.524, 1.95], rpy: [0.234, 0.35, 0.595]}
  - {name: leaf_4, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [-0.708, 0.524, 2.25], rpy: [0.391, 0.35, 0.147]}
  - {name: leaf_5, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [-0.086, 0.562, 1.95], rpy: [-0.272, 0.35, -0.342]}
  - {name: leaf_6, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [-0.346, 0.562, 2.25], rpy: [-0.365, 0.35, 0.135]}
  - {name: leaf_7, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [0.33, 0.54, 1.95], rpy: [0.012, 0.35, -0.557]}
  - {name: leaf_8, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [0.07, 0.54, 2.25], rpy: [0.334, 0.35, -0.041]}
  - {name: leaf_9, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [0.69, 0.559, 1.95], rpy: [0.011, 0.35, 0.155]}
  - {name: leaf_10, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [0.43, 0.559, 2.25], rpy: [-0.202, 0.35, -0.004]}
  - {name: leaf_11, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [1.154, 0.538, 1.95], rpy: [-0.246, 0.35, -0.586]}
  - {name: leaf_12, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [0.894, 0.538, 2.25], rpy: [-0.24, 0.35, 0.23]}
  - {name: leaf_13, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [1.514, 0.527, 1.95], rpy: [-0.397, 0.35, -0.157]}
  - {name: leaf_14, kind: leaf, shape: box, size: [0.25, 0.22, 0.004], xyz: [1.254, 0.527, 2.25], rpy: [-0.276, 0.35, 0.396]}
  - {name: leaf_15, kind: leaf, shape: box, size: [0.22, 0.2, 0.004], xyz: [-0.698, 0.484, 1.45], rpy: [0.5, 0.2, 0.3]}
  - {name: leaf_16, kind: leaf, shape: box, size: [0.22, 0.2, 0.004], xyz: [0.44, 0.519, 1.55], rpy: [0.5, 0.2, 0.3]}
  - {name: leaf_17, kind: leaf, shape: box, size: [0.22, 0.2, 0.004], xyz: [0.904, 0.498, 0.95], rpy: [0.5, 0.2, 0.3]}
  # fruits of neighbouring plants, 300 mm long, 42 mm diameter
  - {name: fruit_1, kind: fruit, shape: cylinder, radius: 0.021, length: 0.3, xyz: [-0.528, 0.634, 1.1]}
  - {name: fruit_2, kind: fruit, shape: cylinder, radius: 0.021, length: 0.3, xyz: [-0.266, 0.672, 0.8]}
  - {name: fruit_3, kind: fruit, shape: cylinder, radius: 0.021, length: 0.3, xyz: [0.62, 0.669, 1.3]}
  - {name: fruit_4, kind: fruit, shape: cylinder, radius: 0.021, length: 0.3, xyz: [0.964, 0.648, 0.7]}
  # the target cucumber, hanging 60 mm behind stem_4; the pre-grasp tool point is 120 mm in front of it
  - {name: fruit_target, kind: fruit, shape: cylinder, radius: 0.021, length: 0.3, xyz: [0.26, 0.66, 1.05]}
