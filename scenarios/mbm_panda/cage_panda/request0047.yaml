num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - joint_name: panda_joint2
        position: -0.5823479440352709
      - joint_name: panda_joint3
        position: 2.768511061220742
      - position: -1.474194751928988
        joint_name: panda_joint4
      - position: 2.864491851734027
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.647616417072281
      - joint_name: panda_joint7
        position: -1.915951860689145
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60