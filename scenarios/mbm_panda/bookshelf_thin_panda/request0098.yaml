max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.122526188880232
      - position: 0.5995816013222425
        joint_name: panda_joint2
      - position: 1.384733377627534
        joint_name: panda_joint3
      - position: -2.046345907370913
        joint_name: panda_joint4
      - position: -0.06980366546995595
        joint_name: panda_joint5
      - position: 3.731802797651338
        joint_name: panda_joint6
      - position: -2.888833592370593
        joint_name: panda_joint7
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0