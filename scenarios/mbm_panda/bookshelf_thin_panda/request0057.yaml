workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.809154482545188
      - joint_name: panda_joint2
        position: 1.698326792379519
      - position: -2.011990724286961
        joint_name: panda_joint3
      - position: -1.846527911922808
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.897288028369436
      - position: 2.047507006653845
        joint_name: panda_joint6
      - position: 2.881885732822346
        joint_name: panda_joint7
allowed_planning_time: 60
num_planning_attempts: 2