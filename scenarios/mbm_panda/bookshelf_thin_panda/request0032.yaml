max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.94099788116554
      - joint_name: panda_joint2
        position: 0.58134816675506
      - joint_name: panda_joint3
        position: -1.034727419736613
      - joint_name: panda_joint4
        position: -2.062208794613375
      - position: -2.496298605274683
        joint_name: panda_joint5
      - position: 2.449073570212811
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.8018229630281992
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
group_name: panda_arm