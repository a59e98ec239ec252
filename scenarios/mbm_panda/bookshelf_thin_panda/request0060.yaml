workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.872691939879549
      - joint_name: panda_joint2
        position: -0.350591833789082
      - joint_name: panda_joint3
        position: -2.302886722445558
      - position: -1.951375477820732
        joint_name: panda_joint4
      - position: -0.6093197401207366
        joint_name: panda_joint5
      - position: 3.7525
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.111013223042089
max_acceleration_scaling_factor: 0