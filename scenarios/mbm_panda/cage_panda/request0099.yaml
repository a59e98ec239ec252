num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.3181646979885508
      - position: 0.3838690207489687
        joint_name: panda_joint2
      - position: -0.3109306677564284
        joint_name: panda_joint3
      - position: -1.894475861862545
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.414546166753788
      - position: -2.045355265466972
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""