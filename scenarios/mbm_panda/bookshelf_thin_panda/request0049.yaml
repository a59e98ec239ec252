goal_constraints:
  - joint_constraints:
      - position: -0.8739367293599618
        joint_name: panda_joint1
      - position: 0.9598917280572417
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.3629841000264701
      - position: -1.920167464024917
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.731017819561385
      - position: 1.716202851509463
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.171546802959995
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60