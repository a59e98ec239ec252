group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.3279580343778334
      - position: 0.3583582385377644
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.2624278349622063
      - joint_name: panda_joint4
        position: -1.772026207267815
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.598687837122283
      - joint_name: panda_joint7
        position: -2.246661062095531
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""