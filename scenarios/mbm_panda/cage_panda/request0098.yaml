goal_constraints:
  - joint_constraints:
      - position: 0.9658833153752808
        joint_name: panda_joint1
      - position: 0.579954155047412
        joint_name: panda_joint2
      - position: -0.9110001401266258
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.688485881729453
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.680261312348397
        joint_name: panda_joint6
      - position: -2.121363638896457
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]