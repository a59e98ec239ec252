group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3475627708254846
        joint_name: panda_joint1
      - position: 0.694958370474457
        joint_name: panda_joint2
      - position: -0.5375002890323016
        joint_name: panda_joint3
      - position: -1.574306839705492
        joint_name: panda_joint4
      - position: -2.897125630328188
        joint_name: panda_joint5
      - position: 2.555669911091532
        joint_name: panda_joint6
      - position: -2.220949811606629
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood