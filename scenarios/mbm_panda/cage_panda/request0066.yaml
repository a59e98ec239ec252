num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.785608056103432
      - position: -0.4575484384971148
        joint_name: panda_joint2
      - position: 2.14049411896024
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.814444225041151
      - position: -2.873505734589258
        joint_name: panda_joint5
      - position: 2.676493390687346
        joint_name: panda_joint6
      - position: -2.203155033094611
        joint_name: panda_joint7
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]