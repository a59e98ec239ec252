goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.736560611001445
      - joint_name: panda_joint2
        position: 0.3441127026909381
      - position: -0.7777379047950277
        joint_name: panda_joint3
      - position: -1.961119223645499
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 2.448093240332924
      - joint_name: panda_joint7
        position: -1.92337762655693
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]