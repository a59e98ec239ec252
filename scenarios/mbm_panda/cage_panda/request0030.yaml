num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.728671838125536
      - position: -0.667821383192278
        joint_name: panda_joint2
      - position: -2.8973
        joint_name: panda_joint3
      - position: -1.404680885731348
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.879284230961322
      - position: 2.659555215998069
        joint_name: panda_joint6
      - position: -2.281738424537
        joint_name: panda_joint7