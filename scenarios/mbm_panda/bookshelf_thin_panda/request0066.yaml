num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 0.4240129556176559
        joint_name: panda_joint1
      - position: 0.2631942938795011
        joint_name: panda_joint2
      - position: -0.7405301240913265
        joint_name: panda_joint3
      - position: -2.27510223245176
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.441191004550376
      - joint_name: panda_joint6
        position: 2.208717174911527
      - joint_name: panda_joint7
        position: 0.521472934267459
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0