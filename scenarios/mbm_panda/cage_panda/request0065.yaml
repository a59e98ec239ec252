group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.003398872063790941
      - joint_name: panda_joint2
        position: 0.4270372914313073
      - joint_name: panda_joint3
        position: -0.3506605205056647
      - joint_name: panda_joint4
        position: -1.717739423695316
      - joint_name: panda_joint5
        position: 2.86876600640409
      - position: 2.547962048979537
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.983567089346639
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2