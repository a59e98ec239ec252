planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8396089364051302
      - joint_name: panda_joint2
        position: 0.9045610337291915
      - joint_name: panda_joint3
        position: -1.248785193469915
      - joint_name: panda_joint4
        position: -2.021969610172901
      - position: -2.897290349936122
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.467422982164557
      - joint_name: panda_joint7
        position: 1.45667982693312
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]