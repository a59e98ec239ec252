num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.737323035627181
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.083338678029959
      - position: 0.3382873600786568
        joint_name: panda_joint3
      - position: -1.583439945860577
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.342790414447233
      - joint_name: panda_joint6
        position: 2.126203423441968
      - joint_name: panda_joint7
        position: 0.9176088614375911
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0