start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.675916114356116
        joint_name: panda_joint1
      - position: -0.4300687165107188
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.45356019868451
      - joint_name: panda_joint4
        position: -1.740236101478524
      - joint_name: panda_joint5
        position: 2.880725593984795
      - joint_name: panda_joint6
        position: 2.58336015533799
      - position: -1.862705679593117
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0