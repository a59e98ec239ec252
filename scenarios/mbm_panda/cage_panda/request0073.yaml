max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.317542466300197
        joint_name: panda_joint1
      - position: 0.3906650570717919
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.9778194047593646
      - position: -1.936962939318342
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.587446029500699
        joint_name: panda_joint6
      - position: -2.238615627731802
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60