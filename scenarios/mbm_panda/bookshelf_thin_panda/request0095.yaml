group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.4185713466490577
      - position: 0.7352420753890853
        joint_name: panda_joint2
      - position: 1.189399732576647
        joint_name: panda_joint3
      - position: -1.217164749791657
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.897299997401293
      - position: 3.157632379534759
        joint_name: panda_joint6
      - position: 0.350898152590766
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0