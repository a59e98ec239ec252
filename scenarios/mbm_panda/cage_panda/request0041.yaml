group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.08088196427870481
        joint_name: panda_joint1
      - position: 0.4812537600293735
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.1499203970887273
      - position: -1.750720540323315
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.481879030315417
      - position: -2.241363779471852
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2