start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.4576522876095763
      - position: 0.5139326330127124
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.4419325268144222
      - joint_name: panda_joint4
        position: -1.899540007439551
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 2.362385088204148
      - position: -2.398625523680076
        joint_name: panda_joint7
max_velocity_scaling_factor: 0