max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.739994188157304
      - position: -0.5394192649399339
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.17516824015933
      - position: -2.022132691253745
        joint_name: panda_joint4
      - position: -2.869325889424616
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.427913793375311
      - position: -2.123629022984331
        joint_name: panda_joint7
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2