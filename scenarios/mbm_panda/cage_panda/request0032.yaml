goal_constraints:
  - joint_constraints:
      - position: 0.4009661500825283
        joint_name: panda_joint1
      - position: 0.5366602802531953
        joint_name: panda_joint2
      - position: -0.3206274857055637
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.715370232544592
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.49004727057141
      - joint_name: panda_joint7
        position: -2.389227433702046
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
max_velocity_scaling_factor: 0