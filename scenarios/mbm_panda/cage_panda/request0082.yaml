workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.257703819954769
        joint_name: panda_joint1
      - position: -0.6585794485918305
        joint_name: panda_joint2
      - position: 2.243882474079576
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.84565487072754
      - position: -2.891399194671633
        joint_name: panda_joint5
      - position: 2.48310524973523
        joint_name: panda_joint6
      - position: -2.049961852240151
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60