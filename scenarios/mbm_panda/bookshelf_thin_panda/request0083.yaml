allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
group_name: panda_arm
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.2857488314189266
      - joint_name: panda_joint2
        position: 1.6079881736545
      - joint_name: panda_joint3
        position: -0.1621795845275174
      - joint_name: panda_joint4
        position: -1.410951270691193
      - position: -2.47252903696219
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.758769557602791
      - position: 0.8411478178130986
        joint_name: panda_joint7
planner_id: BKPIECEGood