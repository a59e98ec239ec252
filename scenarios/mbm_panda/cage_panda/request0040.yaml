goal_constraints:
  - joint_constraints:
      - position: -2.217282474619303
        joint_name: panda_joint1
      - position: -0.4837086848757594
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.966836555014198
      - position: -1.999609133105859
        joint_name: panda_joint4
      - position: 2.881012223722967
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.41718298247099
      - position: -1.703748114455419
        joint_name: panda_joint7
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood