planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.3817520390560184
      - joint_name: panda_joint2
        position: 0.6607335807107022
      - joint_name: panda_joint3
        position: -0.2273427720390599
      - position: -1.418693548768527
        joint_name: panda_joint4
      - position: 2.856126793885247
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.617192026779245
      - position: -1.958527936059563
        joint_name: panda_joint7
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0