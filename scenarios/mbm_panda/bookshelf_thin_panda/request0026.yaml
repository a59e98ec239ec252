start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.169990442025787
      - position: -0.8430379930051097
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.856330071248323
      - joint_name: panda_joint4
        position: -2.050090136330215
      - position: -2.374352599217906
        joint_name: panda_joint5
      - position: 2.627194859427405
        joint_name: panda_joint6
      - position: 0.9699927111580859
        joint_name: panda_joint7
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]