group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.2282742855152451
        joint_name: panda_joint1
      - position: 0.2583311924457055
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.1843609684515941
      - joint_name: panda_joint4
        position: -1.830903155137009
      - joint_name: panda_joint5
        position: 2.803653796764444
      - joint_name: panda_joint6
        position: 2.59972736441462
      - joint_name: panda_joint7
        position: -2.024781485473031
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0