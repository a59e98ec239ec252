max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.215718158587119
        joint_name: panda_joint1
      - position: 0.4423434971506656
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.6782144846065656
      - joint_name: panda_joint4
        position: -1.799141897357823
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.571990762304112
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.298538672398872
planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2