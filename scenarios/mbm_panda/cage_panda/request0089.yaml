allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.1639277386110956
        joint_name: panda_joint1
      - position: 0.6591450305452674
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.05850730352205749
      - position: -1.508515940344387
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 2.537675026201556
      - joint_name: panda_joint7
        position: -2.190591579409958
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]