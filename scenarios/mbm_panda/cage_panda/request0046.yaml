num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.3998578569864303
      - position: 0.4016487588371251
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.2808280015390026
      - joint_name: panda_joint4
        position: -1.944735502903897
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.38981700890354
      - position: -2.42761088631453
        joint_name: panda_joint7
group_name: panda_arm