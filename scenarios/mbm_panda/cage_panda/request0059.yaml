workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.3972607565611149
      - position: 0.6912421485451018
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.2348977616921087
      - joint_name: panda_joint4
        position: -1.47843149901636
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.560208810989943
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.307288378876012
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0