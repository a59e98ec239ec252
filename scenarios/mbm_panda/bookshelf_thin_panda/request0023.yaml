workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.0231373793324254
      - joint_name: panda_joint2
        position: 0.4093473831531483
      - joint_name: panda_joint3
        position: 1.148397683972481
      - position: -1.59253029402185
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.288063064327136
      - position: 2.934168830569662
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.255625924388618