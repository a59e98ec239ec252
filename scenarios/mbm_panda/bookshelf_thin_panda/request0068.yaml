num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.510753629655969
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.419220305090953
      - joint_name: panda_joint3
        position: 1.200341015227466
      - joint_name: panda_joint4
        position: -2.171318371388911
      - joint_name: panda_joint5
        position: 2.762858389358752
      - position: 1.715374347072997
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.564994066879274
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0