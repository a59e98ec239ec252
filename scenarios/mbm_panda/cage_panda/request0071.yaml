num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.5486451100665417
      - position: 0.79038569941342
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.5134560848449647
      - joint_name: panda_joint4
        position: -1.249972174414511
      - joint_name: panda_joint5
        position: -2.897241106247376
      - position: 2.768237967057266
        joint_name: panda_joint6
      - position: -2.22785362437695
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm