max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.6707239032406863
      - position: 1.497745867954766
        joint_name: panda_joint2
      - position: -0.9735129810892572
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.734431795792809
      - position: -2.8973
        joint_name: panda_joint5
      - position: 1.873824255934849
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.731595261795832
allowed_planning_time: 60