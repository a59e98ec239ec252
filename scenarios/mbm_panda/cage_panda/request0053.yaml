planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.03350676393341078
      - joint_name: panda_joint2
        position: 0.6183670946633978
      - joint_name: panda_joint3
        position: -0.1165321325938965
      - joint_name: panda_joint4
        position: -1.574495984446465
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 2.500682690278228
      - position: -2.095874826616445
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]