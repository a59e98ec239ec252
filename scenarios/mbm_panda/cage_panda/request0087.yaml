num_planning_attempts: 2
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.3229954381393654
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.5128705160841442
      - joint_name: panda_joint3
        position: -0.5330611904666139
      - position: -1.766440406752165
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.880762197911578
      - joint_name: panda_joint6
        position: 2.427505718741591
      - joint_name: panda_joint7
        position: -1.905856964053622
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]