group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.666567444397347
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.553767644635455
      - position: -1.945390938636786
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.02237956705752
      - position: 2.897299904320637
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.767062518693401
      - position: 2.68314684558915
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]