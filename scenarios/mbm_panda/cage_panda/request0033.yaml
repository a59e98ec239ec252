workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8214001734066092
      - position: 0.6150794675535732
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.7841320815857106
      - joint_name: panda_joint4
        position: -1.937079338578856
      - joint_name: panda_joint5
        position: -2.890588317319673
      - joint_name: panda_joint6
        position: 2.373405233808834
      - joint_name: panda_joint7
        position: -2.112121385584549
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]