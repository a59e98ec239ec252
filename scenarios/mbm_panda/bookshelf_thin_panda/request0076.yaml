start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.599700742997006
      - position: 1.511613750324757
        joint_name: panda_joint2
      - position: -1.492496363643899
        joint_name: panda_joint3
      - position: -1.997762368234534
        joint_name: panda_joint4
      - position: -2.897299968070342
        joint_name: panda_joint5
      - position: 2.799764807362736
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.065223242039286
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2