start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.01571318910334123
      - joint_name: panda_joint2
        position: 0.6182280410597408
      - position: -0.2956072573923025
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.502304166506242
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.576822405021522
        joint_name: panda_joint6
      - position: -1.98136409529613
        joint_name: panda_joint7
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60