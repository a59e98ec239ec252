goal_constraints:
  - joint_constraints:
      - position: 0.0403200595039104
        joint_name: panda_joint1
      - position: 0.6447846153426536
        joint_name: panda_joint2
      - position: -0.04661776453271215
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.404371776518166
      - joint_name: panda_joint5
        position: 2.889717762265929
      - joint_name: panda_joint6
        position: 2.654866578445902
      - position: -2.106328400364179
        joint_name: panda_joint7
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0