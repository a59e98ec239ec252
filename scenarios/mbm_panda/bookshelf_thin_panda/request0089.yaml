num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.897208951134999
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.3154416263035888
      - joint_name: panda_joint3
        position: 2.755937848736852
      - joint_name: panda_joint4
        position: -2.122795262120823
      - position: -2.609886196613451
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.272732426973298
      - joint_name: panda_joint7
        position: 0.559890474530214
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood