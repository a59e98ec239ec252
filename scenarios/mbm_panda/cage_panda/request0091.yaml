workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1554078540850661
      - position: 0.6631164621159437
        joint_name: panda_joint2
      - position: 0.05032464538410318
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.516851537605138
      - joint_name: panda_joint5
        position: 2.897299779736983
      - joint_name: panda_joint6
        position: 2.522820447915512
      - joint_name: panda_joint7
        position: -2.1813981620964
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]