max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
goal_constraints:
  - joint_constraints:
      - position: -0.3669831820005653
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.5703005978803813
      - position: 0.3087273485378814
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.701735099465784
      - position: 2.897299724416276
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.472831559325583
      - joint_name: panda_joint7
        position: -2.335436482187243
num_planning_attempts: 2