num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.066706406649942
      - position: 0.3947220819930626
        joint_name: panda_joint2
      - position: 0.2843190181930716
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.366411743053099
      - joint_name: panda_joint5
        position: 2.282821584840077
      - joint_name: panda_joint6
        position: 2.90478741859757
      - joint_name: panda_joint7
        position: 1.516367292119144
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: panda_arm