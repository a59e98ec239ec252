group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.558948752570498
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.05468848673615619
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.9339347221387405
      - position: -2.800324960718155
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.978878646502212
      - joint_name: panda_joint7
        position: 0.5894241673704262
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0