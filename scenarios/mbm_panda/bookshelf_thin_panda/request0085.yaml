start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - position: -0.7457167356494798
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.194552371644092
      - joint_name: panda_joint4
        position: -1.772491623681862
      - joint_name: panda_joint5
        position: -2.217572738546885
      - position: 2.566595994330998
        joint_name: panda_joint6
      - position: 0.6149111007007693
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0