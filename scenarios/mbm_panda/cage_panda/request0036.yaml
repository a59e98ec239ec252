group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7402082898613955
      - joint_name: panda_joint2
        position: 0.5212281682348922
      - joint_name: panda_joint3
        position: -0.6927275730135112
      - joint_name: panda_joint4
        position: -1.913491600832834
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.415517526604074
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.204583206000038
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0