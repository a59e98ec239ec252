num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - joint_name: panda_joint2
        position: -0.4545169621482373
      - joint_name: panda_joint3
        position: 2.50293768463387
      - joint_name: panda_joint4
        position: -1.744049000371873
      - joint_name: panda_joint5
        position: 2.869203045664735
      - position: 2.537333949041563
        joint_name: panda_joint6
      - position: -1.862624660122736
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood