goal_constraints:
  - joint_constraints:
      - position: -0.2463541341719105
        joint_name: panda_joint1
      - position: 0.7254792540677774
        joint_name: panda_joint2
      - position: 0.3021121306123223
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.467898842914245
      - joint_name: panda_joint5
        position: 2.881688762145147
      - joint_name: panda_joint6
        position: 2.553638372864587
      - joint_name: panda_joint7
        position: -2.332847286680481
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60