num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.88223059032428
      - position: -1.249321176977892
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.751802947806506
      - joint_name: panda_joint4
        position: -1.311753404616542
      - position: 2.70680797157723
        joint_name: panda_joint5
      - position: 1.973388615083224
        joint_name: panda_joint6
      - position: 1.3699748272374
        joint_name: panda_joint7
planner_id: BKPIECEGood