# The MotionBenchMaker-format benchmark of README "MotionBenchMaker-format problems (Panda)":
# harvestbench bench tests/data/mbm/spec.yaml --workers 2   (folders relative to this file)
name: mbm
families:
  - {type: moveit, dir: table, robot: panda, padding_m: 0}
  - {type: moveit, dir: shelf_cans, robot: panda, padding_m: 0}
  - {type: moveit, dir: cage, robot: panda, padding_m: 0}
planners: [rrt_connect, rrt_connect_native, bit_star, prm]
runs: 3
time_limit_s: 1.0
trajectory: false
