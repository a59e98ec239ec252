max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -0.6289324632541197
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.8038557946756071
      - joint_name: panda_joint3
        position: 1.343204328118025
      - joint_name: panda_joint4
        position: -2.046652815242347
      - position: 2.46080119593774
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.074768865515217
      - joint_name: panda_joint7
        position: 2.155510718897715
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60