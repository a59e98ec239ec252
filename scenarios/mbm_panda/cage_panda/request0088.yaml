max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.08038294080576874
      - joint_name: panda_joint2
        position: 0.6503284106672579
      - position: -0.351138217823155
        joint_name: panda_joint3
      - position: -1.417800279827442
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.631507508452641
        joint_name: panda_joint6
      - position: -1.935128026352075
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
allowed_planning_time: 60