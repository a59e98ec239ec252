planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - position: 0.770287234461407
        joint_name: panda_joint1
      - position: 0.4572225247991321
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.9903592713183835
      - position: -1.841868524226162
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.550040233434548
        joint_name: panda_joint6
      - position: -1.780286098258775
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0