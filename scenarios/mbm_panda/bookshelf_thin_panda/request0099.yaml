num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.4848539051618715
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.9343047531610571
      - joint_name: panda_joint3
        position: 1.282597260618592
      - joint_name: panda_joint4
        position: -1.082826844153322
      - joint_name: panda_joint5
        position: -2.894477332395217
      - joint_name: panda_joint6
        position: 3.339703684144146
      - joint_name: panda_joint7
        position: -0.3395873604361432
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]