goal_constraints:
  - joint_constraints:
      - position: -2.259642874892481
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.09316493259313
      - position: 2.499526095192954
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.945918162656168
      - joint_name: panda_joint5
        position: -2.8973
      - position: 1.90811339471981
        joint_name: panda_joint6
      - position: 1.284628865751186
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
group_name: panda_arm
max_velocity_scaling_factor: 0