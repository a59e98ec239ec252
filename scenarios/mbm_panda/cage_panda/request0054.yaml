num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - position: -0.4842841380503808
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.4106267997147721
      - joint_name: panda_joint3
        position: 0.09216252592630297
      - joint_name: panda_joint4
        position: -1.868823285713836
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.424612384636064
        joint_name: panda_joint6
      - position: -2.210397967780538
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]