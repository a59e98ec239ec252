max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 1.333055466954658
        joint_name: panda_joint1
      - position: 0.5868184304154791
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.961563800997469
      - position: -1.936567541639842
        joint_name: panda_joint4
      - position: -2.86570475452982
        joint_name: panda_joint5
      - position: 2.488442461861427
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.093633895856654
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
num_planning_attempts: 2