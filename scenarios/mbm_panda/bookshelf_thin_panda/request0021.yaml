workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.357165271070103
      - position: 0.929543739628521
        joint_name: panda_joint2
      - position: -1.236146820974433
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.871733750697655
      - joint_name: panda_joint5
        position: -2.546140653297327
      - position: 2.674184903594201
        joint_name: panda_joint6
      - position: 1.143447079757836
        joint_name: panda_joint7
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
max_acceleration_scaling_factor: 0
allowed_planning_time: 60