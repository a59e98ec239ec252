max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.1021952992881264
        joint_name: panda_joint1
      - position: 1.753420784192748
        joint_name: panda_joint2
      - position: 0.09492027841415518
        joint_name: panda_joint3
      - position: -0.9619020853876104
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.88314741777299
      - joint_name: panda_joint6
        position: 1.957815870086679
      - joint_name: panda_joint7
        position: 0.5948212216609566
group_name: panda_arm