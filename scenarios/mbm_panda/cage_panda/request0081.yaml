group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.29517517086085
      - position: -0.5780517951270165
        joint_name: panda_joint2
      - position: 2.462870461169971
        joint_name: panda_joint3
      - position: -1.920537638827539
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.370431634715405
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.170922170486642
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]