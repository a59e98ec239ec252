max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.7598204950074854
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 1.185250640415102
      - joint_name: panda_joint4
        position: -1.799739060477712
      - joint_name: panda_joint5
        position: 2.215117528471594
      - position: 2.62225697007336
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.07617186520657811
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
allowed_planning_time: 60
planner_id: BKPIECEGood